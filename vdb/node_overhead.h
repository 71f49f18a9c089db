// SPDX-License-Identifier: Apache-2.0
// The memory of the internal nodes above a tree's leaves, for the voxel budget
// (vdb/voxel_budget.h). Every OpenVDB tree holding a leaf also holds its lower and upper
// internal nodes, whatever the leaf holds: in the frame's grids 16³ leaves (34 KB) and 32³
// lower nodes (270 KB), so a region of a few leaves straddling the origin holds four of
// each, 1.2 MB; in the per-component accumulators (vdb/leaf_sums.h) 8³ of each, 4 KB.
// Scenes of thousands of components have one accumulator tree each, so their nodes can be
// most of the memory (docs/benchmarks/large-inputs.md).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "core/memory_budget.h"

namespace clay::vdb {

/// What one lower and one upper internal node cost, in bytes, for a kind of tree (or for
/// several trees sharing one topology), and how many children each has along an axis
/// (log2: a lower node spans 2^lowerShift leaves, an upper 2^upperShift lower nodes).
struct NodeCost {
  std::uint64_t lower = 0, upper = 0;
  int lowerShift = 4, upperShift = 5;
};

/// A component's accumulator tree (vdb/leaf_sums.h).
NodeCost accumulatorNodeCost();
/// The frame's grids together (field, density, surface, vel, component, Cd: one topology).
NodeCost frameNodeCost();

/// The internal nodes of a tree with the `count` distinct leaves at `leaves` (leaf
/// coordinates: voxel >> 3), sorted, in voxels of the budget.
std::uint64_t internalNodeVoxels(const std::array<int, 3>* leaves, std::size_t count,
                                 const NodeCost& cost);

/// An upper bound of the same for `leafCount` leaves within the box [lo, hi] of leaf
/// coordinates, when the leaves are not listed: no more nodes than leaves, nor than the
/// box meets.
std::uint64_t internalNodeVoxelsBound(std::uint64_t leafCount, const int lo[3], const int hi[3],
                                      const NodeCost& cost);

}  // namespace clay::vdb
