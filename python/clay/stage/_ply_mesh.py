# SPDX-License-Identifier: Apache-2.0
"""A PLY triangle mesh of `clay mesh` (or any PLY) as NumPy arrays for USD, read with
plyfile: points, faces, and the per-vertex normals (nx ny nz), colours (red green blue,
sRGB-encoded as Clay, Blender and MeshLab write them: uchar / 255 or floats in [0, 1],
decoded to the linear values USD's displayColor holds, as Clay's own io::readPly does) and
velocities (vx vy vz, world units per second) and winning components (`component`, the
index into the frame's component names) when the file has them."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
from plyfile import PlyData, PlyParseError

from ..errors import IoError

Floats = npt.NDArray[np.float32]
Ints = npt.NDArray[np.int32]

#: Who says the errors of this module: what the user ran.
PROGRAM = "clay usd"


@dataclass
class PlyMesh:
    points: Floats                    # (V, 3)
    counts: Ints                      # (F,) vertices per face
    indices: Ints                     # (sum counts,)
    normals: Floats | None = None
    colours: Floats | None = None
    velocities: Floats | None = None
    components: Ints | None = None

    def winding(self) -> float:
        """Positive when the faces wind counter-clockwise round the vertex normals (USD's
        default orientation), negative when clockwise; 0 without normals or faces."""
        if self.normals is None or not len(self.counts) or not np.all(self.counts == 3):
            return 0.0
        tri = self.indices.reshape(-1, 3)
        a, b, c = (self.points[tri[:, k]].astype(np.float64) for k in range(3))
        face = np.cross(b - a, c - a)
        return float(np.sum(face * self.normals[tri[:, 0]]))


def srgb_to_linear(c: Floats) -> Floats:
    """IEC 61966-2-1's decoding, the inverse of core/colour.h's linearToSrgb."""
    c = np.clip(c, 0, 1)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4).astype(np.float32)


def _columns(vertex: npt.NDArray[np.void], names: tuple[str, str, str]) -> Floats | None:
    if not all(n in (vertex.dtype.names or ()) for n in names):
        return None
    return np.stack([np.asarray(vertex[n], dtype=np.float32) for n in names], axis=1)


def read_ply(path: str) -> PlyMesh:
    try:
        ply = PlyData.read(path)
        vertex = ply["vertex"].data
        faces = ply["face"].data
    except (OSError, PlyParseError, KeyError, ValueError) as e:
        raise IoError(f"{path}: cannot read as a PLY mesh: {e}", program=PROGRAM) from None
    key = "vertex_indices" if "vertex_indices" in faces.dtype.names else "vertex_index"
    if key not in faces.dtype.names:
        raise IoError(f"{path}: the PLY's faces have no vertex_indices", program=PROGRAM)
    lists = faces[key]
    counts = np.fromiter((len(f) for f in lists), dtype=np.int32, count=len(lists))
    indices = (np.concatenate(lists).astype(np.int32) if len(lists)
               else np.zeros(0, dtype=np.int32))
    points = _columns(vertex, ("x", "y", "z"))
    if points is None:
        raise IoError(f"{path}: the PLY has no x y z", program=PROGRAM)
    mesh = PlyMesh(points, counts, indices,
                   _columns(vertex, ("nx", "ny", "nz")), _columns(vertex, ("red", "green", "blue")),
                   _columns(vertex, ("vx", "vy", "vz")))
    if "component" in (vertex.dtype.names or ()):
        # A copy: pxr takes no strided view of the packed vertex records.
        mesh.components = np.ascontiguousarray(vertex["component"], dtype=np.int32)
    if mesh.colours is not None:
        if vertex["red"].dtype == np.uint8:
            mesh.colours = mesh.colours / np.float32(255)
        mesh.colours = srgb_to_linear(mesh.colours)
    if len(indices) and (indices.min() < 0 or indices.max() >= len(mesh.points)):
        raise IoError(f"{path}: a face index is out of range", program=PROGRAM)
    return mesh
