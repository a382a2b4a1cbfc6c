"""The Python bindings (module ``railtwin``, crates/railtwin-py): a run through them equals
``railtwin simulate`` (the CLI, a separate process writing its CSV at full round-trip
precision), a 1,000-sensor run works, bad input raises ``railtwin.BadInputError`` with the
CLI's message, and the long calls release the GIL. Timings are in scripts/bench_bindings.py,
not here."""

import pathlib
import subprocess
import threading

import numpy as np
import pandas as pd
import pytest

import railtwin  # the bindings: scripts/test.sh installs them (pip install ./crates/railtwin-py)

REPO = pathlib.Path(__file__).resolve().parents[2]


def cli_history(cli, tmp_path, scenario_text=None):
    """`railtwin simulate` of a scenario file (None: the default case) as a DataFrame."""
    args = [cli, "simulate", "--out", str(tmp_path / "cli.csv")]
    if scenario_text is not None:
        (tmp_path / "sc.toml").write_text(scenario_text)
        args += ["--scenario", str(tmp_path / "sc.toml")]
    subprocess.run(args, check=True, capture_output=True)
    return pd.read_csv(tmp_path / "cli.csv")


def assert_same_history(got: dict, want: pd.DataFrame):
    assert list(got) == list(want.columns)
    for c in want.columns:
        a, b = np.asarray(got[c]), want[c].to_numpy()
        assert a.shape == b.shape, c
        scale = max(np.max(np.abs(b)), np.finfo(float).tiny)
        # 1e-12 relative to the column's scale (the CSV holds every float exactly)
        err = np.max(np.abs(a - b)) / scale
        assert err <= 1e-12, f"{c}: relative difference {err:.3e}"


def cli_error(cli, args):
    r = subprocess.run([cli, *args], capture_output=True, text=True)
    assert r.returncode == 2, r
    line = r.stderr.strip().splitlines()[-1]
    assert line.startswith("error: ")
    return line[len("error: "):]


def test_the_paper_case_equals_railtwin_simulate(railtwin_cli, tmp_path):
    want = cli_history(railtwin_cli, tmp_path)
    got = railtwin.simulate()
    assert len(want) == 45001
    assert_same_history(got, want)
    # and the DataFrame helper holds the same table
    df = railtwin.simulate_dataframe(railtwin.Scenario())
    pd.testing.assert_frame_equal(df, pd.DataFrame(got), check_exact=True)


def test_a_scenario_file_with_sensors_and_decimation_equals_railtwin_simulate(railtwin_cli, tmp_path):
    text = """
[run]
speed_kmh = 62.0
distance_m = 10.0
[[track.failed_fasteners]]
x_m = 65.2
gamma = 0.5
[[track.failed_fasteners]]
x_m = 5.2
gamma = 1.0
[output]
every_n_steps = 7
rail_sensors_x_m = [3.0, 5.2, 7.125]
"""
    want = cli_history(railtwin_cli, tmp_path, text)
    sc = railtwin.Scenario.from_file(tmp_path / "sc.toml")
    got = railtwin.simulate(sc)
    # the last step is a row even when it is not a multiple of every_n_steps
    assert sc.n_steps % 7 != 0 and len(want) == sc.n_steps // 7 + 2
    assert_same_history(got, want)
    # the same scenario as a dict is the same scenario
    d = {"run": {"speed_kmh": 62, "distance_m": 10.0},
         "track": {"failed_fasteners": [{"x_m": 65.2, "gamma": 0.5}, {"x_m": 5.2, "gamma": 1}]},
         "output": {"every_n_steps": 7, "rail_sensors_x_m": np.array([3.0, 5.2, 7.125])}}
    assert railtwin.Scenario.from_dict(d) == sc
    assert railtwin.Scenario.from_dict(sc.to_dict()) == sc
    assert railtwin.Scenario.from_toml(sc.to_toml()) == sc


