// SPDX-License-Identifier: Apache-2.0
// compareScripts (anim/script_edit.h): the first frame an edit of an animation script can
// change, from the two parsed scripts.
#include "anim/script_edit.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "anim/anim_parser.h"
#include "tests/core/test_support.h"

namespace clay::anim {
namespace {

// Stickleg's components: stick, hip, leg.
const char* const kScript = R"(object Stickleg
frames 0 20
times 1 6
  move hip 0 (1.2,0,0)
times 3 9
  plane leg (20,0)
times 10 12
  translate stick (0,1,0)
end
)";

class CompareScripts : public ::testing::Test {
 protected:
  AnimScript parse(const std::string& text, const std::vector<std::string>& sets = {}) {
    std::vector<SourceText> overrides;
    for (const auto& s : sets) overrides.emplace_back("--set", s);
    return parseAnimation(SourceText("edit.anim", text), model_, overrides);
  }
  // compareScripts of kScript and `text`.
  ScriptEdit edit(const std::string& text, const std::vector<std::string>& sets = {}) {
    return compareScripts(parse(kScript), parse(text, sets));
  }
  static std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
  }
  Scene model_ = test::loadExample("stickleg.model");
};

TEST_F(CompareScripts, TheSameScriptChangesNothingWhateverItsLines) {
  EXPECT_EQ(edit(kScript).firstFrame, ScriptEdit::kNothing);
  // Comments and blank lines move every later line: locations are not compared.
  const ScriptEdit moved = edit(replaced(kScript, "times 3 9", "\n# the leg\n\ntimes 3 9"));
  EXPECT_EQ(moved.firstFrame, ScriptEdit::kNothing);
  EXPECT_EQ(moved.what, "nothing changed");
  // The range's end only says which frames may be asked for.
  EXPECT_EQ(edit(replaced(kScript, "frames 0 20", "frames 0 40")).firstFrame, ScriptEdit::kNothing);
}

TEST_F(CompareScripts, AnElementAddedRemovedOrChangedReachesFromItsFirstFrame) {
  EXPECT_EQ(edit(replaced(kScript, "plane leg (20,0)", "plane leg (25,0)")).firstFrame, 3);
  EXPECT_EQ(edit(replaced(kScript, "times 3 9", "times 3 8")).firstFrame, 3);  // its last
  EXPECT_EQ(edit(replaced(kScript, "times 3 9", "times 4 9")).firstFrame, 3);  // was at 3
  EXPECT_EQ(edit(replaced(kScript, "(1.2,0,0)", "(1.2,0,0.1)")).firstFrame, 1);
  const ScriptEdit added = edit(replaced(kScript, "end", "times 15 16\n  plane leg (5,0)\nend"));
  EXPECT_EQ(added.firstFrame, 15);
  EXPECT_EQ(added.what, "the elements from frame 15 on changed");
  EXPECT_EQ(edit(replaced(kScript, "times 10 12\n  translate stick (0,1,0)\n", "")).firstFrame, 10);
  // A statement added to an element.
  EXPECT_EQ(edit(replaced(kScript, "  translate stick", "  plane hip (5,0)\n  translate stick"))
                .firstFrame,
            10);
  // -0 is not 0: numbers are compared bit for bit.
  EXPECT_EQ(edit(replaced(kScript, "(0,1,0)", "(-0,1,0)")).firstFrame, 10);
}

TEST_F(CompareScripts, ElementsReorderedReachFromTheFirstFrameTheirOrderChanges) {
  // The pose is a product of movements in script order: swapped elements differ from the
  // later one's first frame (before it, the started elements are the same sequence).
  const std::string swapped = R"(object Stickleg
frames 0 20
times 3 9
  plane leg (20,0)
times 1 6
  move hip 0 (1.2,0,0)
times 10 12
  translate stick (0,1,0)
end
)";
  EXPECT_EQ(edit(swapped).firstFrame, 3);
}

TEST_F(CompareScripts, AnEditOfTheSetUpKeepsNothing) {
  for (const char* set :
       {"damping 0.6", "gravity (0,-5,0)", "firmness 0.8 0.7", "settle 2", "preserve volume",
        "knob follow_through 0.5", "substeps 5", "floor (0,1,0) -1", "frames 1 20"}) {
    const ScriptEdit e = edit(kScript, {set});
    EXPECT_EQ(e.firstFrame, ScriptEdit::kSetUp) << set;
  }
  EXPECT_EQ(edit(kScript, {"damping 0.6"}).what, "the parameters changed");
  EXPECT_EQ(edit(kScript, {"frames 1 20"}).what, "the frame range's start changed");
  EXPECT_EQ(edit(replaced(kScript, "times 1 6", "coat leg\ntimes 1 6")).what, "the coats changed");
  EXPECT_EQ(edit(replaced(kScript, "times 1 6", "connect stick 0 leg 0\ntimes 1 6")).what,
            "the connections changed");
  EXPECT_EQ(edit(replaced(kScript, "times 1 6",
                          "strand leg 0 at (0,0,0) direction (1,0,0) count 3\n"
                          "times 1 6"))
                .what,
            "the strands changed");
}

}  // namespace
}  // namespace clay::anim
