# SPDX-License-Identifier: Apache-2.0
"""Writing the stage of clay.stage: the frames of a pattern found and read, the arguments
checked, the stage authored (clay.stage._usd_author) under a lock of its own (a hidden
``.STAGE.clay-lock`` beside it, waited for a bounded time) and written atomically."""

from __future__ import annotations

import errno
import fcntl
import math
import os
import resource
import stat
import sys
import tempfile
import time
from collections.abc import Iterator
from contextlib import contextmanager
from typing import TYPE_CHECKING

from .. import _core
from .._durable import publish
from ..errors import IoError, UsageError
from ._vdb_grids import FrameGrids, read_frame
from ._vdb_header import is_text, printable
from .summary import StageSummary

if TYPE_CHECKING:  # pxr is imported only when a stage is written
    from pxr import Sdf

#: Who says the errors of this module: what the user ran.
PROGRAM = "clay usd"

DEFAULT_FPS = 24.0
STAGE_EXTENSIONS = (".usda", ".usdc", ".usd")
#: What `clay mesh` writes; the patterns --meshes takes (PLY) and PATTERN does not.
MESH_EXTENSIONS = (".ply", ".obj")
#: Seconds to wait for another writer's lock on the stage before giving up (exit 3);
#: CLAY_STAGE_LOCK_TIMEOUT overrides it.
LOCK_TIMEOUT = 60.0


def frames_of(pattern: str, what: str = "frame",
              extensions: tuple[str, ...] = (".vdb",)) -> list[tuple[int | None, str]]:
    """(frame number, path) of every file of a frame pattern present, ascending. A pattern
    without a frame token names one file, whose number is None (a .vdb's comes from its
    `frame` metadata, else 1)."""
    try:
        seq = _core.FramePattern(pattern, True, list(extensions))
    except Exception as e:  # clay.InputError: a malformed pattern is a command-line error
        raise UsageError(f"{pattern}: {getattr(e, 'message', e)}", program=PROGRAM) from None
    found: list[tuple[int | None, str]]
    if seq.has_frame_token:
        found = [(f, seq.path(f)) for f in seq.existing_frames()]
    elif os.path.exists(pattern):
        found = [(None, pattern)]
    else:
        found = []
    if not found:
        raise UsageError(f"{pattern}: no {what} files found", program=PROGRAM)
    return found


def write_stage(pattern: str | os.PathLike[str] | None, output: str | os.PathLike[str], *,
                fps: float | None = None, name: str | None = None,
                meters_per_unit: float | None = None,
                meshes: str | os.PathLike[str] | None = None) -> StageSummary:
    """Writes (or rewrites) the stage `output` (.usda text, .usdc binary or .usd) for every
    .vdb frame of `pattern` present, and the PLY meshes of `meshes` if given. `pattern`
    None is a stage of the mesh sequence alone (`meshes` is then required): the same prims
    and layers, no Volume. Raises clay.UsageError for bad arguments or no frames,
    clay.IoError for unreadable frames or an unwritable stage."""
    pattern = None if pattern is None else os.fspath(pattern)
    output = os.fspath(output)
    meshes = None if meshes is None else os.fspath(meshes)
    _check_arguments(pattern, output, fps, meters_per_unit, meshes)
    _check_text({"PATTERN": pattern, "-o": output, "--name": name, "--meshes": meshes})
    from . import _usd_author  # imports pxr, which takes a moment: only when writing

    directory = os.path.dirname(os.path.abspath(output))
    try:
        os.makedirs(directory, exist_ok=True)
    except OSError as e:
        raise IoError(f"cannot write {output}: {directory}: {e.strerror or e}",
                      program=PROGRAM) from None
    with _locked(output):
        frames = ([read_frame(path, number) for number, path in frames_of(pattern)]
                  if pattern is not None else [])
        mesh_files = _mesh_files(meshes) if meshes is not None else []
        warnings: list[str] = []
        chosen_fps = fps if fps is not None else _metadata_fps(frames, warnings)
        stem = name or pattern_stem(pattern if pattern is not None else meshes or "")
        summary = _usd_author.author(
            output, frames, mesh_files, fps=chosen_fps, name=stem,
            meters_per_unit=1.0 if meters_per_unit is None else meters_per_unit,
            write=lambda layer: _write_atomically(layer, output),
            write_layer=_write_layer)
    summary.warnings[:0] = warnings
    return summary


