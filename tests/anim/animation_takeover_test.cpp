// SPDX-License-Identifier: Apache-2.0
// The animation of an edited script taking over the previous version's states
// (anim/animation.h, anim/script_edit.h): an edit of an element starting at frame a keeps
// the states below a and the new frames are a fresh animation's bit for bit; an edit of the
// set-up keeps nothing. Frames simulated are counted, never timed.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "anim/animation.h"
#include "anim/script_edit.h"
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
using test::replaced;

// The Dancer's jump with hair, at 20 substeps a frame (the test's time, not its point).
const std::vector<std::string> kJumpSets = {"substeps 20"};

// Every frame of `edited` (in order, then the last again) equals a fresh animation's.
void expectFreshFrames(AnimationSource& edited, const Scene& model, const AnimScript& script) {
  AnimationSource fresh(model, script);
  for (int f = 0; f <= fresh.frames().last; ++f) {
    expectSameFrame(frameOf(edited, f), frameOf(fresh, f), f);
    if (::testing::Test::HasFatalFailure()) return;
  }
}

TEST(AnimationTakeover, AnEditedElementKeepsTheStatesOfTheFramesBeforeIt) {
  const Scene model = loadExample("dancer.model");
  const std::string text = exampleText("dancer-jump-hair.anim");
  AnimationSource before(model, parsed(model, text, kJumpSets));
  before.sceneAt(30);
  // The torso's turn of frame 22, and a comment line above it (every later line moves).
  const std::string edit = replaced(replaced(text, "plane torso (20,45)", "plane torso (25,45)"),
                                    "times 22 22", "# turned further\ntimes 22 22");
  const AnimScript script = parsed(model, edit, kJumpSets);
  EXPECT_EQ(before.editTo(script).firstFrame, 22);
  AnimationSource after(model, script, std::nullopt, before);
  EXPECT_EQ(after.takeover().edit.firstFrame, 22);
  EXPECT_EQ(after.takeover().framesKept, 22);
  EXPECT_EQ(after.framesSimulated(), 0);
  Frame shown = frameOf(after, 30);
  EXPECT_EQ(after.framesSimulated(), 9);  // frames 22 to 30
  AnimationSource fresh(model, script);
  expectSameFrame(shown, frameOf(fresh, 30), 30);
  expectFreshFrames(after, model, script);
  EXPECT_EQ(after.framesSimulated(), 9);  // every frame kept now: restored, not simulated
  // The previous animation is as it was.
  expectSameFrame(frameOf(before, 21), frameOf(after, 21), 21);
}

TEST(AnimationTakeover, AnAddedElementKeepsTheFramesBeforeItsStart) {
  const Scene model = loadExample("dancer.model");
  const std::string text = exampleText("dancer-jump-hair.anim");
  AnimationSource before(model, parsed(model, text, kJumpSets));
  before.sceneAt(30);
  const std::string edit =
      replaced(text, "\nend", "\ntimes 27 30\n  plane l_upper_arm (40,0)\nend");
  const AnimScript script = parsed(model, edit, kJumpSets);
  AnimationSource after(model, script, std::nullopt, before);
  EXPECT_EQ(after.takeover().edit.firstFrame, 27);
  after.sceneAt(30);
  EXPECT_EQ(after.framesSimulated(), 4);
  expectFreshFrames(after, model, script);
}

TEST(AnimationTakeover, AScriptThatReadsTheSameSimulatesNothing) {
  const Scene model = loadExample("dancer.model");
  const std::string text = exampleText("dancer-jump-hair.anim");
  AnimationSource before(model, parsed(model, text, kJumpSets));
  before.sceneAt(30);
  AnimationSource after(model, parsed(model, "# a comment\n" + text, kJumpSets), std::nullopt,
                        before);
  EXPECT_EQ(after.takeover().edit.firstFrame, ScriptEdit::kNothing);
  EXPECT_EQ(after.takeover().framesKept, 31);
  const Frame shown = frameOf(after, 30);  // restored, with frame 29's for `changed`
  EXPECT_EQ(after.framesSimulated(), 0);
  expectSameFrame(shown, frameOf(before, 30), 30);
}

TEST(AnimationTakeover, AParameterEditKeepsNothing) {
  const Scene model = loadExample("dancer.model");
  const std::string text = exampleText("dancer-jump-hair.anim");
  AnimationSource before(model, parsed(model, text, kJumpSets));
  before.sceneAt(30);
  const AnimScript script = parsed(model, "damping 0.6\n" + text, kJumpSets);
  EXPECT_EQ(before.editTo(script).firstFrame, ScriptEdit::kSetUp);
  AnimationSource after(model, script, std::nullopt, before);
  EXPECT_EQ(after.takeover().edit.firstFrame, ScriptEdit::kSetUp);
  EXPECT_EQ(after.takeover().edit.what, "the parameters changed");
  EXPECT_EQ(after.takeover().framesKept, 0);
  after.sceneAt(30);
  EXPECT_EQ(after.framesSimulated(), 31);
  expectFreshFrames(after, model, script);
}

// Stickleg's samba: a coat, `settle`, moves through coherence and the floor, and the volume
// keeper, whose rest volumes (frame 0's) are taken over with the states.
TEST(AnimationTakeover, TheSambaKeepsItsSettledStatesAndItsVolumeKeeper) {
  const Scene model = loadExample("stickleg.model");
  const std::string text = exampleText("stickleg-samba.anim");
  const std::vector<std::string> sets = {"preserve volume", "frames 0 8"};
  AnimationSource before(model, parsed(model, text, sets));
  EXPECT_EQ(before.framesSimulated(), 1);  // the keeper's frame 0
  before.sceneAt(8);
  const AnimScript script =
      parsed(model, replaced(text, "move hip 0 (-1.2,0,0)", "move hip 0 (-1.5,0,0)"), sets);
  AnimationSource after(model, script, std::nullopt, before);
  EXPECT_EQ(after.takeover().edit.firstFrame, 7);
  EXPECT_EQ(after.framesSimulated(), 0);  // neither the settling nor the keeper's frame 0
  after.sceneAt(8);
  EXPECT_EQ(after.framesSimulated(), 2);
  expectFreshFrames(after, model, script);
  // An edit of frame 0's element measures the rest volumes again, from the settled state.
  const AnimScript first =
      parsed(model, replaced(text, "move hip 0 (-3.6,0,0)", "move hip 0 (-3,0,0)"), sets);
  AnimationSource again(model, first, std::nullopt, before);
  EXPECT_EQ(again.takeover().edit.firstFrame, 0);
  EXPECT_EQ(again.takeover().framesKept, 0);
  EXPECT_EQ(again.framesSimulated(), 1);
  expectFreshFrames(again, model, first);
}

}  // namespace
}  // namespace clay::anim
