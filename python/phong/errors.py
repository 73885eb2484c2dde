"""phong's errors: every failure phong reports, with its one-line message.

Error             the base class (a RuntimeError); .code is the CLI's exit code
  UsageError      a bad argument or option (exit 2), also a ValueError
  InputError      a bad input file (exit 3): .file and .line where the message names them
  BackendError    the back end or an output failed (exit 4)

Wrong dtypes raise TypeError (the array could not be converted), as numpy itself does.
"""


class Error(RuntimeError):
    """A failure phong reports; str(error) is phong's one-line message."""

    code = 1

    def __init__(self, message, file=None, line=None):
        super().__init__(message)
        self.message = message
        self.file = file
        self.line = line


class UsageError(Error, ValueError):
    """A bad argument: `what: expected ..., got ...` (the CLI's exit code 2)."""

    code = 2


class InputError(Error):
    """A bad input file: `FILE:LINE: what is wrong` (exit 3); .file, .line (None where unknown)."""

    code = 3


class BackendError(Error):
    """Rendering or writing failed: what was tried and why (exit 4)."""

    code = 4


__all__ = ["Error", "UsageError", "InputError", "BackendError"]