def test_a_thousand_sensors(tmp_path):
    """1,000 sensors (the FMU has 16 slots): every column is there, and the sensors do not
    disturb the run: each equals the same sensor of a run with only a few sensors."""
    xs = np.round(np.linspace(-30.0, 120.0, 1000), 6)
    base = {"run": {"distance_m": 3.0}, "output": {"every_n_steps": 50}}
    many = railtwin.Scenario.from_dict({**base, "output": {**base["output"], "rail_sensors_x_m": xs}})
    h = railtwin.simulate(many)
    cols = many.columns()
    sensor_cols = [c for c in cols if c.startswith("rail_u_x")]
    assert len(sensor_cols) == 1000 and list(h) == cols
    assert all(np.isfinite(h[c]).all() for c in cols)
    pick = [0, 333, 500, 999]
    few = railtwin.Scenario.from_dict({**base, "output": {**base["output"], "rail_sensors_x_m": xs[pick]}})
    hf = railtwin.simulate(few)
    few_cols = [c for c in few.columns() if c.startswith("rail_u_x")]
    for i, c in zip(pick, few_cols):
        assert sensor_cols[i] == c
        np.testing.assert_array_equal(h[c], hf[c])
    # the sensor under the front wheel's path reads the rail deflection, downward positive
    assert np.max(h["rail_u_w1_m"]) > 0


@pytest.mark.parametrize("d, words", [
    ({"run": {"spede_kmh": 80.0}}, ["key run.spede_kmh", "unknown field `spede_kmh`", "speed_kmh"]),
    ({"runn": {}}, ["key runn", "unknown field `runn`"]),
    ({"run": {"speed_kmh": -5.0}}, ["run.speed_kmh = -5", "allowed is a finite number with 0 < speed_kmh <= 600 km/h"]),
    ({"run": {"speed_kmh": float("nan")}}, ["run.speed_kmh = NaN", "finite"]),
    ({"run": {"speed_kmh": "fast"}}, ["key run.speed_kmh", "invalid type: string"]),
    ({"run": {"speed_kmh": None}}, ["key run.speed_kmh", "None is not a scenario value"]),
    ({"track": {"failed_fasteners": [{"x_m": 65.2, "gamma": 0.5}, {"x_m": 66.45, "gamma": 2.0}]}},
     ["track.failed_fasteners[1].gamma = 2", "0 <= gamma <= 1"]),
    ({"track": {"failed_fasteners": [{"x_m": 65.2, "gamma": 0.5}, {"x_m": 66.45, "gama": 1.0}]}},
     ["key track.failed_fasteners[1].gama", "unknown field `gama`"]),
    ({"output": {"rail_sensors_x_m": np.array([1.0, np.nan])}}, ["output.rail_sensors_x_m[1] = NaN"]),
    ({"output": {"rail_sensors_x_m": np.zeros((2, 2))}}, ["key output.rail_sensors_x_m", "expected f64"]),
    ({"output": {"rail_sensors_x_m": [1.0, 500.0]}}, ["output.rail_sensors_x_m[1] = 500", "on the rail"]),
    ({"output": {"every_n_steps": 2.5}}, ["key output.every_n_steps", "expected u32"]),
])
def test_bad_scenario_dicts_raise_naming_the_key(d, words):
    with pytest.raises(railtwin.BadInputError) as e:
        railtwin.Scenario.from_dict(d)
    assert isinstance(e.value, ValueError) and isinstance(e.value, railtwin.RailtwinError)
    for w in words:
        assert w in str(e.value), (w, str(e.value))


@pytest.mark.parametrize("text", [
    "[run]\nspeed_kmh = 80.0\nspede = 3\n",
    "[run]\nspeed_kmh = -1.0\n",
    "[run\n",
    "[output]\nrail_sensors_x_m = [1.0, 1.0]\n",
])
def test_a_bad_scenario_file_raises_the_cli_message(railtwin_cli, tmp_path, text):
    p = tmp_path / "bad.toml"
    p.write_text(text)
    want = cli_error(railtwin_cli, ["simulate", "--scenario", str(p), "--out", str(tmp_path / "x.csv")])
    with pytest.raises(railtwin.BadInputError) as e:
        railtwin.simulate(railtwin.Scenario.from_file(p))
    assert str(e.value) == want


