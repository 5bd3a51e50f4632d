"""The one exception type that carries a user-facing message."""


class SymvehError(Exception):
    """A problem the user can fix: bad model, bad input, stale file.

    The message is one sentence that names the problem and the fix; the
    command line prints it without a traceback and exits with status 2.
    """
