# SPDX-License-Identifier: Apache-2.0
"""What the grids of a .vdb frame are, for the USD stage: names, value types, classes and
world-space active bounds, from the file's grid descriptors (clay._core.read_vdb_header,
OpenVDB itself; no voxels are read)."""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field
from typing import Any

from .. import _core
from ..errors import IoError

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
    around its index) under a 4x4 row-vector index-to-world matrix; None if empty."""
    if any(int(index_min[a]) > int(index_max[a]) for a in range(3)):
        return None
    corners = []
    for pick in itertools.product((0, 1), repeat=3):
        ijk = [(index_max[a] + 0.5) if pick[a] else (index_min[a] - 0.5) for a in range(3)]
        corners.append([sum(ijk[r] * matrix[r][c] for r in range(3)) + matrix[3][c]
                        for c in range(3)])
    lo = tuple(min(c[a] for c in corners) for a in range(3))
    hi = tuple(max(c[a] for c in corners) for a in range(3))
    return lo, hi

def read_frame(path: str, number: int | None) -> FrameGrids:
    """The grids of one frame file. `number` None: the file's `frame` metadata, else 1."""
    try:
        header = _core.read_vdb_header(path)
    except IoError:
        raise
    meta = header["metadata"]
    if number is None:
        frame_key = _core.METADATA_KEYS["frame"]  # the file's number
        number = int(meta[frame_key]) if isinstance(meta.get(frame_key), int) else 1
    frame = FrameGrids(number, path, metadata=meta)
    for g in header["grids"]:
        m = g["metadata"]
        bounds = None
        if "file_bbox_min" in m and "file_bbox_max" in m:
            bounds = world_bounds(m["file_bbox_min"], m["file_bbox_max"], g["index_to_world"])
        frame.grids.append(GridInfo(g["name"], g["type"], g["class"], g["vector_type"], bounds))
    return frame