def test_a_missing_scenario_file_raises(tmp_path):
    with pytest.raises(railtwin.BadInputError, match="nope.toml: cannot read the scenario file"):
        railtwin.Scenario.from_file(tmp_path / "nope.toml")


def test_a_failed_run_raises_run_error():
    # one coupling iteration cannot reach the tolerance
    sc = railtwin.Scenario.from_dict({"run": {"distance_m": 1.0, "max_iterations": 1, "tolerance_m": 1e-15}})
    with pytest.raises(railtwin.RunError, match="coupling did not converge") as e:
        railtwin.simulate(sc)
    assert isinstance(e.value, RuntimeError)


def test_synthesize_equals_railtwin_synth_and_identify_finds_the_failure(railtwin_cli, tmp_path):
    sc = railtwin.Scenario.from_dict({"track": {"x_start_m": -9.8, "failed_fasteners": []},
                                      "run": {"x_front_start_m": 30.0, "distance_m": 40.0}})
    (tmp_path / "sc.toml").write_text(sc.to_toml())
    args = dict(failed=[(52.7, 0.8)], wayside_every=4, from_m=45.2, to_m=60.2, noise=0.01, seed=3)
    data = railtwin.synthesize(sc, out=tmp_path / "py", **args)
    subprocess.run([railtwin_cli, "synth", "--scenario", str(tmp_path / "sc.toml"), "--failed", "52.7:0.8",
                    "--wayside-every", "4", "--from", "45.2", "--to", "60.2", "--noise", "0.01", "--seed", "3",
                    "--out", str(tmp_path / "cli")], check=True, capture_output=True)
    for f in ["measurements.csv", "experiment.toml", "truth.json"]:
        assert (tmp_path / "py" / f).read_text() == (tmp_path / "cli" / f).read_text(), f
    csv = pd.read_csv(tmp_path / "cli" / "measurements.csv")
    assert data["columns"] == list(csv.columns[1:])
    np.testing.assert_allclose(data["time_s"], csv["time_s"], rtol=1e-15)
    for c in data["columns"]:
        np.testing.assert_allclose(data["measured"][c], csv[c], rtol=1e-15)  # the CSV's {:e} is exact
        assert data["noise_sigma"][c] == pytest.approx(0.01 * np.max(np.abs(data["clean"][c])))
    r = railtwin.identify(tmp_path / "py" / "experiment.toml")
    assert [round(d.x_m, 3) for d in r.detections] == [52.7]
    d = r.detections[0]
    assert abs(d.gamma - 0.8) < 4 * d.gamma_std + 0.02
    assert r.x_m.shape == r.gamma.shape == r.gamma_std.shape and r.x_m[0] == pytest.approx(45.2)
    assert r.measured.shape == r.fitted.shape
    j = r.to_dict()
    assert j["detections"][0]["x_m"] == d.x_m and len(j["fasteners"]) == len(r.x_m)


def test_synthesize_with_model_form_error_equals_railtwin_synth(railtwin_cli, tmp_path):
    # the model-form options reach the same data as the CLI's: a Timoshenko rail on pads,
    # an off-nominal vehicle (one factor overridden), a rail profile given with an error
    sc = railtwin.Scenario.from_dict({"track": {"x_start_m": -9.8, "x_end_m": 80.2, "failed_fasteners": []},
                                      "run": {"x_front_start_m": 40.0, "distance_m": 12.0}})
    (tmp_path / "sc.toml").write_text(sc.to_toml())
    railtwin.synthesize(sc, out=tmp_path / "py", failed=[(46.45, 0.6)], wayside_every=4, from_m=45.2,
                        to_m=48.95, seed=2, model_form_error=True, wheelset_mass_factor=1.1,
                        spectrum="german-low", profile_noise_m=5e-5, profile_shift_m=0.05,
                        profile_interpolation="cubic")
    subprocess.run([railtwin_cli, "synth", "--scenario", str(tmp_path / "sc.toml"), "--failed", "46.45:0.6",
                    "--wayside-every", "4", "--from", "45.2", "--to", "48.95", "--seed", "2",
                    "--model-form-error", "--wheelset-mass-factor", "1.1", "--spectrum", "german-low",
                    "--profile-noise-m", "5e-5", "--profile-shift-m", "0.05",
                    "--profile-interpolation", "cubic",
                    "--out", str(tmp_path / "cli")], check=True, capture_output=True)
    for f in ["measurements.csv", "experiment.toml", "truth.json"]:
        assert (tmp_path / "py" / f).read_text() == (tmp_path / "cli" / f).read_text(), f
    # the data are not the paper's model: the experiment file keeps the paper's rail
    assert "timoshenko" not in (tmp_path / "py" / "experiment.toml").read_text()
    # and reads the given profile's points as asked
    assert 'interpolation = "cubic"' in (tmp_path / "py" / "experiment.toml").read_text()