def _mesh_files(meshes: str) -> list[tuple[int | None, str]]:
    """The PLY files of the --meshes pattern present (OBJ has no velocities or components,
    so it is refused)."""
    files = frames_of(meshes, "mesh", (".ply", ".obj"))
    if any(not p.lower().endswith(".ply") for _, p in files):
        raise UsageError(f"--meshes {meshes}: expected PLY files (clay mesh -o "
                         "NAME.####.ply)", program=PROGRAM)
    return files


def _check_text(paths: dict[str, str | None]) -> None:
    """USD names files in UTF-8 (asset paths, the layer's identifier): a path whose bytes
    are not UTF-8 cannot be written into a stage, nor the stage written to one. (Absolute:
    a relative path is as good as the current directory's name.)"""
    for what, path in paths.items():
        if path is None:
            continue
        if not is_text(path) or (what != "--name" and not is_text(os.path.abspath(path))):
            raise UsageError(f"{what} {printable(path)}: not UTF-8; USD names files in UTF-8 "
                             "(rename it)", program=PROGRAM)


def _check_arguments(pattern: str | None, output: str, fps: float | None,
                     meters_per_unit: float | None, meshes: str | None) -> None:
    if pattern is None and meshes is None:
        raise UsageError("nothing to write: give PATTERN (.vdb frames), --meshes "
                         "MESH_PATTERN (PLY meshes), or both", program=PROGRAM)
    if pattern is not None and pattern.lower().endswith(MESH_EXTENSIONS):
        raise UsageError(f"PATTERN {pattern}: expected .vdb frames; a stage of meshes alone "
                         f"is `clay usd --meshes '{pattern}' -o {output}`", program=PROGRAM)
    if not output.endswith(STAGE_EXTENSIONS):
        raise UsageError(f"-o {output}: expected a .usda, .usdc or .usd file",
                         program=PROGRAM)
    for flag, value in (("--fps", fps), ("--meters-per-unit", meters_per_unit)):
        if value is not None and not (value > 0 and value < float("inf")):
            raise UsageError(f"{flag} {value}: expected a positive number", program=PROGRAM)


def _metadata_fps(frames: list[FrameGrids], warnings: list[str]) -> float:
    """The first frame's `fps` metadata that is a positive finite number, else 24. Others
    (inf, NaN, 0, a string) are ignored, with a warning for the first."""
    for f in frames:
        value = f.metadata.get(_core.METADATA_KEYS["fps"])
        if value is None:
            continue
        if (isinstance(value, (int, float)) and not isinstance(value, bool)
                and math.isfinite(value) and value > 0):
            return float(value)
        if not warnings:
            warnings.append(f"{printable(f.path)}: fps metadata {printable(str(value))} is "
                            "not a positive finite number; ignored")
    return DEFAULT_FPS


def pattern_stem(pattern: str) -> str:
    """A frame pattern's name without frame token and extension: out/dancer.####.vdb (or
    .ply, .obj) -> dancer ("Clay" when nothing is left)."""
    base = os.path.basename(pattern)
    for token in ("#", "%"):
        if token in base:
            base = base[:base.index(token)]
    base = base.rsplit(".vdb", 1)[0]
    for ext in MESH_EXTENSIONS:
        if base.lower().endswith(ext):
            base = base[:-len(ext)]
    base = base.rstrip("._-")
    return base or "Clay"


def lock_path(output: str) -> str:
    """The lock of the stage `output`: `.NAME.clay-lock` beside it."""
    directory, base = os.path.split(os.path.abspath(output))
    return os.path.join(directory, f".{base}.clay-lock")


def _lock_timeout() -> float:
    text = os.environ.get("CLAY_STAGE_LOCK_TIMEOUT")
    if text is None:
        return LOCK_TIMEOUT
    try:
        value = float(text)
    except ValueError:
        value = -1.0
    if not (value >= 0 and math.isfinite(value)):
        raise UsageError(f"CLAY_STAGE_LOCK_TIMEOUT={text}: expected seconds (0 or more)",
                         program=PROGRAM)
    return value


def _open_lock(path: str, output: str) -> int:
    """The lock file, opened (created if missing) without following a link at its name."""
    flags = os.O_RDONLY | os.O_NOFOLLOW | os.O_CLOEXEC | os.O_NONBLOCK | os.O_NOCTTY
    try:
        try:
            fd = os.open(path, flags | os.O_CREAT, 0o666)
        except PermissionError:  # another user's, in a sticky directory: open it as it is
            fd = os.open(path, flags)
    except OSError as e:
        reason = ("a symbolic link, not followed" if e.errno == errno.ELOOP
                  else e.strerror or str(e))
        raise IoError(f"cannot write {output}: its lock {path}: {reason}",
                      program=PROGRAM) from None
    if not stat.S_ISREG(os.fstat(fd).st_mode):
        os.close(fd)
        raise IoError(f"cannot write {output}: its lock {path}: not a regular file",
                      program=PROGRAM)
    return fd


