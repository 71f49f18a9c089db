// SPDX-License-Identifier: Apache-2.0
// The exact tracer's work on fixed scenes, bounded from above (counts, never times): a change
// that makes its rays dearer, like the one that made the exact method about five times
// slower unnoticed, fails here. The bounds are the counts measured when they were set plus
// about 10%; a change that lowers the counts should lower them too (the failure message
// prints the new counts).
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cstdint>
#include <string>

#include "render/exact_render.h"
#include "tests/core/test_support.h"

namespace clay::render {
namespace {

// 40 POV primitives in one component from a fixed linear congruential sequence: the
// undeformed blob of the POV-Ray comparison (bench/render_bench.cpp), in a test's size.
Scene blob40() {
  std::string text = "iso 0.5\nobject Blob\n  component blob\n";
  std::uint32_t state = 12345;
  const auto next = [&] {
    state = state * 1664525u + 1013904223u;
    return -3.0 + 6.0 * double(state >> 8) / double(1u << 24);
  };
  for (int i = 0; i < 40; ++i) {
    const double x = next(), y = next(), z = next();
    text += "    point (" + std::to_string(x) + "," + std::to_string(y) + "," + std::to_string(z) +
            ") POV 1.6 1\n";
  }
  return test::sceneFromText(text + "end\n");
}

// The work per primary ray of an exact render of `scene` at 96x72, framed on its influence.
struct PerRay {
  double influences = 0, pieces = 0, solvedPieces = 0, fieldEvaluations = 0, rays = 0;
  double candidates = 0;
};

PerRay perRay(const Scene& scene, bool shadows) {
  RenderOptions options;
  options.camera = framing(scene.influenceBounds(), 96, 72, 40);
  options.shadows = shadows;
  RenderStats stats;
  renderExact(scene, options, &stats);
  const double n = double(stats.primaryRays);
  const ExactWork& w = stats.exact;
  EXPECT_EQ(w.rays, stats.primaryRays + stats.shadowRays);
  return {double(w.influences) / n,       double(w.pieces) / n, double(w.solvedPieces) / n,
          double(w.fieldEvaluations) / n, double(w.rays) / n,   double(w.candidates) / n};
}

std::string describe(const PerRay& p) {
  return "per primary ray: influences " + std::to_string(p.influences) + ", pieces " +
         std::to_string(p.pieces) + ", solved pieces " + std::to_string(p.solvedPieces) +
         ", field evaluations " + std::to_string(p.fieldEvaluations) + ", rays " +
         std::to_string(p.rays) + ", candidates " + std::to_string(p.candidates);
}

void expectAtMost(const PerRay& got, const PerRay& bound) {
  EXPECT_LE(got.influences, bound.influences) << describe(got);
  EXPECT_LE(got.pieces, bound.pieces) << describe(got);
  EXPECT_LE(got.solvedPieces, bound.solvedPieces) << describe(got);
  EXPECT_LE(got.fieldEvaluations, bound.fieldEvaluations) << describe(got);
  EXPECT_LE(got.rays, bound.rays) << describe(got);
  EXPECT_LE(got.candidates, bound.candidates) << describe(got);
}

TEST(ExactWork, CountsAreTheSameOnOneThread) {
  const Scene scene = blob40();
  const PerRay a = perRay(scene, true);
  PerRay b;
  {
    const tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    b = perRay(scene, true);
  }
  EXPECT_EQ(describe(a), describe(b));
  EXPECT_GT(a.influences, 0.0);
  EXPECT_GT(a.solvedPieces, 0.0);
}

TEST(ExactWork, UndeformedBlobWithoutShadows) {
  // Measured 2026-12-23: 0.847 influences, 0.495 pieces, 0.120 solved, 0.223 evaluations;
  // 2026-12-24, primary rays from tile lists: 2.88 candidates.
  expectAtMost(perRay(blob40(), false), {0.94, 0.55, 0.135, 0.25, 1.0, 3.17});
}

TEST(ExactWork, CollidingObjectsWithShadows) {
  // Measured: 0.587 influences, 0.607 pieces, 0.196 solved, 0.277 evaluations, 1.125 rays,
  // 0.924 candidates (shadow rays' from the BVH).
  expectAtMost(perRay(test::loadExample("collision-three.model"), true),
               {0.65, 0.67, 0.22, 0.31, 1.24, 1.02});
}

TEST(ExactWork, RimBlendIsSampled) {
  // Fig 3.11's two balls under `contact max smooth 1`: the pieces where both act are
  // sampled (the rim blend is not polynomial).
  const std::string ball =
      "  component ball r (0,0,0)\n    point (0,0,0) POV 4 1\n    blend SUM\n  joint ball\n";
  const std::string text = "iso 0.5\ncontact max smooth 1\nobject Left\n" + ball +
                           "  anchor ball (-1.5,0,0)\nend\nobject Right\n" + ball +
                           "  anchor ball (1.5,0,0)\nend\n";
  // Measured: 0.251 influences, 0.263 pieces, 0.086 solved, 3.82 evaluations, 0.444
  // candidates.
  expectAtMost(perRay(test::sceneFromText(text), false), {0.28, 0.29, 0.095, 4.2, 1.0, 0.49});
}

}  // namespace
}  // namespace clay::render
