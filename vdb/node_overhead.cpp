// SPDX-License-Identifier: Apache-2.0
#include "vdb/node_overhead.h"

#include <openvdb/openvdb.h>

#include <algorithm>
#include <vector>

#include "core/saturating.h"
#include "vdb/leaf_sums.h"

namespace clay::vdb {
namespace {

// What the allocator adds to each node.
constexpr std::uint64_t kAllocation = 16;

template <class TreeT>
NodeCost costOf() {
  using Upper = typename TreeT::RootNodeType::ChildNodeType;
  using Lower = typename Upper::ChildNodeType;
  // Leaf coordinates are voxel >> 3 (8³ leaves) under one lower and one upper level.
  static_assert(TreeT::DEPTH == 4 && Lower::ChildNodeType::LOG2DIM == 3);
  return {sizeof(Lower) + kAllocation, sizeof(Upper) + kAllocation, int(Lower::LOG2DIM),
          int(Upper::LOG2DIM)};
}

std::uint64_t voxels(std::uint64_t lowers, std::uint64_t uppers, const NodeCost& cost) {
  const std::uint64_t bytes =
      saturatingAdd(saturatingMul(lowers, cost.lower), saturatingMul(uppers, cost.upper));
  return bytes / kBudgetBytesPerVoxel + (bytes % kBudgetBytesPerVoxel != 0);
}

std::uint64_t distinctShifted(const std::array<int, 3>* leaves, std::size_t count, int shift) {
  std::vector<std::array<int, 3>> keys(leaves, leaves + count);
  for (auto& k : keys) {
    for (int& c : k) c >>= shift;
  }
  std::sort(keys.begin(), keys.end());
  return static_cast<std::uint64_t>(std::unique(keys.begin(), keys.end()) - keys.begin());
}

std::uint64_t boxCount(const int lo[3], const int hi[3], int shift) {
  std::uint64_t n = 1;
  for (int a = 0; a < 3; ++a) {
    n = saturatingMul(n, static_cast<std::uint64_t>((hi[a] >> shift) - (lo[a] >> shift)) + 1);
  }
  return n;
}

}  // namespace

NodeCost accumulatorNodeCost() {
  return costOf<SumTree>();
}

NodeCost frameNodeCost() {
  const NodeCost f = costOf<openvdb::FloatTree>(), i = costOf<openvdb::Int32Tree>(),
                 v = costOf<openvdb::Vec3STree>();
  // field, density and surface (floats), component, vel and Cd (vectors): one topology.
  return {3 * f.lower + i.lower + 2 * v.lower, 3 * f.upper + i.upper + 2 * v.upper, f.lowerShift,
          f.upperShift};
}

std::uint64_t internalNodeVoxels(const std::array<int, 3>* leaves, std::size_t count,
                                 const NodeCost& cost) {
  if (count == 0) return 0;
  return voxels(distinctShifted(leaves, count, cost.lowerShift),
                distinctShifted(leaves, count, cost.lowerShift + cost.upperShift), cost);
}

std::uint64_t internalNodeVoxelsBound(std::uint64_t leafCount, const int lo[3], const int hi[3],
                                      const NodeCost& cost) {
  if (leafCount == 0) return 0;
  return voxels(std::min(leafCount, boxCount(lo, hi, cost.lowerShift)),
                std::min(leafCount, boxCount(lo, hi, cost.lowerShift + cost.upperShift)), cost);
}

}  // namespace clay::vdb
