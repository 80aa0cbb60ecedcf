"""The errors an input of the report can raise, each with the exit status it ends the report with
(2 bad input, 5 input/output, as the C++ tools' exit codes)."""


class LoadError(Exception):
    """A results or experiment file that cannot be used, said in one line naming the file."""
    exit_status = 2


class StaleError(LoadError):
    """A results file measured for another grid than its experiment file now asks."""


class ReadError(LoadError):
    """A file or folder the system would not let us read (permissions, I/O)."""
    exit_status = 5
