// SPDX-License-Identifier: Apache-2.0
// Tetrahedral meshes of the volume a closed triangle mesh encloses, made with TetGen 1.5:
// what `clay tet` writes for simulation (TetGen .node/.ele, VTK .vtu through viewer/) and
// what `clay volume` measures.
//
// Orientation convention: a tet (a, b, c, d) is positively oriented when
// (b - a) . ((c - a) x (d - a)) > 0, i.e. a, b, c are counter-clockwise seen from d. This is
// both TetGen's output convention and VTK's VTK_TETRA one, so no reordering is needed.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/math.h"
#include "core/triangle_mesh.h"

namespace clay::tet {

/// Points (world units) and tets (indices into points, positively oriented, see above).
struct TetMesh {
  std::vector<Vec3> points;
  std::vector<std::array<std::uint32_t, 4>> tets;
  /// Optional region attribute per tet (empty when there are no regions; tetrahedralize
  /// never sets it, since a TriangleMesh bounds a single region).
  std::vector<std::int32_t> tetRegion;
};

struct TetOptions {
  /// Upper bound on circumradius / shortest edge of the tets (TetGen -q). Debian's TetGen
  /// 1.5.0 keeps it for every tet at >= 1.5 (tested); below, some tets near the boundary
  /// exceed it. TetGen only refines when needed: the 6 tets of a cube already satisfy 2.
  /// 0 disables quality refinement (unless maxVolume is set).
  double minRadiusEdgeRatio = 2.0;
  /// Upper bound on a tet's volume in world units cubed (TetGen -a); 0 means none. Not a
  /// hard bound in TetGen 1.5.0: a few tets whose split it rejects stay larger (measured:
  /// 1 tet of 2715 at 1.24x).
  double maxVolume = 0;
  /// Keep TetGen's progress report off stdout (TetGen -Q). Library callers want true.
  bool quiet = true;
};

/// The most tets tetrahedralize agrees to aim for (enclosed volume / maxVolume).
inline constexpr double kMaxEstimatedTets = 50e6;

/// Tetrahedralises the volume `surface` encloses (world units). The surface must be closed
/// (every edge shared by an even number of triangles, after merging exactly coincident
/// points) and not self-intersecting; triangle orientation does not matter to TetGen, but
/// Clay's meshes are counter-clockwise seen from outside.
/// Switches: "pQ" ("p" when !quiet), "q<ratio>" when minRadiusEdgeRatio > 0, "a<volume>"
/// when maxVolume > 0 (TetGen then also refines for quality, with ratio 2 if none is given).
/// No -Y: Debian's TetGen 1.5.0 then adds no Steiner point at all, so -q and -a would do
/// nothing. TetGen may therefore split boundary triangles, but the points it adds lie on
/// them (planar facets), so the tet volume still equals the surface's enclosed volume to
/// rounding; the input points come first in `points`, unchanged.
/// TetGen runs in a forked child process because Debian's TetGen 1.5.0 crashes (double
/// free) instead of throwing when it meets an error; the child's stdout goes to /dev/null
/// when quiet. Self-intersections are found first with TetGen's -d.
/// Throws ModelError for an empty mesh, non-finite points, indices out of range, an open
/// surface, a self-intersecting one ("TetGen error code 3") or any other TetGen failure;
/// RefusedError before any work when enclosed volume / maxVolume exceeds kMaxEstimatedTets.
TetMesh tetrahedralize(const TriangleMesh& surface, const TetOptions& options);

/// Volume enclosed by a closed triangle mesh (world units cubed) by the divergence theorem:
/// positive for counter-clockwise-from-outside triangles, negative for the reverse.
double enclosedVolume(const TriangleMesh& surface);

/// Size and quality of a tet mesh. Angles in degrees, volume in world units cubed.
struct TetStats {
  size_t tets = 0, points = 0;
  double volume = 0;  ///< Sum of |signed tet volume|.
  double minDihedralDeg = 0, maxDihedralDeg = 0;
  /// Circumradius / shortest edge (TetGen's -q measure; sqrt(6)/4 ~ 0.612 for a regular tet).
  double maxRadiusEdgeRatio = 0, meanRadiusEdgeRatio = 0;
  /// Tets whose signed volume is <= 0 (should be 0 for tetrahedralize's output).
  size_t nonPositiveTets = 0;
};

/// Measures `mesh` (any size; parallel, deterministic). Zero-volume tets count as
/// non-positive and get an infinite radius-edge ratio. An empty mesh gives all zeros.
TetStats tetStats(const TetMesh& mesh);

/// Writes TetGen's text formats, each after a '#' comment line saying indices start at 0:
/// `basePath + ".node"` (header "<points> 3 0 0", then
/// "<index> x y z") and `basePath + ".ele"` (header "<tets> 4 0", then "<index> n0 n1 n2 n3"),
/// indices starting at 0 (TetGen's firstnumber 0: its readers take the first index in the
/// file as firstnumber). Corners are written as in TetMesh (TetGen's orientation). When
/// tetRegion is set, it is written as the one tet attribute. Coordinates use
/// 17 significant digits (exact round trip). Each file goes to a temporary beside it and is
/// renamed into place; throws IoError (and leaves no temporary) when a file cannot be
/// written.
void writeTetGenFiles(const std::string& basePath, const TetMesh& mesh);

}  // namespace clay::tet
