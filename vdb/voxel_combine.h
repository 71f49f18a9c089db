// SPDX-License-Identifier: Apache-2.0
// Stage 2 of a frame (vdb/frame_sampler.h): each voxel's values from the component sums at
// that voxel alone — the ABC field, the winner, the colour and the velocity weighted over the
// components that make the winner's value, and the union field.
#pragma once

#include <openvdb/openvdb.h>

#include <cstdint>
#include <vector>

#include "core/blending.h"
#include "core/field.h"
#include "core/scene_motion.h"
#include "core/spatial_index.h"
#include "vdb/component_sums.h"

namespace clay::vdb {

using FloatLeaf = openvdb::FloatTree::LeafNodeType;
using Int32Leaf = openvdb::Int32Tree::LeafNodeType;
using Vec3SLeaf = openvdb::Vec3STree::LeafNodeType;
using VoxelMask = SumLeaf::NodeMaskType;

/// What stage 2 reads besides the voxel's sums. References must outlive the calls.
struct CombineContext {
  const ComponentSums& sums;
  const UniformGrid& componentIndex;  ///< Each component's box of influence.
  const BlendingGraph& blending;
  double iso = 0.5;
  BlendingRule rule = BlendingRule::Conditional;
  double voxelSize = 0.1;             ///< World units; voxel (i,j,k) centred at (i,j,k)·h.
  const std::vector<Vec3>& colours;   ///< Per component, linear RGB.
  const SceneMotion* motion = nullptr;  ///< Its linear parts and centres; null: no velocity.
  ContactOptions contact;               ///< The scene's contact rule (Scene::contact).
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
  std::vector<const SumLeaf*> sums;
  std::vector<const VelocityLeaf*> velocities;
  std::vector<int> owners;
  std::vector<ComponentTerm> terms;
  std::vector<std::uint8_t> members;
  std::vector<std::uint32_t> start = std::vector<std::uint32_t>(SumLeaf::SIZE + 1);
};

/// Recombines the voxels of `mask` in the leaf at `origin`: voxels some component
/// influences get their values; the others the backgrounds (0, -1, black, still). Sets the
/// active state of every voxel of the field, union, component and colour leaves to whether
/// some component influences it. Returns how many voxels of `mask` are influenced.
std::uint64_t combineLeaf(const CombineContext& context, const openvdb::Coord& origin,
                          const VoxelMask& mask, const CombineLeaves& leaves,
                          CombineScratch& scratch);

}  // namespace clay::vdb
