// SPDX-License-Identifier: Apache-2.0
// The grid sampler's work on fixed scenes, bounded from above (counts, never times): primitive
// contributions evaluated and voxels combined by a full sample and by an update. A change
// that makes a frame dearer fails here. The bounds are the counts measured when they were set
// plus about 10%; a change that lowers the counts should lower them too (the failure message
// prints the new counts).
#include <gtest/gtest.h>

#include <string>

#include "tests/core/test_support.h"
#include "vdb/frame_sampler.h"

namespace clay::vdb {
namespace {

std::string describe(const SampleStats& s) {
  return "evaluations " + std::to_string(s.evaluations) + ", combined voxels " +
         std::to_string(s.combinedVoxels) + ", active voxels " + std::to_string(s.activeVoxels);
}

// `clay bake`'s default grids: every one but the raw field, band-limited.
SamplerOptions bakeDefaults(double h) {
  SamplerOptions o(h);
  o.grids.field = false;
  return o;
}

TEST(SamplerWork, DancerFullSample) {
  FrameSampler sampler(bakeDefaults(0.2));
  const SampleStats s = sampler.sampleFull(test::loadExample("dancer.model"));
  // Measured 2026-12-23 (band-limited, per-leaf sums, the blending term's jumps bounded by
  // the overtaking component): 1,404,393 evaluations, 575,622 voxels combined.
  EXPECT_LE(s.evaluations, 1545000u) << describe(s);
  EXPECT_LE(s.combinedVoxels, 633000u) << describe(s);
}

// At the figures' voxel, the level set alone: the leaves the bounds cannot settle.
TEST(SamplerWork, DancerSurfaceAtAFinerVoxel) {
  SamplerOptions o(0.1);
  o.grids = GridSet{false, true, false, false, false, false};
  FrameSampler sampler(o);
  const SampleStats s = sampler.sampleFull(test::loadExample("dancer.model"));
  // Measured 2026-12-23: 9,785,546 evaluations, 3,333,903 voxels combined (10,259,304 and
  // 3,696,476 while a component's start or stop in a blending term counted as a jump of its
  // own largest value).
  EXPECT_LE(s.evaluations, 10200000u) << describe(s);
  EXPECT_LE(s.combinedVoxels, 3500000u) << describe(s);
}

// One primitive of a blob moves: the update evaluates its old and new influence only.
TEST(SamplerWork, UpdateOfOneMovedPrimitive) {
  std::string text = "iso 0.5\nobject Blob\n  component blob\n";
  for (int i = 0; i < 8; ++i) {
    text += "    point (" + std::to_string(1.5 * i) + ",0,0) POV 2 1\n";
  }
  text += "end\n";
  const Scene before = test::sceneFromText(text);
  Scene after = before;
  const Vec3 d(0.3, 0.2, 0.0);
  after.primitives[3].center += d;
  after.primitives[3].end += d;
  FrameSampler sampler(bakeDefaults(0.1));
  const SampleStats full = sampler.update(before);
  const SampleStats step = sampler.update(after);
  EXPECT_FALSE(step.full);
  // Measured: 266,924 evaluations in full; the update 112,044 and 57,940 voxels combined (it
  // re-evaluates the leaves the primitive reaches from all their primitives: the persistent
  // per-component sums that let it subtract and add one primitive, 66,751, are gone).
  EXPECT_LE(full.evaluations, 294000u) << describe(full);
  EXPECT_LE(step.evaluations, 123300u) << describe(step);
  EXPECT_LE(step.combinedVoxels, 63800u) << describe(step);
}

}  // namespace
}  // namespace clay::vdb
