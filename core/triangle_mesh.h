// SPDX-License-Identifier: Apache-2.0
// A triangle mesh in world coordinates with optional per-vertex attributes: what `clay mesh`
// extracts from a frame (vdb/mesh.h), writes (OBJ, PLY), renders (Embree) and
// tetrahedralises (TetGen). Triangles are counter-clockwise seen from outside, so their
// normals point out of the isovolume.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/math.h"

namespace clay {

struct TriangleMesh {
  std::vector<Vec3> points;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  /// Optional, one per point when present (else empty): unit outward normals, colours
  /// (linear RGB in [0, 1]), the winning component index (-1 for none) and the velocity
  /// (world units per second).
  std::vector<Vec3> normals;
  std::vector<Vec3> colours;
  std::vector<std::int32_t> components;
  std::vector<Vec3> velocities;

  bool empty() const { return triangles.empty(); }
};

}  // namespace clay
