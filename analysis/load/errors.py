"""The one error a results file can raise."""


class LoadError(Exception):
    """A results file that cannot be used, said in one line naming the file."""
