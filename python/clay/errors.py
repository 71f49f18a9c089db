# SPDX-License-Identifier: Apache-2.0
"""The errors Clay raises, one class per exit status of the clay command line.

``str(e)`` is exactly the message the command line prints on stderr (for a script error:
``file:line:column: message`` with the offending line and a caret); ``e.message`` is the
message alone and ``e.exit_code`` the command line's exit status for it.
"""

from __future__ import annotations

from ._core import EXIT_STATUS


class Error(Exception):
    """Base of every error Clay raises on purpose.

    ``Error(text, message=..., exit_code=...)`` is how clay._core raises the command line's
    errors (``text`` as the command prints it, ``message`` the message alone). The package's
    own Python code writes each message once and names the program that says it:
    ``UsageError("--fps 0: expected a positive number", program="clay usd")`` has the text
    ``clay usd: --fps 0: expected a positive number`` and that message."""

    #: The clay command line's exit status for this kind of error.
    exit_code: int = EXIT_STATUS["input"]

    def __init__(self, text: str, *, message: str | None = None,
                 exit_code: int | None = None, program: str | None = None) -> None:
        if program is not None:
            message = text if message is None else message
            text = f"{program}: {text}"
        super().__init__(text)
        #: The message alone, without a ``clay:`` prefix, location or source excerpt.
        self.message: str = text if message is None else message
        if exit_code is not None:
            self.exit_code = exit_code


class InputError(Error):
    """Invalid input: a modelling or animation script, a model or data (exit status 1)."""

    exit_code = EXIT_STATUS["input"]


class ScriptError(InputError):
    """An error located in a script or data file: ``path``, ``line`` and ``column``
    (1-based; column counts bytes) say where; ``message`` says what."""

    def __init__(self, text: str, *, message: str | None = None, exit_code: int | None = None,
                 program: str | None = None, path: str = "", line: int = 0,
                 column: int = 0) -> None:
        super().__init__(text, message=message, exit_code=exit_code, program=program)
        #: The file the error is in, as it was named.
        self.path: str = path
        #: 1-based line.
        self.line: int = line
        #: 1-based column (bytes).
        self.column: int = column


class UsageError(Error):
    """A bad command line or option value (exit status 2): an unknown option, a value out
    of range, a missing required option."""

    exit_code = EXIT_STATUS["usage"]


class IoError(Error, OSError):
    """A file could not be read or written (exit status 3). Also an OSError."""

    exit_code = EXIT_STATUS["io"]


class RefusedError(Error):
    """Work refused before it started because it would exceed a limit, such as
    ``--max-voxels`` or the memory (exit status 4). The message says what to change."""

    exit_code = EXIT_STATUS["refused"]


class InternalError(Error):
    """A bug in Clay: a broken precondition or invariant (exit status 70)."""

    exit_code = EXIT_STATUS["internal"]


__all__ = ["Error", "InputError", "ScriptError", "UsageError", "IoError", "RefusedError",
           "InternalError"]
