// SPDX-License-Identifier: Apache-2.0
// The flesh work budget (anim/flesh_budget.h): a coat too fine to animate in useful time is
// refused before frame 0, in seconds, with what to change; the bundled flesh stays far
// inside the budget; settling is bounded too.
#include "anim/flesh_budget.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "anim/animation.h"
#include "core/error.h"
#include "tests/anim/anim_parser_test_support.h"

namespace clay::anim {
namespace {

using parser_test::dancer;
using parser_test::parse;

// Opens the animation (the budget is checked in the constructor, before frame 0).
void openAnimation(const std::string& text) {
  AnimationSource source(dancer(), parse(text));
}

TEST(FleshBudget, ACoatTooFineToAnimateIsRefusedBeforeTheFirstFrame) {
  // The fault run's `coat torso steps 1 1` took over 300 s for two frames.
  std::ifstream in(std::string(CLAY_SOURCE_DIR) + "/tests/data/reliability/anim-coat-steps-1.anim");
  std::stringstream text;
  text << "object Dancer\n" << in.rdbuf() << "\nend\n";
  try {
    AnimationSource source(dancer(), parse(text.str()));
    FAIL() << "accepted";
  } catch (const RefusedError& e) {
    EXPECT_NE(std::string(e.what()).find("use larger coat steps"), std::string::npos) << e.what();
  }
}

TEST(FleshBudget, GeometricFleshAndModerateCoatsAreWithinIt) {
  EXPECT_NO_THROW(openAnimation("object Dancer\ncoat torso steps 30 30\nend\n"));
  EXPECT_NO_THROW(
      openAnimation("flesh motion geometric\nobject Dancer\ncoat torso steps 2 2\nend\n"));
}

TEST(FleshBudget, SettlingIsBoundedToo) {
  EXPECT_THROW(openAnimation("settle 100000\nobject Dancer\ncoat torso steps 10 10\nend\n"),
               RefusedError);
}

}  // namespace
}  // namespace clay::anim
