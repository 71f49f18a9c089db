// SPDX-License-Identifier: Apache-2.0
// How many voxels a frame's grids will hold, estimated before anything is allocated, so
// that work which would exhaust memory is refused with a voxel size that would fit.
#pragma once

#include <cstdint>

#include "core/scene.h"

namespace clay::vdb {

struct VoxelEstimate {
  std::uint64_t densityVoxels = 0;    ///< Voxels in the density grid's leaves (upper bound).
  std::uint64_t componentVoxels = 0;  ///< Voxels in the per-component accumulators' leaves.
  /// The internal nodes above the leaves of every tree (each accumulator's and the frame
  /// grids'), as voxels of 48 bytes (vdb/node_overhead.h).
  std::uint64_t nodeVoxels = 0;
  bool exact = true;  ///< False when the scene was too large to count leaves one by one.
  /// Saturating: an estimate too large to count is still over any limit.
  std::uint64_t total() const;
};

/// The voxels FrameSampler allocates for `scene` at `voxelSize` (world units): whole 8³
/// leaves, counted from the primitives' boxes, and the internal nodes above them (each
/// accumulator tree's and the frame grids', as voxels of 48 bytes: vdb/node_overhead.h).
/// An upper bound of what the grids hold; exact
/// up to the boxes' corners for scenes of up to a few million leaves, otherwise bounded by
/// the union box. Throws ModelError if the scene does not fit OpenVDB's index space.
VoxelEstimate estimateVoxels(const Scene& scene, double voxelSize);

/// An upper bound of estimateVoxels from the primitives' boxes alone, without listing
/// leaves (what estimateVoxels gives beyond a few million leaves): each tree's leaves at
/// most its boxes' sum and its union box. Linear in the primitives.
VoxelEstimate boundVoxels(const Scene& scene, double voxelSize);

/// The smallest voxel size >= `voxelSize` (world units, two significant digits, found to
/// within 5% by doubling from the 1/h³ guess, then bisecting) at which
/// estimateVoxels(scene, ·) fits in `maxVoxels`. Voxel counts go roughly as 1/h³, less
/// steeply when the leaves' rounding dominates; the trees' internal nodes not at all. 0
/// when no voxel size fits (those nodes alone are over maxVoxels).
/// Precondition: maxVoxels >= 512 (a single leaf).
double voxelSizeToFit(const Scene& scene, double voxelSize, std::uint64_t maxVoxels);

/// Refuses frame `frame` of `scene` at `voxelSize` before anything is allocated when its
/// estimate exceeds `maxVoxels`: throws RefusedError saying a voxel size that would fit.
void checkVoxelBudget(const Scene& scene, double voxelSize, std::uint64_t maxVoxels, int frame);

}  // namespace clay::vdb
