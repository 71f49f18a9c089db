// SPDX-License-Identifier: Apache-2.0
// The animation's checkpoints (anim/state_checkpoints.h) and their takeover by the animation
// of an edited script (anim/animation.h): frames asked in any order, or by an animation that
// took over an earlier version's states, are bit for bit a fresh animation's in order; the
// frames simulated are counted, never timed.
#include <gtest/gtest.h>

#include <cctype>
#include <random>
#include <string>
#include <vector>

#include "anim/animation.h"
#include "tests/anim/animation_frames_support.h"
#include "tests/core/test_support.h"

namespace clay::anim {
namespace {

using test::exampleText;
using test::expectSameFrame;
using test::Frame;
using test::frameOf;
using test::loadExample;
using test::parsed;

std::vector<Frame> inOrder(AnimationSource& source) {
  std::vector<Frame> frames;
  for (int f = 0; f <= source.frames().last; ++f) frames.push_back(frameOf(source, f));
  return frames;
}

// Backward, then at random with repeats, then forward by twos: every frame as in order.
void expectAnyOrderIsInOrder(AnimationSource& source, const std::vector<Frame>& expected) {
  const int last = source.frames().last;
  std::vector<int> order;
  for (int f = last; f >= 0; --f) order.push_back(f);
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> pick(0, last);
  for (int k = 0; k < last; ++k) {
    const int f = pick(rng);
    order.push_back(f);
    if (k % 3 == 0) order.push_back(f);  // the same frame again
  }
  for (int f = 0; f <= last; f += 2) order.push_back(f);
  for (const int f : order) {
    SCOPED_TRACE("frame " + std::to_string(f));
    expectSameFrame(frameOf(source, f), expected[size_t(f)], f);
    if (::testing::Test::HasFatalFailure()) return;
  }
}

struct Case {
  const char* model;
  const char* anim;
  std::vector<std::string> sets;
};

// Flesh physics (strands, a coat), alternating damping, `settle`, coherence with moves and
// a floor, and `preserve volume`.
const Case kCases[] = {
    {"dancer.model", "dancer-jump-hair.anim", {"frames 0 12", "substeps 20"}},
    {"dancer.model", "dancer-lean-hair.anim", {"damping -0.1 0.5", "bounce full"}},
    {"clay-chunk.model", "chunk-pull-chain.anim", {}},
    {"tripod.model", "tripod-pull.anim", {}},
    {"stickleg.model", "stickleg-samba.anim", {}},
    {"stickleg.model", "stickleg-samba.anim", {"preserve volume", "frames 0 5"}},
};

class AnimationCheckpoints : public ::testing::TestWithParam<Case> {};

TEST_P(AnimationCheckpoints, FramesInAnyOrderAreBitForBitTheFramesInOrder) {
  const Case& c = GetParam();
  const Scene model = loadExample(c.model);
  const AnimScript script = parsed(model, exampleText(c.anim), c.sets);
  AnimationSource fresh(model, script);
  const std::vector<Frame> expected = inOrder(fresh);
  AnimationSource any(model, script);
  expectAnyOrderIsInOrder(any, expected);
  EXPECT_EQ(any.checkpoints().spacing(), 1);
  // Thinned to a budget of about three states, the frames are the same.
  AnimationSource thin(model, script);
  thin.sceneAt(0);
  thin.setCheckpointBudget(3 * thin.checkpoints().bytes() / 2);
  expectAnyOrderIsInOrder(thin, expected);
  EXPECT_GT(thin.checkpoints().spacing(), 1);
  EXPECT_LE(thin.checkpoints().count(), 3u);
}

INSTANTIATE_TEST_SUITE_P(Examples, AnimationCheckpoints, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& p) {
                           std::string name = std::string(p.param.anim) + std::to_string(p.index);
                           for (char& ch : name) {
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           }
                           return name;
                         });

TEST(AnimationCheckpoints, AFrameKeptIsRestoredAnotherSimulatedFromTheLatestStateBeforeIt) {
  const Scene model = loadExample("dancer.model");
  AnimationSource source(
      model, parsed(model, exampleText("dancer-jump-hair.anim"), {"frames 0 12", "substeps 10"}));
  source.sceneAt(12);
  EXPECT_EQ(source.framesSimulated(), 13);
  EXPECT_EQ(source.checkpoints().count(), 14u);  // every frame and the rest state
  source.sceneAt(12);                            // the frame held: nothing to do
  source.sceneAt(5);                             // kept, with frame 4 for `changed`
  source.sceneAt(0);
  EXPECT_EQ(source.framesSimulated(), 13);
  // Room for about five states: frames 3, 7 and 11 and the rest state stay.
  source.setCheckpointBudget(5 * source.checkpoints().bytes() / 14);
  EXPECT_EQ(source.checkpoints().spacing(), 4);
  EXPECT_EQ(source.checkpoints().count(), 4u);
  source.sceneAt(9);  // from frame 7's state
  EXPECT_EQ(source.framesSimulated(), 15);
  source.sceneAt(2);  // from the rest state
  EXPECT_EQ(source.framesSimulated(), 18);
  source.sceneAt(11);  // kept, but not frame 10 for `changed`: from frame 7's
  EXPECT_EQ(source.framesSimulated(), 22);
}

TEST(AnimationCheckpoints, AThinnedStoreKeepsEveryKthFrameWithinItsBudget) {
  const Scene model = loadExample("dancer.model");
  AnimationSource source(model,
                         parsed(model, exampleText("dancer-jump-hair.anim"), {"substeps 10"}));
  source.sceneAt(0);
  const std::size_t state = source.checkpoints().bytes() / 2;  // the rest state and frame 0's
  source.setCheckpointBudget(8 * state);
  source.sceneAt(30);
  const StateCheckpoints& kept = source.checkpoints();
  EXPECT_LE(kept.bytes(), kept.budget());
  // Thinned twice, at frames 7 and 15: frames 3, 7, ..., 27 and the rest state.
  EXPECT_EQ(kept.spacing(), 4);
  EXPECT_EQ(kept.count(), 8u);
  EXPECT_EQ(kept.lastFrame(), 27);
  const long before = source.framesSimulated();
  source.sceneAt(18);  // from frame 15's state
  EXPECT_EQ(source.framesSimulated() - before, 3);
}

}  // namespace
}  // namespace clay::anim