@pytest.mark.parametrize("kwargs, words", [
    (dict(sensors=["rail_displacement@"]), ["sensors[0]", "is not a position"]),
    (dict(sensors=["speed#1"]), ["sensors[0]", "allowed rail_displacement"]),
    (dict(wayside_every=5, noise=float("nan")), ["--noise: NaN"]),
    (dict(wayside_every=5, rate_hz=-1.0), ["--rate-hz: -1"]),
    (dict(), ["no sensors"]),
    (dict(wayside_every=5, failed=[(65.2, 1.5)]), ["track.failed_fasteners[0].gamma = 1.5"]),
    (dict(wayside_every=5, speed_factor=3.0), ["--speed-factor: 3", "0.5 ..= 1.5"]),
    (dict(wayside_every=5, dead=["nope"]), ["--dead: no sensor column 'nope'"]),
    (dict(wayside_every=5, data_rail_beam="rubber"), ["data_rail_beam", "rubber"]),
    (dict(wayside_every=5, spectrum="bumpy"), ["spectrum", "unknown spectrum", "german-low"]),
    (dict(wayside_every=5, profile_interpolation="quadratic"),
     ["profile_interpolation", "quadratic", "linear, cubic"]),
])
def test_bad_synthesize_arguments_raise(kwargs, words):
    with pytest.raises(railtwin.BadInputError) as e:
        railtwin.synthesize(**kwargs)
    for w in words:
        assert w in str(e.value), (w, str(e.value))


def test_a_bad_experiment_file_raises_the_cli_message(railtwin_cli, tmp_path):
    p = tmp_path / "exp.toml"
    p.write_text('[measurements]\nfile = "m.csv"\ntime_column = "time_s"\n[search]\nx_min_m = 40.2\nx_max_m = 90.2\n')
    (tmp_path / "m.csv").write_text("time_s,u\n0.0,1e-3\n0.1,abc\n")
    want = cli_error(railtwin_cli, ["identify", "--experiment", str(p), "--out", str(tmp_path / "r.json")])
    with pytest.raises(railtwin.BadInputError) as e:
        railtwin.identify(p)
    assert str(e.value) == want


def test_two_threads_run_at_once():
    """The GIL is released during a run: while one thread simulates, the other thread's
    Python code keeps running (a loose, timing-free check; the parallel speed-up is
    measured by scripts/bench_bindings.py)."""
    sc = railtwin.Scenario.from_dict({"run": {"distance_m": 30.0}})
    done = threading.Event()
    ticks = 0
    results = []

    def run():
        results.append(railtwin.simulate(sc))
        done.set()

    t = threading.Thread(target=run)
    t.start()
    while not done.is_set():
        ticks += 1
        done.wait(0.001)
    t.join()
    assert len(results) == 1 and ticks > 5, ticks


def test_scenarios_pickle():
    import pickle

    sc = railtwin.Scenario.from_dict({"run": {"speed_kmh": 62.0}})
    back = pickle.loads(pickle.dumps(sc))
    assert back == sc and back.to_dict()["run"]["speed_kmh"] == 62.0


