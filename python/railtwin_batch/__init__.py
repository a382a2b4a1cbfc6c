"""railtwin-batch: the railtwin FMU driven from Python (fmpy), in batches (Dask)."""

from .fmu_runner import FmuRunner, RunResult, RunSpec

__all__ = ["FmuRunner", "RunResult", "RunSpec"]
__version__ = "0.1.0"
