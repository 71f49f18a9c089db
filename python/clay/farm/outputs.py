# SPDX-License-Identifier: Apache-2.0
"""The output files of a ``clay farm`` job, named by a frame pattern as clay names them
(dancer.####.vdb): which exist (a rerun resumes from them), and the temporaries a lost
worker's clay left behind.

clay writes every frame to a hidden temporary beside it (`.NAME.clay-PID-XXXXXX`) and
renames it into place when whole. A worker killed outright (SIGKILL, a crashed machine)
cannot remove its temporary; once no chunk of the job runs any more, the job removes those
of its own frames, so only whole frames are left."""

from __future__ import annotations

import glob
import os
from collections.abc import Iterable

from .. import _core
from ..errors import UsageError


class Outputs:
    """The files of `pattern` (a frame token before the extension) for file numbers."""

    def __init__(self, pattern: str, option: str = "-o") -> None:
        extension = os.path.splitext(pattern)[1]
        try:
            self._pattern = _core.FramePattern(pattern, False, [extension or ".vdb"])
        except Exception as e:  # clay.InputError from io::FramePattern
            raise UsageError(f"{option} {pattern}: {getattr(e, 'message', e)}",
                             program="clay farm") from None
        self.pattern = pattern

    def path(self, file_number: int) -> str:
        return self._pattern.path(file_number)

    def missing(self, file_numbers: Iterable[int]) -> list[int]:
        return [n for n in file_numbers if not os.path.exists(self.path(n))]

    def remove_temporaries(self, file_numbers: Iterable[int]) -> list[str]:
        """Removes the clay temporaries of these files; returns their paths."""
        removed = []
        for n in file_numbers:
            directory, name = os.path.split(self.path(n))
            for temp in glob.glob(os.path.join(glob.escape(directory or "."),
                                               glob.escape(f".{name}.clay-") + "*")):
                try:
                    os.remove(temp)
                    removed.append(temp)
                except FileNotFoundError:
                    pass
        return removed
