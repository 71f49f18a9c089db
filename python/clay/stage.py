"""USD stages of baked Clay sequences, written with usd-core (``pxr``): what ``clay usd``
and ``clay bake --usd`` write, for Houdini Solaris, Blender, usdview, Omniverse and
RenderMan (docs/pipeline.md).

The stage holds, under its default prim ``/World``:

- ``/World/<name>``, a ``UsdVol.Volume`` whose ``field:<grid>`` relationships point at one
  ``UsdVol.OpenVDBAsset`` per grid the frames hold (``density``, ``surface``, ``field``,
  ``component``, ``Cd``, ``vel``, ...): ``fieldName`` the grid's name, ``fieldDataType`` from
  its value type, ``fieldClass`` for fog volumes and level sets, ``vectorDataRoleHint``
  Vector for ``vel`` and Color for ``Cd``, and ``filePath`` sampled at every frame's time
  code with the frame file's path relative to the stage (``./dancer.0001.vdb``). The
  volume's ``extent`` is sampled per frame from the grids' active bounds.
- with ``meshes``, ``/World/<name>_mesh``, a ``UsdGeom.Mesh`` whose points, topology,
  normals, ``displayColor`` (the PLY's colours, linear) and ``velocities`` (a PLY's vx vy
  vz) are sampled per frame of the mesh sequence.

Time codes are the frame numbers of the files; ``startTimeCode``/``endTimeCode`` span the
frames present; ``timeCodesPerSecond`` = ``framesPerSecond`` = ``fps`` (given, else the
frames' ``fps`` metadata, else 24); ``upAxis`` is Y and ``metersPerUnit`` as given (1 by
default: one Clay world unit is a metre, as Houdini and Blender assume).

The stage is written whole or not at all (a temporary beside it renamed over it), and
scanning the frames plus writing happens under a lock on the stage's directory, so chunks of
a bake finishing together leave a stage with every frame any of them wrote.
"""

from __future__ import annotations

import fcntl
import os
import tempfile
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Iterator

from . import _core
from ._vdb_grids import FrameGrids, read_frame
from .errors import IoError, UsageError

DEFAULT_FPS = 24.0
STAGE_EXTENSIONS = (".usda", ".usdc", ".usd")


@dataclass
class StageSummary:
    """What write_stage wrote."""

    path: str
    volume: str                     # the Volume prim's path
    frames: list[int]               # time codes of the volume frames
    fields: list[str]               # grid names, one OpenVDBAsset each
    fps: float
    mesh: str = ""                  # the Mesh prim's path, "" without meshes
    mesh_frames: list[int] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)

    def describe(self) -> str:
        span = (f"frames {self.frames[0]}-{self.frames[-1]}" if len(self.frames) > 1
                else f"frame {self.frames[0]}")
        text = (f"wrote {self.path}: {self.volume} ({', '.join(self.fields)}) over {span} "
                f"at {self.fps:g} fps")
        if self.mesh:
            text += f"; {self.mesh} over {len(self.mesh_frames)} frames"
        return text


def frames_of(pattern: str, what: str = "frame",
              extensions: tuple[str, ...] = (".vdb",)) -> list[tuple[int | None, str]]:
    """(frame number, path) of every file of a frame pattern present, ascending. A pattern
    without a frame token names one file, whose number is None (a .vdb's comes from its
    `frame` metadata, else 1)."""
    try:
        seq = _core.FramePattern(pattern, True, list(extensions))
    except Exception as e:  # clay.InputError: a malformed pattern is a command-line error
        raise UsageError(f"clay usd: {pattern}: {getattr(e, 'message', e)}",
                         message=f"{pattern}: {getattr(e, 'message', e)}") from None
    if seq.has_frame_token:
        found = [(f, seq.path(f)) for f in seq.existing_frames()]
    elif os.path.exists(pattern):
        found = [(None, pattern)]
    else:
        found = []
    if not found:
        raise UsageError(f"clay usd: {pattern}: no {what} files found",
                         message=f"{pattern}: no {what} files found")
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
            raise UsageError(f"clay usd: --meshes {meshes}: expected PLY files (clay mesh -o "
                             "NAME.####.ply)", message=f"--meshes {meshes}: expected PLY files")
        chosen_fps = fps if fps is not None else _metadata_fps(frames)
        stem = name or _stem(pattern)
        summary = _usd_author.author(
            output, frames, mesh_files, fps=chosen_fps, name=stem,
            meters_per_unit=1.0 if meters_per_unit is None else meters_per_unit,
            write=lambda layer: _write_atomically(layer, output))
    return summary


def _check_arguments(output: str, fps: float | None, meters_per_unit: float | None) -> None:
    if not output.endswith(STAGE_EXTENSIONS):
        raise UsageError(f"clay usd: -o {output}: expected a .usda, .usdc or .usd file",
                         message=f"-o {output}: expected a .usda, .usdc or .usd file")
    for flag, value in (("--fps", fps), ("--meters-per-unit", meters_per_unit)):
        if value is not None and not (value > 0 and value < float("inf")):
            raise UsageError(f"clay usd: {flag} {value}: expected a positive number",
                             message=f"{flag} {value}: expected a positive number")


def _metadata_fps(frames: list[FrameGrids]) -> float:
    for f in frames:
        value = f.metadata.get("fps")
        if isinstance(value, (int, float)) and value > 0:
            return float(value)
    return DEFAULT_FPS


def _stem(pattern: str) -> str:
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


def _write_atomically(layer: object, output: str) -> None:
    """Exports the layer to a temporary beside `output` (same extension, so the same
    format), flushes it to disk and renames it over `output`."""
    directory, base = os.path.split(os.path.abspath(output))
    ext = os.path.splitext(base)[1]
    fd, temp = tempfile.mkstemp(prefix=f".{base}.clay-{os.getpid()}-", suffix=ext, dir=directory)
    os.close(fd)
    try:
        if not layer.Export(temp):  # type: ignore[attr-defined]
            raise IoError(f"clay usd: cannot write {output}", message=f"cannot write {output}")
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
        raise IoError(f"clay usd: cannot write {output}: {e.strerror or e}",
                      message=f"cannot write {output}: {e.strerror or e}") from None
    finally:
        if os.path.exists(temp):
            os.unlink(temp)


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask
