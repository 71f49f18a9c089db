# SPDX-License-Identifier: Apache-2.0
"""The clay command line as Python functions: ``clay.bake(...)``, ``clay.mesh(...)``, ...

Each function runs the CLI's own command code in this process (``clay._core.run``), with the
same options as the command line, as keyword arguments: ``--max-voxels N`` is
``max_voxels=N``, a flag such as ``--skip-existing`` is ``skip_existing=True``, a repeatable
option takes a list (``set=['damping 0.9']``, ``knob={'follow_through': 0.5}``), and
``frames=(0, 30)`` is ``--frames 0-30``. They return what the command writes on stdout and
raise the clay.Error subclass of its exit status, with its message. Progress lines go to the
logging module's ``clay`` logger unless ``progress=`` says otherwise; Ctrl-C stops the work
with KeyboardInterrupt and leaves no partial file.

The functions, their signatures and docstrings are made from the CLI's option table when the
package is imported, so they always match the ``clay`` binary built from the same sources.
"""

from __future__ import annotations

import builtins
import logging
import os
import sys
from collections.abc import Callable
from typing import Any, cast

from . import _command_specs, _core

_logger = logging.getLogger("clay")

#: Where progress lines go: "log", a callable taking a clay.ProgressLine, or None (stderr).
#: (Any: it is checked when called, and anything else is a TypeError.)
Progress = Any


def _log_line(line: _core.ProgressLine) -> None:
    _logger.log(logging.WARNING if ": warning: " in line.text else logging.INFO, "%s", line.text)


def _sink(progress: Progress) -> Callable[[_core.ProgressLine], None] | None:
    if progress == "log":
        return _log_line
    if progress is None or callable(progress):
        return cast(Callable[[_core.ProgressLine], None] | None, progress)
    raise TypeError(f"progress={progress!r}: expected 'log', a callable or None")


def _external_dirs() -> list[str]:
    # clay-usd and other console scripts of this environment sit beside its interpreter.
    return [os.path.dirname(sys.executable)]


def run(*args: Any, progress: Progress = "log") -> str:
    """Runs ``clay ARGS...`` in this process with the CLI's own code, e.g.
    ``clay.run('info', 'examples/dancer.model', '--json')``, and returns what it writes on
    stdout. Raises the clay.Error subclass for its exit status. An external subcommand
    (``clay usd``) runs as a child process."""
    words = [_command_specs._text(a) for a in args]
    return _core.run(words, _sink(progress), _external_dirs())


_COMMANDS = _command_specs.load(_core.commands())


def _make(command: _command_specs.Command) -> Callable[..., str]:
    def call(*args: Any, progress: Progress = "log", **options: Any) -> str:
        return _core.run(command.argv(args, options), _sink(progress), _external_dirs())

    call.__name__ = call.__qualname__ = command.name
    call.__module__ = __name__
    call.__doc__ = command.doc()
    call.__signature__ = command.signature()  # type: ignore[attr-defined]
    return call


for _name, _command in _COMMANDS.items():
    globals()[_name] = _make(_command)


def usd(pattern: str | os.PathLike[str] | None = None, /, *, output: str | os.PathLike[str],
        fps: float | None = None, name: str | None = None,
        meters_per_unit: float | None = None, meshes: str | os.PathLike[str] | None = None,
        progress: Progress = "log") -> str:
    """``clay usd PATTERN -o STAGE`` in-process: writes a USD stage of the baked frames of
    ``pattern`` and the PLY meshes of ``meshes``, or with no ``pattern`` of the meshes
    alone (see clay.stage.write_stage for what it holds). Returns "" (the command writes
    nothing on stdout); its summary line goes to ``progress``."""
    from . import stage

    sink = _sink(progress)
    summary = stage.write_stage(pattern, output, fps=fps, name=name,
                                meters_per_unit=meters_per_unit, meshes=meshes)
    text = f"clay usd: {summary.describe()}"
    if sink is None:
        print(text, file=sys.stderr)
    else:
        sink(_Line(text))  # type: ignore[arg-type]
    return ""


class _Line:
    """A line of a Python-side command, shaped like clay.ProgressLine."""

    def __init__(self, text: str) -> None:
        self.text, self.done, self.total, self.step = text, 0, 0, False


# `from clay import *` must not shadow builtins (slice): those stay clay.slice.
__all__ = ["run", "usd", *(n for n in _COMMANDS if not hasattr(builtins, n))]
