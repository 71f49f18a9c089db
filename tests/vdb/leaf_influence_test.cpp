// SPDX-License-Identifier: Apache-2.0
// The influence an update lists (some leaves only) against the whole frame's, and the
// whole's pair count without making it.
#include "vdb/leaf_influence.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "tests/core/test_support.h"

namespace clay {
namespace {

using openvdb::Coord;

TEST(LeafInfluence, SomeLeavesOnlyGiveThoseLeavesOfTheWhole) {
  const Scene scene = test::loadExample("dancer.model");
  const double h = 0.4;
  const vdb::LeafInfluence whole(scene, h);
  ASSERT_GT(whole.leafCount(), 100u);
  // Every third leaf of the whole, and leaves no primitive reaches (left out).
  std::vector<Coord> only;
  for (std::size_t k = 0; k < whole.leafCount(); k += 3) only.push_back(whole.origin(k));
  only.push_back(Coord(800000, 800000, 800000));
  std::sort(only.begin(), only.end());
  const vdb::LeafInfluence some(scene, h, only);
  ASSERT_EQ(some.leafCount(), only.size() - 1);
  for (std::size_t k = 0; k < some.leafCount(); ++k) {
    const std::size_t w = whole.find(some.origin(k));
    ASSERT_NE(w, vdb::LeafInfluence::npos) << some.origin(k);
    EXPECT_EQ(std::vector<std::uint32_t>(some.begin(k), some.end(k)),
              std::vector<std::uint32_t>(whole.begin(w), whole.end(w)))
        << some.origin(k);
  }
  EXPECT_EQ(some.find(Coord(800000, 800000, 800000)), vdb::LeafInfluence::npos);
}

TEST(LeafInfluence, PairsCountedWithoutTheListsAreTheWholesPairs) {
  const Scene scene = test::loadExample("dancer.model");
  for (const double h : {0.4, 0.15}) {
    const vdb::LeafInfluence whole(scene, h);
    std::uint64_t pairs = 0;
    for (std::size_t k = 0; k < whole.leafCount(); ++k) pairs += whole.end(k) - whole.begin(k);
    EXPECT_EQ(vdb::influencePairs(scene, h), pairs) << h;
  }
}

}  // namespace
}  // namespace clay
