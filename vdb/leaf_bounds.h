// SPDX-License-Identifier: Apache-2.0
// Band-limited sampling (issue 23): bounds of the union field U (F_W plus the blending term,
// core/field.h) over a leaf from its primitives' distance intervals to the leaf's box —
// libfive's interval evaluation, on 8³ leaves — and what they prove about the leaf.
//
// Each potential is monotone in distance, so a primitive's contribution over a box lies
// between its values at the box's largest and smallest distances; component sums add the
// intervals, and U is bounded from the components' intervals by the rule's structure. A
// Lipschitz bound of U (each potential's steepest slope, plus the jumps where U is not
// continuous: Blinn's truncation, a blendable component starting to count) bounds the
// level set's central-difference gradient, hence its value phi = (iso - U) / |grad U|:
//   - Outside: phi >= w at every voxel: every grid holds its background there;
//   - Inside: phi <= -w at every voxel: `surface` -w (inactive), `density` 1, and, when one
//     component wins the whole leaf alone, `Cd` its colour and `component` its index, and
//     `vel` 0 where nothing in the leaf moves: the leaf is a tile;
//   - otherwise the leaf is evaluated, voxel by voxel, exactly as a full evaluation would.
// Margins cover the fixed-point and float roundings, so that a tile is only ever written
// where the evaluation would have written the same values (tests/vdb/band_limit_test.cpp).
#pragma once

#include <openvdb/openvdb.h>

#include <cstdint>
#include <vector>

#include "core/field.h"
#include "core/scene.h"
#include "core/scene_motion.h"

namespace clay::vdb {

enum class LeafClass : std::uint8_t {
  Outside,   ///< No voxel of the leaf is in the band or inside: backgrounds.
  Inside,    ///< Every voxel is inside, and the leaf's values are constant: tiles.
  Evaluate,  ///< Evaluate every voxel.
};

struct LeafVerdict {
  LeafClass kind = LeafClass::Evaluate;
  int winner = -1;  ///< Inside: the component that wins every voxel, or -1 if not needed.
};

/// What a tile must hold for the grids a sampler makes.
struct TileNeeds {
  bool winner = false;  ///< `Cd` or `component`: one component must win alone.
  bool still = false;   ///< `vel`: nothing in the leaf may move.
};

class LeafBounds {
 public:
  /// Precondition: scene.validate() passes; voxelSize > 0; halfWidth >= 1 (voxels);
  /// `motion` sized for the scene (or null: still). `fractionBits`: the sums' fixed-point
  /// scale (vdb/leaf_sums.h). `enabled` false: every leaf is evaluated (the rules whose
  /// union field is not continuous — the naive rule, `contact overlap`, the rim blend —
  /// are never bounded).
  LeafBounds(const Scene& scene, double voxelSize, double halfWidth, int fractionBits,
             TileNeeds needs, const SceneMotion* motion, bool enabled);

  /// Classifies the leaf at `origin` (index space, a multiple of 8) whose primitives are
  /// [begin, end) (ascending indices into the scene's primitives). Thread-safe.
  LeafVerdict classify(const openvdb::Coord& origin, const std::uint32_t* begin,
                       const std::uint32_t* end) const;

 private:
  struct Prim {
    PackedPrimitive packed;
    double peak = 0;  ///< where |df/dr| peaks (world units)
    double jump = 0;  ///< |f| just inside R (Blinn's truncation), else 0
    bool still = true;
  };
  struct Term;
  /// How far U can jump over the box where `a` (one of `terms`) starts or stops counting.
  double countingJump(const std::vector<Term>& terms, const Term& a) const;
  std::vector<Prim> prims_;
  std::vector<bool> stillComponent_;
  BlendingGraph blending_;
  double iso_, h_, w_, fixedUnit_;
  TileNeeds needs_;
  bool enabled_;
};

}  // namespace clay::vdb
