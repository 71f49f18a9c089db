// SPDX-License-Identifier: Apache-2.0
// The exact tracer's work, counted (render/exact_surface.h): deterministic for a scene, a
// camera and an image size, whatever the threads, so tests bound it where a timing could not.
#pragma once

#include <cstdint>

namespace clay::render {

/// Deterministic counts of an exact tracer's work (no times): what the tests bound, so that
/// a change that makes rays dearer fails CI (tests/render/exact_work_test.cpp).
struct ExactWork {
  std::uint64_t rays = 0;              ///< Calls of firstCrossing, intersect or occluded.
  std::uint64_t candidates = 0;        ///< Primitives tested against a ray (BVH's or tile's).
  std::uint64_t influences = 0;        ///< Primitives whose influence interval a ray entered.
  std::uint64_t pieces = 0;            ///< Intervals of constant influence swept.
  std::uint64_t solvedPieces = 0;      ///< Pieces whose bound reached iso: polynomial or sampled.
  std::uint64_t fieldEvaluations = 0;  ///< SceneField evaluations (start states, sampling).

  ExactWork& operator+=(const ExactWork& o) {
    rays += o.rays;
    candidates += o.candidates;
    influences += o.influences;
    pieces += o.pieces;
    solvedPieces += o.solvedPieces;
    fieldEvaluations += o.fieldEvaluations;
    return *this;
  }
};

}  // namespace clay::render
