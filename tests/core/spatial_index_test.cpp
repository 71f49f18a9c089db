// SPDX-License-Identifier: Apache-2.0
#include "core/spatial_index.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace clay {
namespace {

std::vector<Aabb> randomBoxes(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> c(-50, 50), r(0.1, 8);
  std::vector<Aabb> boxes;
  for (int i = 0; i < n; ++i) {
    const Vec3 centre(c(rng), c(rng), c(rng));
    const double h = r(rng);
    Aabb b;
    b.min = centre - Vec3::Constant(h);
    b.max = centre + Vec3::Constant(h * 0.5);
    boxes.push_back(b);
  }
  return boxes;
}

TEST(UniformGrid, CandidatesIncludeEveryBoxContainingThePointInOrder) {
  const auto boxes = randomBoxes(500, 1);
  UniformGrid grid;
  grid.build(boxes);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-60, 60);
  for (int i = 0; i < 20000; ++i) {
    const Vec3 p(u(rng), u(rng), u(rng));
    std::vector<std::uint32_t> got;
    grid.forEachCandidate(p, [&](std::uint32_t k) { got.push_back(k); });
    ASSERT_TRUE(std::is_sorted(got.begin(), got.end()));
    for (std::uint32_t k = 0; k < boxes.size(); ++k) {
      if (boxes[k].contains(p)) {
        ASSERT_TRUE(std::binary_search(got.begin(), got.end(), k)) << k;
      }
    }
  }
}

TEST(UniformGrid, PointsOnBoxFacesFindTheBox) {
  std::vector<Aabb> boxes(1);
  boxes[0].min = Vec3(0.1, 0.2, 0.3);
  boxes[0].max = Vec3(0.7, 1.9, 2.3);
  UniformGrid grid;
  grid.build(boxes, 0.1);
  for (const Vec3& p : {boxes[0].min, boxes[0].max, Vec3(0.7, 0.2, 2.3)}) {
    int hits = 0;
    grid.forEachCandidate(p, [&](std::uint32_t) { ++hits; });
    EXPECT_EQ(hits, 1) << p.transpose();
  }
}

TEST(UniformGrid, QueryReturnsExactlyTheOverlappingBoxes) {
  const auto boxes = randomBoxes(300, 3);
  UniformGrid grid;
  grid.build(boxes);
  Aabb q;
  q.min = Vec3(-10, -5, -20);
  q.max = Vec3(15, 12, 3);
  std::vector<std::uint32_t> want;
  for (std::uint32_t k = 0; k < boxes.size(); ++k) {
    if (boxes[k].overlaps(q)) want.push_back(k);
  }
  EXPECT_EQ(grid.query(q), want);
}

TEST(UniformGrid, StaysWithinItsBudgets) {
  const auto boxes = randomBoxes(2000, 4);
  UniformGrid grid;
  grid.build(boxes, 0.0, 1 << 12, 1 << 16);
  EXPECT_LE(grid.cellCount(), 1 << 12);
  EXPECT_LE(grid.entryCount(), 1u << 16);
}

TEST(UniformGrid, EmptyAndFarAwayQueriesFindNothing) {
  UniformGrid grid;
  grid.build({});
  int hits = 0;
  grid.forEachCandidate(Vec3(0, 0, 0), [&](std::uint32_t) { ++hits; });
  const auto boxes = randomBoxes(10, 5);
  grid.build(boxes);
  grid.forEachCandidate(Vec3(1e300, 0, 0), [&](std::uint32_t) { ++hits; });
  grid.forEachCandidate(Vec3(NAN, 0, 0), [&](std::uint32_t) { ++hits; });
  EXPECT_EQ(hits, 0);
}

}  // namespace
}  // namespace clay
