// SPDX-License-Identifier: Apache-2.0
// Which primitives may reach each 8³ leaf of a frame's lattice: the leaves a frame can
// touch, each with its primitives, so that a leaf is evaluated once for all of them
// (vdb/frame_sampler.h) and bounded before it is evaluated (vdb/leaf_bounds.h).
#pragma once

#include <openvdb/openvdb.h>

#include <cstdint>
#include <vector>

#include "core/scene.h"

namespace clay::vdb {

class LeafInfluence {
 public:
  static constexpr std::size_t npos = ~std::size_t{0};

  LeafInfluence() = default;
  /// Every leaf (8³ voxels of `voxelSize` world units, voxel (i,j,k) centred at (i,j,k)·h)
  /// that holds a voxel of some primitive's box (vdb::voxelBounds), in increasing origin
  /// order, with those primitives in increasing index order (hence by component). Parallel.
  /// Throws ModelError when a primitive reaches beyond OpenVDB's index space.
  LeafInfluence(const Scene& scene, double voxelSize);
  /// The same, for the leaves at `only` alone (origins, multiples of 8, sorted, unique;
  /// those no primitive reaches are left out): what an update looks at, without listing
  /// every leaf of the frame. Parallel over `only`. Throws as the whole one does.
  LeafInfluence(const Scene& scene, double voxelSize, const std::vector<openvdb::Coord>& only);

  std::size_t leafCount() const { return origins_.size(); }
  const openvdb::Coord& origin(std::size_t leaf) const { return origins_[leaf]; }
  /// The primitives of `leaf` (indices into Scene::primitives), ascending.
  const std::uint32_t* begin(std::size_t leaf) const { return prims_.data() + starts_[leaf]; }
  const std::uint32_t* end(std::size_t leaf) const { return prims_.data() + starts_[leaf + 1]; }
  /// The index of the leaf at `origin` (a multiple of 8), or npos when no primitive reaches it.
  std::size_t find(const openvdb::Coord& origin) const;

 private:
  std::vector<openvdb::Coord> origins_;
  std::vector<std::size_t> starts_;  // leafCount() + 1
  std::vector<std::uint32_t> prims_;
};

/// The (leaf, primitive) pairs of the whole frame's LeafInfluence, counted without making
/// it: each primitive's leaves summed. Throws as LeafInfluence does.
std::uint64_t influencePairs(const Scene& scene, double voxelSize);

/// The origins of the leaves that hold a voxel of p's box (vdb::voxelBounds), appended.
void appendLeafOrigins(const Primitive& p, double voxelSize, std::vector<openvdb::Coord>& out);

}  // namespace clay::vdb
