// SPDX-License-Identifier: Apache-2.0
// The vector kernel of the sums: one primitive's contributions to the rows of one leaf,
// eight voxels along z a row, in SIMD lanes (Google Highway, the widest instruction set the
// processor has, chosen at run time).
//
// Each lane does the scalar arithmetic of SceneField operation for operation (no fused
// multiply-add: its file is compiled with -ffp-contract=off), so the sums hold the same bits
// on every instruction set and equal those of the scalar path (vdb/leaf_sums.cpp), which
// remains for the Blinn potential (its exp has no vector form with std::exp's bits).
#pragma once

#include <cstdint>

#include "core/potential.h"

namespace clay::vdb {

/// One primitive over a range of rows of one 8³ leaf. Coordinates are voxel indices; the
/// voxel (i, j, k) has its centre at (i, j, k) * voxelSize (world units).
struct LeafRows {
  std::int64_t* sums = nullptr;  ///< The leaf's 512 accumulators (sum * 2^16 + count).
  /// The leaf's velocity sums per axis (512 each), or null when the primitive does not move.
  std::int64_t* velocity[3] = {nullptr, nullptr, nullptr};
  double motion[3] = {0, 0, 0};  ///< The velocity offset in fixed-point units (w 2^(b - 9)).
  double scale = 0;              ///< 2^b, the fixed-point scale of a contribution.
  double voxelSize = 0;          ///< World units.
  int xMin = 0, xMax = 0, yMin = 0, yMax = 0;  ///< The rows, inclusive, inside the leaf.
  int z0 = 0;                                  ///< The leaf origin's z; rows span z0 .. z0+7.

  // The primitive, as PackedPrimitive lays it out (world units).
  double a[3] = {0, 0, 0};  ///< The point, or the segment's start.
  double d[3] = {0, 0, 0};  ///< The segment's end minus its start; zero for points.
  double invLength2 = 0;    ///< 1 / |d|²; 0 for points.
  double radius2 = 0;       ///< R².
  PotentialKind kind = PotentialKind::Pov;
  double strength = 0;    ///< s.
  double invRadius2 = 0;  ///< 1 / R², as Potential caches it.
};

/// Whether `accumulateLeafRows` takes a potential of this kind (all but Blinn).
inline bool hasVectorRows(PotentialKind kind) {
  return kind != PotentialKind::Blinn;
}

/// Adds the primitive's (contribution, 1) to every voxel of the rows that it influences
/// (r² < R²), and round(f w) to the velocity sums when they are given; returns the number
/// of voxels it influences. Rows of a point primitive that miss its ball are skipped.
/// Precondition: hasVectorRows(rows.kind); the rows lie in one leaf whose origin has
/// z = rows.z0.
std::uint64_t accumulateLeafRows(const LeafRows& rows);

/// The instruction set the kernel runs with on this processor (e.g. "AVX2"), for benches.
const char* leafRowsTarget();

}  // namespace clay::vdb
