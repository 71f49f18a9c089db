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
};

/// Stage 3 for the voxels of `mask` in the leaf at `origin`. The union field must be up to
/// date at those voxels and their neighbours.
void bandLeaf(const BandContext& context, const openvdb::Coord& origin, const VoxelMask& mask,
              const BandLeaves& leaves);

/// The level set's value for a voxel where the union field is u with gradient length g
/// (1/world units): phi clamped to [-w, w]; where g is 0, -w inside and w outside.
double bandDistance(double u, double g, double iso, double w);

}  // namespace clay::vdb
