"""`railtwin.simulate_dataframe` without pandas (the bindings' only optional dependency, the
extra `railtwin[pandas]`): an ImportError of railtwin's that says how to install it, raised
before anything runs; with pandas, the DataFrame of `simulate`."""

import pathlib
import subprocess
import sys

import railtwin  # noqa: F401 - the bindings must be installed (scripts/test.sh does it)

REPO = pathlib.Path(__file__).resolve().parents[2]

# pandas made unimportable in a fresh interpreter, as after `pip install ./crates/railtwin-py`
# without the extra
WITHOUT_PANDAS = r"""
import sys
sys.modules["pandas"] = None
import railtwin

sc = railtwin.Scenario.from_dict({"run": {"distance_m": 0.5}})
try:
    railtwin.simulate_dataframe(sc)
except ImportError as e:
    print("type:", type(e).__name__)
    print("railtwin error:", isinstance(e, railtwin.RailtwinError))
    print("missing dependency error:", isinstance(e, railtwin.MissingDependencyError))
    print("not ModuleNotFoundError:", not isinstance(e, ModuleNotFoundError))
    print("name:", e.name)
    print("message:", e)
else:
    print("no error")
"""


def test_without_pandas_the_error_says_how_to_install_it():
    r = subprocess.run([sys.executable, "-c", WITHOUT_PANDAS], capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 0, r.stderr
    out = r.stdout
    assert "type: MissingDependencyError" in out, out
    assert "railtwin error: True" in out and "missing dependency error: True" in out, out
    assert "not ModuleNotFoundError: True" in out, out
    assert "name: pandas" in out, out
    assert "railtwin.simulate_dataframe needs pandas" in out, out
    assert "pip install 'railtwin[pandas]'" in out, out


def test_the_pandas_extra_is_declared():
    try:
        import tomllib
    except ImportError:  # Python < 3.11
        import tomli as tomllib

    meta = tomllib.loads((REPO / "crates" / "railtwin-py" / "pyproject.toml").read_text())
    extra = meta["project"]["optional-dependencies"]["pandas"]
    assert any(req.replace(" ", "").startswith("pandas") for req in extra), extra


def test_with_pandas_the_dataframe_is_the_simulation():
    import numpy as np

    sc = railtwin.Scenario.from_dict({"run": {"distance_m": 0.5}})
    df = railtwin.simulate_dataframe(sc)
    h = railtwin.simulate(sc)
    assert list(df.columns) == list(h)
    for c in h:
        np.testing.assert_array_equal(df[c].to_numpy(), h[c], err_msg=c)
