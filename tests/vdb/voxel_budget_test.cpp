#include "vdb/voxel_budget.h"

#include <gtest/gtest.h>

#include "tests/core/test_support.h"
#include "vdb/frame_sampler.h"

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

TEST(VoxelBudget, DefaultLimitIsSizedForThisMachine) {
  EXPECT_GT(vdb::defaultMaxVoxels(), std::uint64_t{10'000'000});
}

}  // namespace
}  // namespace clay