def _same_file(fd: int, path: str) -> bool:
    try:
        now = os.stat(path, follow_symlinks=False)
    except FileNotFoundError:
        return False
    held = os.fstat(fd)
    return (now.st_dev, now.st_ino) == (held.st_dev, held.st_ino)


@contextmanager
def _locked(output: str) -> Iterator[None]:
    """Holds the stage's lock file (flock, exclusive) for the block, so writers of the same
    stage (the chunks of a bake) take turns; never the directory, which anyone may lock.
    Waits up to CLAY_STAGE_LOCK_TIMEOUT (60) seconds, saying so, then raises IoError. The
    lock file is removed while still held, so none is left behind; a writer that locked a
    file so removed takes the new one instead."""
    path = lock_path(output)
    deadline = time.monotonic() + _lock_timeout()
    said = False
    while True:
        fd = _open_lock(path, output)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            os.close(fd)
            if time.monotonic() >= deadline:
                raise IoError(f"cannot write {output}: its lock {path} is still held by "
                              f"another process after {_lock_timeout():g} s (another clay "
                              "usd writing it, or a stuck one: see who with `fuser "
                              f"{path}`)", program=PROGRAM) from None
            if not said:
                print(f"{PROGRAM}: waiting for {path}: another process is writing "
                      f"{output} (up to {_lock_timeout():g} s)", file=sys.stderr, flush=True)
                said = True
            time.sleep(0.1)
            continue
        except OSError as e:
            os.close(fd)
            raise IoError(f"cannot write {output}: its lock {path}: {e.strerror or e}",
                          program=PROGRAM) from None
        if _same_file(fd, path):
            break
        os.close(fd)  # removed by the writer before: lock the new one
    try:
        yield
    finally:
        try:
            os.unlink(path)
        except OSError:
            pass
        os.close(fd)  # releases the lock


def _write_layer(layer: Sdf.Layer, path: str) -> None:
    """A layer of the stage's (a frame of its mesh sequence), written as the stage is, its
    directory made if missing."""
    try:
        os.makedirs(os.path.dirname(path), exist_ok=True)
    except OSError as e:
        raise IoError(f"cannot write {path}: {e.strerror or e}", program=PROGRAM) from None
    _write_atomically(layer, path)


def _write_atomically(layer: Sdf.Layer, output: str) -> None:
    """Exports the layer to a temporary beside `output` (same extension, so the same
    format), flushes it to disk and renames it over `output`, mode 0666 less the umask as
    clay's own files. Any failure is an IoError naming `output`; no temporary is left."""
    from pxr import Tf

    directory, base = os.path.split(os.path.abspath(output))
    ext = os.path.splitext(base)[1]
    temp = None
    try:
        fd, temp = tempfile.mkstemp(prefix=f".{base}.clay-{os.getpid()}-", suffix=ext,
                                    dir=directory)
        os.close(fd)
        try:
            exported = layer.Export(temp)
        except Tf.ErrorException as e:
            raise IoError(f"cannot write {output}: {_reason(temp, e)}",
                          program=PROGRAM) from None
        if not exported:
            raise IoError(f"cannot write {output}: {_reason(temp, None)}", program=PROGRAM)
        with open(temp, "rb+") as f:
            os.fsync(f.fileno())
        publish(temp, output)
        temp = None
    except IoError:
        raise
    except OSError as e:
        raise IoError(f"cannot write {output}: {e.strerror or e}", program=PROGRAM) from None
    finally:
        if temp is not None:
            try:
                os.unlink(temp)
            except OSError:
                pass


def _reason(temp: str, error: Exception | None) -> str:
    """Why USD could not export to `temp`: the file size limit or the disk's state when
    they say (too large, no space), else USD's own words."""
    soft, _ = resource.getrlimit(resource.RLIMIT_FSIZE)
    try:
        if soft != resource.RLIM_INFINITY and os.stat(temp).st_size >= soft:
            return os.strerror(errno.EFBIG)
    except OSError:
        pass
    try:
        fs = os.statvfs(temp)
        if fs.f_bavail == 0 or fs.f_favail == 0:
            return os.strerror(errno.ENOSPC)
    except OSError:
        pass
    if error is None:
        return "USD could not export the layer"
    lines = [line.strip() for line in str(error).splitlines() if line.strip()]
    return lines[-1] if lines else "USD could not export the layer"

