// SPDX-License-Identifier: Apache-2.0
// Stage 2 of a frame (vdb/frame_sampler.h): each voxel's values from the component sums at
// that voxel alone — the ABC field, the winner, the colour and the velocity weighted over the
// components that make the winner's value, and the union field.
#pragma once

#include <openvdb/openvdb.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "core/blending.h"
#include "core/field.h"
#include "core/scene_motion.h"
#include "core/spatial_index.h"
#include "vdb/leaf_sums.h"

namespace clay::vdb {

using FloatLeaf = openvdb::FloatTree::LeafNodeType;
using Int32Leaf = openvdb::Int32Tree::LeafNodeType;
using Vec3SLeaf = openvdb::Vec3STree::LeafNodeType;
using VoxelMask = SumLeaf::NodeMaskType;

/// What stages 1 and 2 read. References must outlive the calls.
struct CombineContext {
  const std::vector<Primitive>& primitives;  ///< The frame's (world units).
  const std::vector<int>& componentOf;       ///< Each primitive's component.
  FixedPoint fixed;                          ///< The sums' scales.
  const BlendingGraph& blending;
  double iso = 0.5;
  BlendingRule rule = BlendingRule::Conditional;
  double voxelSize = 0.1;            ///< World units; voxel (i,j,k) centred at (i,j,k)·h.
  const std::vector<Vec3>& colours;  ///< Per component, linear RGB.
  /// The primitives' velocity offsets and the components' linear parts and centres; null:
  /// no velocity.
  const SceneMotion* motion = nullptr;
  ContactOptions contact;  ///< The scene's contact rule (Scene::contact).
  /// Under `contact ... smooth R`: the scene's field, which adds the components' gradients
  /// the rim blend needs (the sums hold values only); null otherwise.
  const SceneField* gradients = nullptr;
};

/// The output leaves at one origin; a null one is not written.
struct CombineLeaves {
  FloatLeaf* field = nullptr;
  FloatLeaf* unionField = nullptr;
  Int32Leaf* component = nullptr;
  Vec3SLeaf* colour = nullptr;
  Vec3SLeaf* velocity = nullptr;  ///< Values only: stage 3 decides where vel is active.
};

/// One thread's buffers, kept between leaves.
struct CombineScratch {
  std::vector<std::unique_ptr<SumLeaf>> sumPool;  ///< Sum leaves, reused leaf after leaf.
  std::vector<std::unique_ptr<VelocityLeaf>> velocityPool;
  VoxelMask influenced;  ///< Voxels some component influences (gatherSums).
  std::vector<const SumLeaf*> sums;
  std::vector<const VelocityLeaf*> velocities;
  std::vector<int> owners;
  std::vector<ComponentTerm> terms;
  std::vector<std::uint8_t> members;
  std::vector<std::uint32_t> start = std::vector<std::uint32_t>(SumLeaf::SIZE + 1);
};

/// Stage 1: each component's sums over the voxels of the leaf at `origin` inside `within`
/// (index space), from the primitives [begin, end) (ascending indices into
/// context.primitives: every primitive whose box reaches the leaf), into `scratch`. Returns
/// the contributions evaluated.
std::uint64_t gatherSums(const CombineContext& context, const openvdb::Coord& origin,
                         const openvdb::CoordBBox& within, const std::uint32_t* begin,
                         const std::uint32_t* end, CombineScratch& scratch);

/// Stage 2 from the sums gatherSums left in `scratch`, for the voxels of `mask` (inside its
/// `within`): voxels some component influences get their values; the others the backgrounds
/// (0, -1, black, still). Sets the active state of every voxel of the field and union
/// leaves to whether some component influences it (the component and colour leaves' are
/// stage 3's). Returns how many voxels of `mask` are influenced.
std::uint64_t combineLeaf(const CombineContext& context, const openvdb::Coord& origin,
                          const VoxelMask& mask, const CombineLeaves& leaves,
                          CombineScratch& scratch);

}  // namespace clay::vdb
