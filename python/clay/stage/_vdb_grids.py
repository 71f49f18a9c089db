# SPDX-License-Identifier: Apache-2.0
"""What the grids of a .vdb frame are, for the USD stage: names, value types, classes and
world-space active bounds, from the file's grid descriptors (clay._core.read_vdb_header,
OpenVDB itself; no voxels are read). Names and metadata that are not UTF-8, which that call
cannot hand to Python, are read by clay.stage._vdb_header instead; bounds metadata that is
not finite index coordinates is ignored, with a warning."""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field
from typing import Any

from .. import _core
from ._vdb_header import finite, printable, read_header

Vec3 = tuple[float, float, float]


@dataclass
class GridInfo:
    name: str
    type: str           # OpenVDB's value type name: float, int32, vec3s, ...
    grid_class: str     # fog volume, level set, unknown, ...
    vector_type: str
    bounds: tuple[Vec3, Vec3] | None  # world-space box of the active voxels; None if empty


@dataclass
class FrameGrids:
    number: int         # the frame's time code
    path: str
    grids: list[GridInfo] = field(default_factory=list)
    metadata: dict[str, Any] = field(default_factory=dict)
    warnings: list[str] = field(default_factory=list)

    def bounds(self) -> tuple[Vec3, Vec3] | None:
        """The union of the grids' world bounds, None when every grid is empty."""
        boxes = [g.bounds for g in self.grids if g.bounds is not None]
        if not boxes:
            return None
        lo = tuple(min(b[0][a] for b in boxes) for a in range(3))
        hi = tuple(max(b[1][a] for b in boxes) for a in range(3))
        return lo, hi  # type: ignore[return-value]


def world_bounds(index_min: Any, index_max: Any, matrix: Any) -> tuple[Vec3, Vec3] | None:
    """The world box of the voxels index_min..index_max (inclusive; a voxel spans ±0.5
    around its index) under a 4x4 row-vector index-to-world matrix; None if empty. Raises
    ValueError when they are not three finite numbers each and a finite 4x4 matrix, or the
    box is not finite."""
    if not (_numbers(index_min, 3) and _numbers(index_max, 3)
            and isinstance(matrix, (tuple, list)) and len(matrix) == 4
            and all(_numbers(row, 4) for row in matrix)):
        raise ValueError("not finite coordinates")
    if any(index_min[a] > index_max[a] for a in range(3)):
        return None
    corners = []
    for pick in itertools.product((0, 1), repeat=3):
        ijk = [(index_max[a] + 0.5) if pick[a] else (index_min[a] - 0.5) for a in range(3)]
        corners.append([sum(ijk[r] * matrix[r][c] for r in range(3)) + matrix[3][c]
                        for c in range(3)])
    lo = tuple(min(c[a] for c in corners) for a in range(3))
    hi = tuple(max(c[a] for c in corners) for a in range(3))
    if not finite(*lo, *hi):
        raise ValueError("not a finite box")
    return lo, hi


def _numbers(value: Any, n: int) -> bool:
    """Whether `value` is a sequence of `n` finite numbers."""
    return isinstance(value, (tuple, list)) and len(value) == n and finite(*value)


def _header(path: str) -> dict[str, Any]:
    try:
        return _core.read_vdb_header(path)
    except (UnicodeDecodeError, RuntimeError) as e:
        # Names or string metadata that are not UTF-8 (nanobind cannot make them a str):
        # read again here, every byte kept.
        if isinstance(e, RuntimeError) and "conversion" not in str(e):
            raise
        return read_header(path)


def read_frame(path: str, number: int | None) -> FrameGrids:
    """The grids of one frame file. `number` None: the file's `frame` metadata, else 1."""
    header = _header(path)
    meta = header["metadata"]
    if number is None:
        frame_key = _core.METADATA_KEYS["frame"]  # the file's number
        value = meta.get(frame_key)
        number = int(value) if isinstance(value, int) and not isinstance(value, bool) else 1
    frame = FrameGrids(number, path, metadata=meta)
    for g in header["grids"]:
        m = g["metadata"]
        bounds = None
        if "file_bbox_min" in m and "file_bbox_max" in m:
            try:
                bounds = world_bounds(m["file_bbox_min"], m["file_bbox_max"],
                                      g["index_to_world"])
            except ValueError:
                frame.warnings.append(
                    f"{printable(path)}: grid {printable(g['name'])}: its bounds "
                    f"(file_bbox_min {printable(str(m['file_bbox_min']))}, file_bbox_max "
                    f"{printable(str(m['file_bbox_max']))}, under its transform) are not finite "
                    "numbers; left out of the extent")
        frame.grids.append(GridInfo(g["name"], g["type"], g["class"], g["vector_type"], bounds))
    return frame
