// SPDX-License-Identifier: Apache-2.0
#include "vdb/voxel_budget.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "tests/core/test_support.h"
#include "tests/vdb/vdb_test_support.h"
#include "vdb/frame_sampler.h"
#include "vdb/node_overhead.h"

namespace clay {
namespace {

TEST(VoxelBudget, BoundsWhatTheSamplerAllocates) {
  for (const char* name : {"dancer.model", "collision-three.model", "segments.model"}) {
    const Scene s = test::loadExample(name);
    const double h = 0.2;
    const auto estimate = vdb::estimateVoxels(s, h);
    EXPECT_TRUE(estimate.exact);
    vdb::FrameSampler sampler{vdb::SamplerOptions(h)};
    const auto stats = sampler.sampleFull(s);
    EXPECT_GE(estimate.densityVoxels, sampler.frame().field->tree().leafCount() * 512) << name;
    EXPECT_GE(estimate.densityVoxels, stats.activeVoxels);
    // Leaf-box rounding aside, the estimate is not wildly pessimistic.
    EXPECT_LE(estimate.densityVoxels, 4 * sampler.frame().field->tree().leafCount() * 512);
  }
}

// checkVoxelBudget accepts on the bound alone when it fits: it must bound the count.
TEST(VoxelBudget, TheBoxesBoundIsAtLeastTheCount) {
  for (const char* name : {"dancer.model", "collision-three.model", "segments.model"}) {
    const Scene s = test::loadExample(name);
    for (const double h : {0.4, 0.1, 0.05}) {
      const auto count = vdb::estimateVoxels(s, h), bound = vdb::boundVoxels(s, h);
      ASSERT_TRUE(count.exact);
      EXPECT_FALSE(bound.exact);
      EXPECT_GE(bound.densityVoxels, count.densityVoxels) << name << " " << h;
      EXPECT_GE(bound.componentVoxels, count.componentVoxels) << name << " " << h;
      EXPECT_GE(bound.nodeVoxels, count.nodeVoxels) << name << " " << h;
      // A frame refused by the count is refused with the bound checked first.
      EXPECT_THROW(vdb::checkVoxelBudget(s, h, count.total() - 1, 1), RefusedError);
      EXPECT_NO_THROW(vdb::checkVoxelBudget(s, h, count.total(), 1));
    }
  }
}

TEST(VoxelBudget, SuggestedVoxelSizeFits) {
  const Scene s = test::loadExample("dancer.model");
  const double h = 0.05;
  const auto estimate = vdb::estimateVoxels(s, h);
  const std::uint64_t limit = estimate.total() / 20;
  const double bigger = vdb::voxelSizeToFit(s, h, limit);
  EXPECT_GT(bigger, h);
  EXPECT_LE(vdb::estimateVoxels(s, bigger).total(), limit);
}

TEST(VoxelBudget, HugeScenesAreBoundedWithoutCountingEveryLeaf) {
  const Scene s = test::loadExample("dancer.model");
  const auto estimate = vdb::estimateVoxels(s, 1e-4);  // ~10^13 voxels: must not hang
  EXPECT_FALSE(estimate.exact);
  EXPECT_GT(estimate.total(), std::uint64_t{1} << 40);
}

// A primitive as wide as index space: the leaf count no longer wraps to a small number
// (tests/data/reliability/voxel-estimate-overflow.model estimated 0 and allocated until it
// died); it saturates and the frame is refused before anything is allocated.
TEST(VoxelBudget, EstimatesTooLargeToCountSaturateAndAreRefused) {
  const Scene s = test::sceneFromText(
      "iso 0.5\nobject O\n  component c\n    point (2097151,2097151,2097151) POV 2097151 1\n"
      "end\n");
  const auto estimate = vdb::estimateVoxels(s, 1.0);
  EXPECT_EQ(estimate.total(), ~std::uint64_t{0});
  EXPECT_THROW(vdb::checkVoxelBudget(s, 1.0, clay::defaultMaxVoxels(), 1), RefusedError);
}

// Components of a few voxels straddling the origin each hold four lower and four upper
// internal nodes of their accumulator tree (4 KB each), and each frame grid its own (1.2 MB
// a grid): thousands of components once took 2-5 times an estimate of leaves alone. The
// estimate bounds the real memory (what OpenVDB reports), at 48 bytes a voxel.
TEST(VoxelBudget, ManyComponentsCountTheirTreesInternalNodes) {
  std::vector<std::vector<Primitive>> prims;
  for (int c = 0; c < 200; ++c) {
    const Potential pot(PotentialKind::Pov, 0.6, 1);
    prims.push_back({Primitive::point(Vec3(0.5 * c, 0, 0), pot),
                     Primitive::point(Vec3(0.5 * c + 0.2, 0, 0), pot)});
  }
  const Scene s = test::assembleScene(prims);
  const double h = 0.1;
  std::uint64_t bytes = 0;
  vdb::FrameSampler sampler(vdb::SamplerOptions{h});
  sampler.sampleFull(s);
  const frames::Frame& f = sampler.frame();
  for (const openvdb::GridBase::ConstPtr& g :
       {openvdb::GridBase::ConstPtr(f.field), openvdb::GridBase::ConstPtr(f.density),
        openvdb::GridBase::ConstPtr(f.surface), openvdb::GridBase::ConstPtr(f.velocity),
        openvdb::GridBase::ConstPtr(f.component), openvdb::GridBase::ConstPtr(f.colour)}) {
    if (g) bytes += g->memUsage();
  }
  const std::uint64_t estimated = vdb::estimateVoxels(s, h).total() * clay::kBudgetBytesPerVoxel;
  EXPECT_GE(estimated, bytes);
  EXPECT_LE(estimated, 3 * bytes);
}

TEST(VoxelBudget, DefaultLimitIsSizedForThisMachine) {
  EXPECT_GT(clay::defaultMaxVoxels(), std::uint64_t{10'000'000});
}

}  // namespace
}  // namespace clay
