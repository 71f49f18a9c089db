# SPDX-License-Identifier: Apache-2.0
"""Writing the stage of clay.stage: the frames of a pattern found and read, the arguments
checked, the stage authored (clay.stage._usd_author) under a lock on its directory and
written atomically."""

from __future__ import annotations

import fcntl
import os
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from typing import TYPE_CHECKING

from .. import _core
from ..errors import IoError, UsageError
from ._vdb_grids import FrameGrids, read_frame
from .summary import StageSummary

if TYPE_CHECKING:  # pxr is imported only when a stage is written
    from pxr import Sdf

#: Who says the errors of this module: what the user ran.
PROGRAM = "clay usd"

DEFAULT_FPS = 24.0
STAGE_EXTENSIONS = (".usda", ".usdc", ".usd")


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


def write_stage(pattern: str | os.PathLike[str], output: str | os.PathLike[str], *,
                fps: float | None = None, name: str | None = None,
                meters_per_unit: float | None = None,
                meshes: str | os.PathLike[str] | None = None) -> StageSummary:
    """Writes (or rewrites) the stage `output` (.usda text, .usdc binary or .usd) for every
    .vdb frame of `pattern` present, and the PLY meshes of `meshes` if given. Raises
    clay.UsageError for bad arguments or no frames, clay.IoError for unreadable frames or
    an unwritable stage."""
    pattern, output = os.fspath(pattern), os.fspath(output)
    _check_arguments(output, fps, meters_per_unit)
    from . import _usd_author  # imports pxr, which takes a moment: only when writing

    directory = os.path.dirname(os.path.abspath(output))
    os.makedirs(directory, exist_ok=True)
    with _locked(directory):
        frames = [read_frame(path, number) for number, path in frames_of(pattern)]
        mesh_files = (frames_of(os.fspath(meshes), "mesh", (".ply", ".obj"))
                      if meshes is not None else [])
        if any(not p.lower().endswith(".ply") for _, p in mesh_files):
            raise UsageError(f"--meshes {meshes}: expected PLY files (clay mesh -o "
                             "NAME.####.ply)", program=PROGRAM)
        chosen_fps = fps if fps is not None else _metadata_fps(frames)
        stem = name or pattern_stem(pattern)
        summary = _usd_author.author(
            output, frames, mesh_files, fps=chosen_fps, name=stem,
            meters_per_unit=1.0 if meters_per_unit is None else meters_per_unit,
            write=lambda layer: _write_atomically(layer, output))
    return summary


def _check_arguments(output: str, fps: float | None, meters_per_unit: float | None) -> None:
    if not output.endswith(STAGE_EXTENSIONS):
        raise UsageError(f"-o {output}: expected a .usda, .usdc or .usd file",
                         program=PROGRAM)
    for flag, value in (("--fps", fps), ("--meters-per-unit", meters_per_unit)):
        if value is not None and not (value > 0 and value < float("inf")):
            raise UsageError(f"{flag} {value}: expected a positive number", program=PROGRAM)


def _metadata_fps(frames: list[FrameGrids]) -> float:
    for f in frames:
        value = f.metadata.get(_core.METADATA_KEYS["fps"])
        if isinstance(value, (int, float)) and value > 0:
            return float(value)
    return DEFAULT_FPS


def pattern_stem(pattern: str) -> str:
    """A frame pattern's name without frame token and extension: out/dancer.####.vdb ->
    dancer ("Clay" when nothing is left)."""
    base = os.path.basename(pattern)
    for token in ("#", "%"):
        if token in base:
            base = base[:base.index(token)]
    base = base.rsplit(".vdb", 1)[0].rstrip("._-")
    return base or "Clay"


@contextmanager
def _locked(directory: str) -> Iterator[None]:
    fd = os.open(directory, os.O_RDONLY)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)
        yield
    finally:
        os.close(fd)  # releases the lock


def _write_atomically(layer: Sdf.Layer, output: str) -> None:
    """Exports the layer to a temporary beside `output` (same extension, so the same
    format), flushes it to disk and renames it over `output`."""
    directory, base = os.path.split(os.path.abspath(output))
    ext = os.path.splitext(base)[1]
    fd, temp = tempfile.mkstemp(prefix=f".{base}.clay-{os.getpid()}-", suffix=ext, dir=directory)
    os.close(fd)
    try:
        if not layer.Export(temp):
            raise IoError(f"cannot write {output}", program=PROGRAM)
        with open(temp, "rb+") as f:
            os.fsync(f.fileno())
        os.chmod(temp, 0o644 & ~_umask())
        os.replace(temp, output)
        dir_fd = os.open(directory, os.O_RDONLY)
        try:
            os.fsync(dir_fd)
        finally:
            os.close(dir_fd)
    except IoError:
        raise
    except OSError as e:
        raise IoError(f"cannot write {output}: {e.strerror or e}", program=PROGRAM) from None
    finally:
        if os.path.exists(temp):
            os.unlink(temp)


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask
