// SPDX-License-Identifier: Apache-2.0
// Per-component accumulators of the undeformed fields F_C on the voxel lattice: the
// "influence lists" of the thesis's update method (Appendix B, 2.2) in sparse OpenVDB trees.
//
// Each voxel of component C's tree holds, in one 64-bit integer, the fixed-point sum of
// the contributions of C's primitives at the voxel centre and how many primitives
// contribute (accumulator = sum * 2^16 + count). Integer addition is associative, so
// subtracting a primitive's old contribution and adding its new one gives exactly what a
// sum from scratch gives, whatever the order: that is what makes the incremental update
// bitwise equal to a full resample. A voxel is active iff its count is non-zero, i.e. iff
// some primitive of C influences it.
//
// Components with moving primitives also carry, per voxel, the fixed-point sums of
// f_i w_i (three integers, VelocityLeaf): the field-weighted velocity offsets from which the
// `vel` grid is made (core/scene_motion.h), exact under the same subtract-and-add update.
#pragma once

#include <openvdb/openvdb.h>

#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include "core/math.h"
#include "core/primitive.h"

namespace clay::vdb {

/// 8³ leaves under 8³-wide internal nodes (4 KB each), not OpenVDB's default 16³ and 32³
/// (34 KB and 270 KB): every component has a tree of its own, most of them a few leaves,
/// and the default nodes made a 5000-link chain take 12.9 GB for 684k voxels.
using SumTree = openvdb::tree::Tree4<std::int64_t, 3, 3, 3>::Type;
using SumLeaf = SumTree::LeafNodeType;

/// The largest speed the velocity sums carry, per axis (world units per second); faster
/// velocity offsets saturate there. 2^14: 680 units a frame at 24 fps, far beyond any
/// character's motion at the scale of the thesis's models (a few to a few hundred units),
/// while every bit not spent on speed is a bit of velocity precision (decision 52).
inline constexpr double kMaxSpeed = 16384.0;  // 2^14

/// Bits of the accumulator that count contributing primitives: a component may have at
/// most kMaxPrimitivesPerComponent primitives.
inline constexpr int kCountBits = 16;
inline constexpr std::uint32_t kMaxPrimitivesPerComponent = (1u << kCountBits) - 1;

/// Number of primitives contributing to an accumulator.
inline std::uint32_t contributionCount(std::int64_t acc) {
  return static_cast<std::uint32_t>(acc & ((std::int64_t{1} << kCountBits) - 1));
}
/// The fixed-point field sum of an accumulator (arithmetic shift: exact for negative sums).
inline std::int64_t fixedSum(std::int64_t acc) {
  return acc >> kCountBits;
}

/// One primitive entering, leaving or moving within a component. A null pointer means the
/// primitive does not exist on that side (added: before == nullptr; removed: after ==
/// nullptr). The pointers must stay valid during ComponentSums::apply.
struct PrimitiveChange {
  int component = 0;
  const Primitive* before = nullptr;
  const Primitive* after = nullptr;
  /// The primitive's velocity offset w (SceneMotion::offset, world units per second) on
  /// each side.
  Vec3 motionBefore = Vec3::Zero();
  Vec3 motionAfter = Vec3::Zero();
};

/// The velocity sums of one component in one leaf: v[axis][voxel], fixed point.
struct VelocityLeaf {
  std::int64_t v[3][SumLeaf::SIZE] = {};
};

/// Where sums may have changed: the voxels of one 8³ leaf that some changed primitive
/// influences (before or after the change).
struct DirtyLeaf {
  openvdb::Coord origin;
  SumLeaf::NodeMaskType voxels;
};

class ComponentSums {
 public:
  /// `voxelSize` in world units (> 0); voxel (i,j,k) has its centre at (i,j,k) * voxelSize.
  /// `fractionBits`: the fixed-point scale 2^fractionBits of a contribution (see
  /// fractionBitsFor); velocity contributions are scaled by 2^velocityBitsFor(fractionBits).
  ComponentSums(double voxelSize, int fractionBits, size_t componentCount);

  /// Applies the changes: every voxel within the old or new area of influence of a changed
  /// primitive is updated, and no other. Returns those voxels, by leaf (sorted by origin,
  /// one entry per leaf): outside them no component's sum changed. Parallel.
  std::vector<DirtyLeaf> apply(const std::vector<PrimitiveChange>& changes);

  /// The accumulator tree of component c (never null).
  const SumTree& tree(size_t c) const { return *trees_[c]; }
  /// Component c's velocity sums in the leaf at `origin`, or null where no moving primitive
  /// of c has reached.
  const VelocityLeaf* velocityLeaf(size_t c, const openvdb::Coord& origin) const;
  /// Converts a fixed-point velocity sum to f w (field units times world units per second).
  double toVelocity(std::int64_t sum) const { return static_cast<double>(sum) * velocityUnit_; }
  size_t componentCount() const { return trees_.size(); }
  int fractionBits() const { return fractionBits_; }
  double voxelSize() const { return voxelSize_; }
  /// Converts a fixed-point sum to a field value.
  double toField(std::int64_t sum) const { return static_cast<double>(sum) * unit_; }
  /// Primitive-voxel evaluations made by the last apply (both signs counted).
  std::uint64_t lastEvaluations() const { return lastEvaluations_; }
  /// Leaves in all component trees.
  size_t leafCount() const;

  /// The largest fixed-point scale at which no accumulator of these components can
  /// overflow: sum over a component of |strength| * 2^bits < 2^46. At most 32 bits (a
  /// resolution of 2.3e-10 field units). Throws ModelError when strengths are so large that
  /// fewer than 8 bits would remain; RefusedError when a component has more than
  /// kMaxPrimitivesPerComponent primitives. `strengthSums[c]` = sum of |s| over c.
  static int fractionBitsFor(const std::vector<double>& strengthSums,
                             const std::vector<std::uint32_t>& primitiveCounts);

  /// The fixed-point scale of velocity sums for a field scale of `fractionBits`: fixed,
  /// so that it never changes with the speeds: sum |s| |w| 2^bits stays below 2^51 for
  /// speeds up to kMaxSpeed (2^46 * 2^14 * 2^-9), so each contribution rounds exactly and
  /// no sum overflows.
  static int velocityBitsFor(int fractionBits) { return fractionBits - 9; }

 private:
  using VelocityLeaves = std::unordered_map<openvdb::Coord, std::unique_ptr<VelocityLeaf>>;

  double voxelSize_;
  int fractionBits_;
  double unit_;
  int velocityBits_;
  double velocityUnit_;
  std::vector<SumTree::Ptr> trees_;
  std::vector<VelocityLeaves> velocity_;  // per component
  std::uint64_t lastEvaluations_ = 0;
};

/// The index-space box of voxels whose centres may lie in p's area of influence.
openvdb::CoordBBox voxelBounds(const Primitive& p, double voxelSize);

}  // namespace clay::vdb
