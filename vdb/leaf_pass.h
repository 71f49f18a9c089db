// SPDX-License-Identifier: Apache-2.0
// One pass of the frame sampler (vdb/frame_sampler.h) over the leaves that may have changed:
// bound each (vdb/leaf_bounds.h), write tiles and backgrounds, evaluate the others
// (stages 1 and 2), recombine the faces next to them in unchanged neighbours, then stage 3.
// Tree topology changes only in serial steps between the parallel ones.
#pragma once

#include <openvdb/openvdb.h>

#include <cstdint>
#include <vector>

#include "frames/frame.h"
#include "vdb/leaf_bounds.h"
#include "vdb/leaf_influence.h"
#include "vdb/union_band.h"
#include "vdb/voxel_combine.h"

namespace clay::vdb {

/// The grids a pass writes (null: not made) and what it reads.
struct PassGrids {
  frames::Frame& frame;            ///< field, density, surface, velocity, component, colour
  openvdb::FloatGrid* unionField;  ///< null when no band grid is made
  float halfWidth = 3.0f;          ///< w in world units (the level set's background)
};

/// What a pass did, counted.
struct PassCounts {
  std::uint64_t evaluations = 0, combinedVoxels = 0, faceVoxels = 0;
  std::uint64_t evaluated = 0, inside = 0, outside = 0;  ///< leaves that may have changed
};

/// Brings every grid to the scene of `combine` at the leaves `dirty` (origins, sorted and
/// unique; leaves no primitive reaches any more are cleared) and at the faces of the
/// evaluated leaves next to them. `influence` and `bounds` are the scene's. Parallel.
PassCounts runPass(const CombineContext& combine, const BandContext& band,
                   const LeafInfluence& influence, const LeafBounds& bounds,
                   const std::vector<openvdb::Coord>& dirty, PassGrids grids);

}  // namespace clay::vdb
