// SPDX-License-Identifier: Apache-2.0
// One leaf's sums of the undeformed fields F_C: what a voxel's values are made from
// (vdb/frame_sampler.h).
//
// Each voxel of component C's sum leaf holds, in one 64-bit integer, the fixed-point sum of
// the contributions of C's primitives at the voxel centre and how many primitives
// contribute (accumulator = sum * 2^16 + count). Integer addition is associative, so the sum
// is the same whatever the order the primitives come in: a leaf evaluated in a full frame
// and in an update hold the same bits. A voxel is active iff its count is non-zero, i.e. iff
// some primitive of C influences it.
//
// Components with moving primitives also carry, per voxel, the fixed-point sums of
// f_i w_i (three integers, VelocityLeaf): the field-weighted velocity offsets from which the
// `vel` grid is made (core/scene_motion.h).
#pragma once

#include <openvdb/openvdb.h>

#include <cstdint>
#include <vector>

#include "core/math.h"
#include "core/primitive.h"

namespace clay::vdb {

/// 8³ leaves under 8³-wide internal nodes (4 KB each), not OpenVDB's default 16³ and 32³
/// (34 KB and 270 KB): the voxel budget (vdb/voxel_budget.h) still bounds one such tree a
/// component, as the sampler once kept.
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

/// The velocity sums of one component in one leaf: v[axis][voxel], fixed point.
struct VelocityLeaf {
  std::int64_t v[3][SumLeaf::SIZE] = {};
};

/// The fixed-point scales of a scene's sums: a contribution f is added as round(f 2^b), a
/// velocity contribution f w as round(f w 2^(b - 9)).
struct FixedPoint {
  int fractionBits = 20;
  double scale = 0, unit = 0;  ///< 2^b and 2^-b
  double velocityScale = 0, velocityUnit = 0;
  explicit FixedPoint(int bits = 20);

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
  /// A fixed-point sum as a field value.
  double toField(std::int64_t sum) const { return static_cast<double>(sum) * unit; }
  /// A fixed-point velocity sum as f w (field units times world units per second).
  double toVelocity(std::int64_t sum) const { return static_cast<double>(sum) * velocityUnit; }
};

/// Adds primitive p's contribution and count (and, when `velocity` is given and `motion`,
/// its velocity offset w in world units per second, is non-zero, f w) to the voxels of
/// `leaf` inside both `within` (index space) and p's area of influence, whose centres are at
/// (i,j,k) * voxelSize; returns the number of voxels p influences there. Voxels are
/// evaluated a leaf row (8 along z) at a time, in SIMD lanes for every potential but Blinn
/// (vdb/leaf_rows.h), with the same bits: unless `within` is one voxel deep in z, its rows
/// are taken whole along z (voxels beyond `within` there are added too). Active states are
/// left to the caller (contributionCount != 0).
std::uint64_t accumulatePrimitive(SumLeaf& leaf, VelocityLeaf* velocity, const Primitive& p,
                                  const Vec3& motion, const FixedPoint& fixed,
                                  const openvdb::CoordBBox& within, double voxelSize);

/// The index-space box of voxels whose centres may lie in p's area of influence.
openvdb::CoordBBox voxelBounds(const Primitive& p, double voxelSize);

}  // namespace clay::vdb