@pytest.fixture(scope="module")
def synthetic(tmp_path_factory):
    """A small synthetic experiment: its file (written by the bindings as `railtwin synth`
    would), the same experiment as a dict with its measurements as arrays, and the data."""
    import tomllib

    d = tmp_path_factory.mktemp("synth")
    sc = railtwin.Scenario.from_dict({"track": {"x_start_m": -9.8, "failed_fasteners": []},
                                      "run": {"x_front_start_m": 30.0, "distance_m": 40.0}})
    data = railtwin.synthesize(sc, failed=[(52.7, 0.8)], wayside_every=4, from_m=45.2, to_m=60.2,
                               noise=0.01, seed=3, out=d)
    exp = tomllib.loads((d / "experiment.toml").read_text())
    exp["measurements"]["file"] = "pass1"
    exp["scenario"] = sc
    tables = {"pass1": {"time_s": data["time_s"], **data["measured"]}}
    return d / "experiment.toml", exp, tables, data


def test_identify_from_arrays_equals_identify_from_the_files(synthetic):
    path, exp, tables, _ = synthetic
    from_arrays = railtwin.identify(exp, data=tables)
    from_files = railtwin.identify(path)
    # the CSV holds the arrays exactly ({:e} is Rust's shortest round trip), so the fits agree
    np.testing.assert_array_equal(from_arrays.gamma, from_files.gamma)
    np.testing.assert_array_equal(from_arrays.gamma_std, from_files.gamma_std)
    assert [(d.x_m, d.gamma) for d in from_arrays.detections] == [(d.x_m, d.gamma) for d in from_files.detections]
    assert [round(d.x_m, 3) for d in from_arrays.detections] == [52.7]


def _with(tables, column_index, value):
    out = {"pass1": dict(tables["pass1"])}
    col = list(out["pass1"])[column_index]
    out["pass1"][col] = value(np.array(out["pass1"][col])) if callable(value) else value
    if value is None:
        del out["pass1"][col]
    return out


@pytest.mark.parametrize("change, words", [
    (lambda t: _with(t, 1, lambda a: np.where(np.arange(a.size) == 5, np.nan, a)),
     ['data["pass1"]: row 5, column', "a missing value (NaN or empty) is not a measurement"]),
    (lambda t: _with(t, 1, lambda a: np.where(np.arange(a.size) == 7, np.inf, a)),
     ['data["pass1"]: row 7, column', "inf is not a measurement"]),
    (lambda t: _with(t, 1, np.zeros((3, 2))), ["expected a 1-D array", "got shape [3, 2]"]),
    (lambda t: _with(t, 1, lambda a: a[:-1]), ["1800 values for 1801 times"]),
    (lambda t: _with(t, 1, None), ["missing column 'rail_displacement_45.200m'"]),
    (lambda t: _with(t, 0, lambda a: a[::-1].copy()), ["row 1, column 'time_s'", "strictly increasing"]),
    (lambda t: _with(t, 1, lambda a: ["x"] * a.size), ["not an array of numbers"]),
    (lambda t: {"other": t["pass1"]}, ['key measurements.file: no table "pass1" in the data (it has: other)']),
])
def test_bad_measurement_arrays_raise_naming_the_table_row_and_column(synthetic, change, words):
    _, exp, tables, _ = synthetic
    with pytest.raises(railtwin.BadInputError) as e:
        railtwin.identify(exp, data=change(tables))
    for w in words:
        assert w in str(e.value), (w, str(e.value))


@pytest.mark.parametrize("change, words", [
    (lambda e: e["search"].update(x_min_m=500.0), ["experiment dict: key search.x_min_m", "empty search range"]),
    (lambda e: e["search"].update(foo=1), ["experiment dict: key search.foo", "unknown field `foo`"]),
    (lambda e: e["sensors"][1].update(x_m=1e4), ["experiment dict: key sensors[1].x_m", "sensor off the rail"]),
])
def test_bad_experiment_dicts_raise_naming_the_key(synthetic, change, words):
    import copy

    _, exp, tables, _ = synthetic
    exp = copy.deepcopy({k: v for k, v in exp.items() if k != "scenario"}) | {"scenario": exp["scenario"]}
    change(exp)
    with pytest.raises(railtwin.BadInputError) as e:
        railtwin.identify(exp, data=tables)
    for w in words:
        assert w in str(e.value), (w, str(e.value))


