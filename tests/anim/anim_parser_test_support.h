// SPDX-License-Identifier: Apache-2.0
// Shared by the animation-parser tests (anim_parser_test.cpp, anim_parser_errors_test.cpp):
// the thesis's Fig 4.11 script, the Dancer model and a parse shortcut.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "anim/anim_parser.h"
#include "tests/core/test_support.h"

namespace clay::anim::parser_test {

// The project's transcription of Fig 4.11 (reconstructed), as bundled in
// examples/dancer-jump.anim; the test compares the two, and the shared thesis material's
// copy where it is present.
inline const char* const kDancerJump =
    R"(# Fig 4.11: a jump in "first" landing in "second" (reconstructed from damaged OCR).
object Dancer
times 1 1
translate waist (0,-1,0)
plane l_thigh (-20,0)
plane r_thigh (20,0)
plane l_lower_leg (30,0)
plane r_lower_leg (-30,0)
plane l_upper_arm (-5,0)
plane r_upper_arm (5,0)
times 2 2
plane l_foot (80,0)
plane r_foot (-80,0)
plane l_thigh (25,0)
plane r_thigh (-25,0)
times 2 3
translate waist (0,10,0)
plane l_upper_arm (15,10)
plane r_upper_arm (-15,10)
times 4 6
translate waist (0,-10,0)
times 5 6
plane l_upper_arm (-60,100)
plane r_upper_arm (-60,100)
plane l_foot (-80,0)
plane r_foot (80,0)
plane l_lower_leg (30,0)
plane r_lower_leg (-30,0)
times 6 6
plane l_thigh (-5,0)
plane r_thigh (5,0)
plane l_lower_leg (10,0)
plane r_lower_leg (-10,0)
conical l_upper_arm (60,45,45,60)
conical r_upper_arm (-60,45,135,60)
times 7 7
plane torso (20,45)
end
)";

/// The bundled Dancer, loaded once.
inline const Scene& dancer() {
  static const Scene scene = test::loadExample("dancer.model");
  return scene;
}

/// The index of Dancer/`name`; a failed expectation if there is none.
inline int comp(const std::string& name) {
  const int c = dancer().findComponent("Dancer/" + name);
  EXPECT_GE(c, 0) << name;
  return c;
}

/// Parses `text` as "t.anim" for the Dancer.
inline AnimScript parse(const std::string& text, const std::vector<SourceText>& overrides = {}) {
  return parseAnimation(SourceText("t.anim", text), dancer(), overrides);
}

}  // namespace clay::anim::parser_test
