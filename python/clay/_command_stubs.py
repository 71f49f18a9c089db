# SPDX-License-Identifier: Apache-2.0
"""Build step: writes commands.pyi, the stub of clay.commands, from the CLI's own options.

Usage: python _command_stubs.py DIR_OF_BUILT_CORE OUTPUT.pyi (run by python/CMakeLists.txt,
importing the freshly built _core as a top-level module).
"""

import sys

HEADER = '''"""Stub of clay.commands, generated from the clay command line's options at build time
(python/clay/_command_stubs.py). Do not edit."""

import collections.abc
import os
from typing import Callable, Literal

from ._core import ProgressLine

Progress = Literal["log"] | Callable[[ProgressLine], None] | None

def run(*args: str | os.PathLike[str] | float | int, progress: Progress = "log") -> str:
    """`clay ARGS...` in-process; returns its stdout. See clay.commands.run."""

def usd(pattern: str | os.PathLike[str] | None = None, /, *, output: str | os.PathLike[str],
        fps: float | None = None, name: str | None = None,
        meters_per_unit: float | None = None,
        meshes: str | os.PathLike[str] | None = None, progress: Progress = "log") -> str:
    """`clay usd` in-process: a USD stage of baked frames, their meshes, or the meshes
    alone. See clay.stage.write_stage."""

'''


def main() -> None:
    core_dir, output = sys.argv[1], sys.argv[2]
    sys.path.insert(0, core_dir)
    import _command_specs  # noqa: E402  (beside this script)
    import _core  # noqa: E402  (the module just built)

    commands = _command_specs.load(_core.commands())
    text = HEADER + "\n".join(c.stub() for c in commands.values())
    with open(output, "w", encoding="utf-8") as f:
        f.write(text)


if __name__ == "__main__":
    main()