def test_the_type_stub_lists_what_the_extension_defines():
    import ast

    import railtwin._railtwin as ext

    stub = ast.parse((pathlib.Path(ext.__file__).parent / "_railtwin.pyi").read_text())
    stubbed = {n.name for n in stub.body if isinstance(n, (ast.ClassDef, ast.FunctionDef))}
    defined = {n for n in dir(ext) if not n.startswith("_")}
    assert stubbed == defined
    for cls in ("Scenario", "Identification", "Detection"):
        node = next(n for n in stub.body if isinstance(n, ast.ClassDef) and n.name == cls)
        members = {n.name for n in node.body if isinstance(n, ast.FunctionDef)} - {"__init__", "__eq__"}
        assert members <= set(dir(getattr(ext, cls))), members - set(dir(getattr(ext, cls)))
    assert (pathlib.Path(ext.__file__).parent / "py.typed").is_file()


def test_the_type_stub_has_the_extensions_parameters():
    """Each function of the stub (and each class's `__init__`) takes the parameters of the
    extension's own signature, by name, kind (positional or keyword-only) and order: a
    keyword added in Rust and not in the stub fails here."""
    import ast
    import inspect

    import railtwin._railtwin as ext

    def stub_params(fn: ast.FunctionDef, method: bool):
        a = fn.args
        pos = [(x.arg, "positional") for x in a.posonlyargs + a.args]
        kw = [(x.arg, "keyword") for x in a.kwonlyargs]
        return (pos[1:] if method else pos) + kw

    def runtime_params(obj):
        sig = inspect.signature(obj)
        kind = {inspect.Parameter.KEYWORD_ONLY: "keyword"}
        return [(p.name, kind.get(p.kind, "positional")) for p in sig.parameters.values()]

    stub = ast.parse((pathlib.Path(ext.__file__).parent / "_railtwin.pyi").read_text())
    checked = 0
    for node in stub.body:
        if isinstance(node, ast.FunctionDef):
            assert stub_params(node, False) == runtime_params(getattr(ext, node.name)), node.name
            checked += 1
        elif isinstance(node, ast.ClassDef):
            init = next((n for n in node.body if isinstance(n, ast.FunctionDef)
                         and n.name == "__init__"), None)
            cls = getattr(ext, node.name)
            if init is not None and cls.__text_signature__ is not None:
                assert stub_params(init, True) == runtime_params(cls), node.name
                checked += 1
    assert checked >= 10, checked


def test_a_rail_profile_with_a_bad_row_raises_naming_the_file_and_line(railtwin_cli, tmp_path):
    """A profile CSV with a bad row: the bindings raise the CLI's message, which names the
    file and the line; a good profile gives the CLI's run to 1e-12."""
    good = tmp_path / "good.csv"
    good.write_text("x_m,z_m\n0,0\n50,0.0005\n100,0\n200,0.0002\n")
    bad = tmp_path / "bad.csv"
    bad.write_text("x_m,z_m\n0,0\n50,abc\n100,0\n")
    for prof in (good, bad):
        (tmp_path / f"sc_{prof.stem}.toml").write_text(
            f'[run]\ndistance_m = 2.0\n[irregularity]\nfile = "{prof.name}"\n')
    sc_bad = tmp_path / "sc_bad.toml"
    want = cli_error(railtwin_cli, ["simulate", "--scenario", str(sc_bad), "--out", str(tmp_path / "x.csv")])
    assert "bad.csv" in want and "line 3" in want, want
    with pytest.raises(railtwin.BadInputError) as e:
        railtwin.Scenario.from_file(sc_bad)
    assert str(e.value) == want
    text = (tmp_path / "sc_good.toml").read_text()
    got = railtwin.simulate(railtwin.Scenario.from_file(tmp_path / "sc_good.toml"))
    assert_same_history(got, cli_history(railtwin_cli, tmp_path, text.replace("good.csv", str(good))))
