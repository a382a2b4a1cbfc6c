"""railtwin: a metro vehicle running over a rail whose fasteners may have failed (the
vertical vehicle/track model of Wang, Mao & Hu 2015), from Python.

    import railtwin
    sc = railtwin.Scenario.from_dict({"run": {"speed_kmh": 62.0}})
    h = railtwin.simulate(sc)            # dict of numpy arrays, the columns of the CSV
    df = railtwin.simulate_dataframe(sc) # the same as a pandas DataFrame

Scenarios are read by the command line's own parser, runs go through its run loop: a run
through the bindings equals `railtwin simulate` and an error has the CLI's message. The
long calls (`simulate`, `synthesize`, `identify`, `line_segment`) release the GIL, so
threads run them in parallel. A whole line is identified segment by segment with `line_plan`,
`line_segment`, `line_combine` and `line_stitch` (`railtwin-batch identify-line` places the
segments on Dask), the finished segments kept for a resumed run by `LineStore`. Units: m, s, N, rad; displacements positive downward.
"""

from typing import TYPE_CHECKING

from ._errors import BadInputError, MissingDependencyError, RailtwinError, RunError
from ._railtwin import (
    Detection,
    Identification,
    LineStore,
    Scenario,
    identify,
    line_combine,
    line_defaults,
    line_failed_segment,
    line_fuse,
    line_plan,
    line_segment,
    line_stitch,
    simulate_table,
    synthesize,
)

if TYPE_CHECKING:  # for the annotations only
    import numpy
    import pandas

__all__ = [
    "BadInputError",
    "Detection",
    "Identification",
    "LineStore",
    "MissingDependencyError",
    "RailtwinError",
    "RunError",
    "Scenario",
    "identify",
    "line_combine",
    "line_defaults",
    "line_failed_segment",
    "line_fuse",
    "line_plan",
    "line_segment",
    "line_stitch",
    "simulate",
    "simulate_dataframe",
    "synthesize",
]


def simulate_dataframe(scenario: "Scenario | None" = None) -> "pandas.DataFrame":
    """`simulate(scenario)` as a pandas DataFrame (one column per CSV column, one row per
    output time point); needs pandas (``pip install 'railtwin[pandas]'``), else raises
    `MissingDependencyError` (an `ImportError`) before it runs anything."""
    try:
        import pandas as pd
    except ImportError as e:
        raise MissingDependencyError(
            "railtwin.simulate_dataframe needs pandas, which is not installed here "
            f"({e}): install it with pip install 'railtwin[pandas]' (or pip install pandas); "
            "railtwin.simulate returns the same columns as numpy arrays without it",
            name="pandas",
        ) from e

    return pd.DataFrame(simulate(scenario), copy=False)


def simulate(scenario: "Scenario | None" = None) -> "dict[str, numpy.ndarray]":
    """Simulates `scenario` (default: the paper's gamma = 1 case at 80 km/h) and returns its
    time history as a dict of 1-D numpy arrays, one per column of `railtwin simulate`'s CSV,
    in the same order and with the same values (`Scenario.columns()`): one row at t = 0,
    one every `output.every_n_steps` steps and one at the last step. The float columns are
    views into one 2-D array; `iterations` is an integer array. Releases the GIL while the
    model runs. Raises `BadInputError` for an invalid scenario, `RunError` for a failed run."""
    columns, table, iterations = simulate_table(scenario)
    out = {name: table[:, j] for j, name in enumerate(columns[:-1])}
    out[columns[-1]] = iterations
    return out
