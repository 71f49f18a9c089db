// SPDX-License-Identifier: Apache-2.0
// Triangle meshes on disk: Wavefront OBJ and binary PLY, as MeshLab, Blender and Houdini
// read them. Writes go to a temporary file beside the target and are renamed over it, so a
// failed or interrupted write never leaves a partial file.
#pragma once

#include <string>

#include "core/triangle_mesh.h"

namespace clay::io {

/// Writes `mesh` as Wavefront OBJ (world units, as stored):
///   `v x y z` per point, or `v x y z r g b` when the mesh has colours (sRGB-encoded in
///   [0, 1], as MeshLab and Blender display them; not in the OBJ standard);
///   `vn nx ny nz` per point when it has normals;
///   `f a//a b//b c//c` (1-based, normal index = point index) with normals, else `f a b c`.
/// Components and velocities are not written (OBJ has no per-vertex attributes besides these;
/// use PLY). Coordinates
/// are written with float precision, as in PLY. Throws IoError (naming the path) when the
/// file cannot be written, ModelError when an attribute's size differs from the point count
/// or a triangle index is out of range.
void writeObj(const std::string& path, const TriangleMesh& mesh);

/// Writes `mesh` as PLY, format binary_little_endian 1.0:
///   element vertex: float x y z; float nx ny nz (if normals); uchar red green blue (if
///   colours: 8-bit sRGB codes, as Blender, MeshLab and Houdini read vertex colours); int
///   component (if components, -1 for none); float vx vy vz (if velocities, world units
///   per second);
///   element face: list uchar int vertex_indices (three per face).
/// Same errors as writeObj.
void writePly(const std::string& path, const TriangleMesh& mesh);

/// Reads a binary little-endian PLY: a vertex element whose x, y, z (and optionally nx ny
/// nz, red green blue, component, vx vy vz) are scalar properties of any PLY type, and a face
/// element with a list property vertex_indices (or vertex_index); polygons are split into
/// triangle fans; other elements and properties are skipped. Colours are read as sRGB
/// (uchar / 255, or floats in [0, 1]) and stored linear. Throws IoError for an unreadable, truncated, ASCII or
/// big-endian file, or an index out of range.
TriangleMesh readPly(const std::string& path);

/// "obj" or "ply" from the path's extension (case-insensitive). Throws ModelError for any
/// other extension, naming the choices.
std::string meshFormatFor(const std::string& path);

/// Writes with writeObj or writePly as meshFormatFor(path) says.
void writeMesh(const std::string& path, const TriangleMesh& mesh);

}  // namespace clay::io
