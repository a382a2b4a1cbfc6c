"""The exceptions of railtwin. Every error of the bindings is a `RailtwinError` whose
message is the one the command line prints (without its `error: ` prefix)."""


class RailtwinError(Exception):
    """Any error of railtwin."""


class BadInputError(RailtwinError, ValueError):
    """Bad input: an unknown key, a value of the wrong type or out of its range, a file
    that is missing or invalid, an array with NaN or of the wrong shape (the CLI's exit
    code 2). The message names the file, line and column or the key, the value and what is
    allowed."""


class RunError(RailtwinError, RuntimeError):
    """A run that failed: the wheel/rail coupling did not converge, the vehicle left the
    rail, a fit failed, an output could not be written (the CLI's exit code 1)."""


class MissingDependencyError(RailtwinError, ImportError):
    """An optional dependency of a function is not installed (`simulate_dataframe` needs
    pandas: ``pip install 'railtwin[pandas]'``). The message names the function, the missing
    module and the command that installs it; ``name`` is the missing module."""
