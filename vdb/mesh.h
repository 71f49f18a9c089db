// SPDX-License-Identifier: Apache-2.0
// The isosurface of a frame as a closed, consistently oriented triangle mesh (OpenVDB's
// volumeToMesh), its per-vertex attributes (normals, colours, winning components) taken
// from the analytic ABC field or from a frame's grids, and the checks `clay mesh` reports.
#pragma once

#include <openvdb/openvdb.h>

#include <cstddef>
#include <cstdint>
#include <functional>

#include "core/field.h"
#include "core/scene.h"
#include "core/triangle_mesh.h"
#include "frames/frame.h"

namespace clay::vdb {

/// The surface F = iso of a fog density (inside where density >= iso; the background 0 is
/// outside) as triangles, counter-clockwise seen from outside, in world coordinates (the
/// grid's transform). Each quad of the mesher becomes two triangles split along its 0-2
/// diagonal; triangles with a repeated vertex and points no triangle uses are dropped.
/// `adaptivity` in [0, 1]: 0 meshes uniformly at voxel resolution (watertight on a closed
/// isosurface); larger values merge flat regions into fewer, larger polygons (may leave
/// cracks where resolutions meet). No attributes are filled. Throws ModelError when iso is
/// not > 0 or adaptivity is outside [0, 1] (or either is not finite).
TriangleMesh meshFromDensity(const openvdb::FloatGrid& density, double iso, double adaptivity);

/// The memory (bytes) meshing `grid` and rendering the mesh may take, estimated before
/// anything is allocated: per leaf the mesher visits and per active voxel (active tiles
/// counted as the leaves they span), with margin. Saturates.
std::uint64_t meshMemoryEstimate(const openvdb::FloatGrid& grid);

/// Throws RefusedError saying the estimate and `budget` (bytes) when meshMemoryEstimate
/// exceeds it. Every mesher here checks defaultMemoryBudget() first.
void checkMeshBudget(const openvdb::FloatGrid& grid, std::uint64_t budget);

/// The zero level of a narrow-band level set (negative inside, as the sampler
/// makes and `.vdb` frames carry as "surface"), same conventions as meshFromDensity. The
/// grid is meshed as a level set whatever its class metadata says. Throws ModelError when
/// adaptivity is outside [0, 1].
TriangleMesh meshFromLevelSet(const openvdb::FloatGrid& surface, double adaptivity);

/// Selects a polygon by its centroid, in the grid's index space.
using PolygonFilter = std::function<bool(const openvdb::Vec3d& centroid)>;

/// meshFromLevelSet at adaptivity 0, keeping only the polygons (before they are split into
/// triangles) that `keep` selects. A polygon's vertices, and so its centroid, depend on the
/// voxels within two of it only: meshing overlapping pieces of a grid with filters that
/// partition space gives, together, exactly the polygons of the whole (vdb/mesh_pieces.h).
TriangleMesh meshFromLevelSetWhere(const openvdb::FloatGrid& surface, const PolygonFilter& keep);

/// Fills normals, colours and components of every vertex from the analytic field:
/// normal = -grad F / |grad F| (the field decreases outwards), colour = the mean of the
/// colours of the components influencing the point weighted by their undeformed fields
/// F_C > 0 (blendColours, as the Cd grid), grey (0.5, 0.5, 0.5) where none does,
/// component = the winner (-1 for none); colours weighted over the winner's members only
/// (SceneField::winnerGroup), so they change crisply across a contact surface. Where the gradient
/// vanishes the normal is the area-weighted mean of the adjacent triangles' normals. Preconditions:
/// `field` was made from `scene`; points in world coordinates. Parallel over vertices.
void addFieldAttributes(TriangleMesh& mesh, const SceneField& field, const Scene& scene);

/// Which of a frame's grids a mesh is extracted from: the level set `surface` at 0, the fog
/// `density` at one half (both the union, without contact walls or cavities), or the raw
/// ABC `field` at its isovalue (with the contact surfaces as internal walls).
enum class MeshSource : std::uint8_t { Surface, Density, Field };

/// The isosurface of the frame's `from` grid (meshFromLevelSet or meshFromDensity), no
/// attributes. Precondition: that grid is not null.
TriangleMesh meshFromFrame(const frames::Frame& frame, MeshSource from, double adaptivity);

/// Fills attributes from a frame's grids (any may be null), sampling at the vertices (world
/// coordinates, mapped by each grid's own transform):
///  - normals from the gradient of the `from` grid (outwards: the level set's, minus the
///    fog's or field's), by central differences of trilinear samples one voxel apart;
///    where that gradient vanishes, or without that grid, from the adjacent triangles;
///  - colours (if `colour`) trilinearly from the active voxels around the point (inactive
///    ones carry no colour), grey where none is active;
///  - components (if `component`) from the nearest voxel;
///  - velocities (if `vel`) as addVelocities.
/// Attributes whose grid is missing are left as they are. Parallel over vertices.
void addGridAttributes(TriangleMesh& mesh, const frames::Frame& grids, MeshSource from);

/// Sets every vertex's velocity (world units per second) trilinearly from the active voxels
/// of `velocity` around it; zero where none is active. Parallel over vertices.
void addVelocities(TriangleMesh& mesh, const openvdb::Vec3SGrid& velocity);

/// Sets every vertex normal to the normalised area-weighted sum of the normals of the
/// triangles using it ((0, 0, 0) for a vertex of degenerate triangles only).
void addFaceNormals(TriangleMesh& mesh);

/// Topology and geometry of a mesh, as `clay mesh` reports them.
struct MeshStats {
  size_t vertices = 0;
  size_t triangles = 0;
  /// Every undirected edge is shared by exactly two triangles (no boundary, no fins).
  bool closed = false;
  /// No directed edge appears twice: neighbours agree on orientation.
  bool consistentlyOriented = false;
  /// V - E + F (2 per sphere-like closed piece, 0 per torus).
  long eulerCharacteristic = 0;
  double area = 0.0;            ///< World units squared.
  double enclosedVolume = 0.0;  ///< Divergence theorem; > 0 when oriented outwards.
  int components = 0;           ///< Connected pieces (through shared vertices).
};

/// Computes MeshStats. Vertices count every point, used or not; pieces count only points
/// some triangle uses. Precondition: triangle indices < points.size().
MeshStats meshStats(const TriangleMesh& mesh);

}  // namespace clay::vdb
