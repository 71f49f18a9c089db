# SPDX-License-Identifier: Apache-2.0
"""The output files of a ``clay farm`` job, named by a frame pattern as clay names them
(dancer.####.vdb): which exist (a rerun resumes from them), and the temporaries a lost
worker's clay left behind.

clay writes every frame to a hidden temporary beside it (`.NAME.clay-PID-XXXXXX`) and
renames it into place when whole, holding flock(LOCK_EX) on the temporary while it writes.
A worker killed outright (SIGKILL, a crashed machine) cannot remove its temporary; once no
chunk of the job runs any more, the job removes those of its own frames that no one holds
locked, so only whole frames are left, as clay itself does (io/stale_temporaries.cpp): a
temporary another live process is writing (locked) is left alone."""

from __future__ import annotations

import errno
import fcntl
import os
import re
import stat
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
        """Removes the clay temporaries of these files that no process holds locked;
        returns their paths. A temporary that is locked (a live writer's), whose PID runs
        on this machine, not a regular file or not this user's is left alone and not
        returned."""
        removed = []
        listings: dict[str, list[str]] = {}
        for n in file_numbers:
            directory, name = os.path.split(self.path(n))
            directory = directory or "."
            if directory not in listings:
                try:
                    listings[directory] = [e for e in os.listdir(directory)
                                           if e.startswith(".") and MARKER in e]
                except OSError:
                    listings[directory] = []
            shape = temporary_of(name)
            for entry in listings[directory]:
                match = shape.fullmatch(entry)
                if match and not running_here(int(match.group(1))):
                    temp = os.path.join(directory, entry)
                    if remove_if_unlocked(temp):
                        removed.append(temp)
        return removed


#: What every clay temporary's name holds: `.NAME.clay-PID-XXXXXX`.
MARKER = ".clay-"
def temporary_stem(name: str) -> str:
    """The part of `name` its temporary carries: the name, or its first bytes when the
    temporary's name would be too long, as clay's writer shortens it (clay._core)."""
    return os.fsdecode(_core.temporary_stem(os.fsencode(name)))


def temporary_of(name: str) -> re.Pattern[str]:
    """The names of the temporaries clay writes for the file `name`."""
    return re.compile(re.escape("." + temporary_stem(name) + MARKER)
                      + r"([0-9]{1,7})-[A-Za-z0-9]{6}")


def running_here(pid: int) -> bool:
    """Whether a process `pid` runs on this machine (it may be the writer, between creating
    its temporary and locking it). A zombie does not: a killed worker's clay, reparented,
    may wait a while to be reaped."""
    if pid <= 0:
        return False
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        pass
    try:
        with open(f"/proc/{pid}/stat", "rb") as f:
            state = f.read().rsplit(b")", 1)[1].split()[0]
    except (OSError, IndexError):
        return True
    return state not in (b"Z", b"X")


def remove_if_unlocked(path: str) -> bool:
    """Removes the temporary `path` if it is a regular file of this user's that no process
    holds locked (taking the lock first, without waiting, so no writer can hold it while it
    goes). Returns whether it was removed."""
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK | os.O_CLOEXEC)
    except OSError:
        return False
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode) or st.st_uid != os.geteuid():
            return False
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as e:
            if e.errno in (errno.EWOULDBLOCK, errno.EAGAIN):
                return False  # a live writer holds it
            raise
        try:
            now = os.stat(path, follow_symlinks=False)
        except FileNotFoundError:
            return False
        if (now.st_dev, now.st_ino) != (st.st_dev, st.st_ino):
            return False  # replaced meanwhile: not the file locked
        try:
            os.unlink(path)
        except FileNotFoundError:
            return False
        return True
    except OSError:
        return False
    finally:
        os.close(fd)
