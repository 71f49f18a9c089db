// SPDX-License-Identifier: Apache-2.0
// Stage 3 of a frame (vdb/frame_sampler.h): from the union field U (F_W plus the blending
// term, vdb/voxel_combine.h) at a voxel and its six neighbours, the narrow-band level set
// `surface`, the fog `density`, and where `vel` is active (decisions 51 and 53).
//
// The level set is U's first-order distance estimate phi = (iso - U) / |grad U|, the
// gradient by central differences on the lattice, clamped to the band [-w, w] (w = half
// width times the voxel size): exact for a plane, within (1/2) |U''/U'| phi² of the true
// distance for curved surfaces, and a local function of U, so an update gives the same
// values as a full resample. The fog is 0.5 - phi / (2h), clamped to [0, 1]: a ramp of two
// voxels with its 0.5 crossing on the surface.
#pragma once

#include <openvdb/openvdb.h>

#include "vdb/voxel_combine.h"

namespace clay::vdb {

/// The union field on the face layers of the six leaves around one, where the caller
/// computed them (leaves that are tiles hold no union field): face[f] for f = -x, +x, -y, +y,
/// -z, +z, 64 values of the neighbour's layer next to the leaf, indexed by the other two
/// local coordinates in order (y * 8 + z for the x faces). Null: read from the union tree.
struct NeighbourFaces {
  const float* face[6] = {};
};

/// The index in a NeighbourFaces face across `axis` (0: x, 1: y, 2: z) of the voxel at
/// `local` (leaf-local coordinates; the one along `axis` is ignored): the other two, in order.
inline int faceIndex(int axis, const openvdb::Coord& local) {
  return axis == 0   ? local.y() * 8 + local.z()
         : axis == 1 ? local.x() * 8 + local.z()
                     : local.x() * 8 + local.y();
}

struct BandContext {
  const openvdb::FloatTree& unionTree;
  double iso = 0.5;
  double voxelSize = 0.1;  ///< World units.
  double halfWidth = 3.0;  ///< Voxels.
};

/// The output leaves at one origin; a null one is not written.
struct BandLeaves {
  FloatLeaf* surface = nullptr;   ///< phi where |phi| < w (active), else -w or +w (inactive).
  FloatLeaf* density = nullptr;   ///< the fog where > 0 (active), else 0.
  Vec3SLeaf* velocity = nullptr;  ///< active where phi < w; elsewhere set to 0.
  /// Active where some component influences the voxel and phi < w (the band and the
  /// inside); elsewhere set to the backgrounds, -1 and black.
  Int32Leaf* component = nullptr;
  Vec3SLeaf* colour = nullptr;
};

/// Stage 3 for the voxels of `mask` in the leaf at `origin`. The union field must be up to
/// date at those voxels and their neighbours (in the tree, or in `faces`); its active
/// states tell which voxels some component influences.
void bandLeaf(const BandContext& context, const openvdb::Coord& origin, const VoxelMask& mask,
              const BandLeaves& leaves, const NeighbourFaces& faces = {});

/// The level set's value for a voxel where the union field is u with gradient length g
/// (1/world units): phi clamped to [-w, w]; where g is 0, -w inside and w outside.
double bandDistance(double u, double g, double iso, double w);

}  // namespace clay::vdb
