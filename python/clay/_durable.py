# SPDX-License-Identifier: Apache-2.0
"""How the package's writers publish a finished temporary, as clay's own C++ writer does
(io/atomic_file.h): the mode of a new file (0666 less the umask), a rename over the output,
and the directory synced so that the rename survives a crash."""

from __future__ import annotations

import os


def umask() -> int:
    """The process's umask, read without changing it where Linux says (/proc)."""
    try:
        with open("/proc/self/status") as f:
            for line in f:
                if line.startswith("Umask:"):
                    return int(line.split()[1], 8)
    except (OSError, ValueError, IndexError):
        pass
    mask = os.umask(0)
    os.umask(mask)
    return mask


def publish(temp: str, output: str) -> None:
    """Renames `temp` (already written and fsynced, in `output`'s directory) over `output`
    with a new file's mode, then syncs the directory. Raises OSError."""
    os.chmod(temp, 0o666 & ~umask())
    os.replace(temp, output)
    dir_fd = os.open(os.path.dirname(os.path.abspath(output)), os.O_RDONLY)
    try:
        os.fsync(dir_fd)
    finally:
        os.close(dir_fd)
