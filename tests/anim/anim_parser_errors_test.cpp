// SPDX-License-Identifier: Apache-2.0
// The animation language's diagnostics (docs/animation-language.md, Errors): the exact
// message and location of each error, and no crash on truncated or garbled input.
#include "anim/anim_parser.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "core/error.h"
#include "tests/anim/anim_parser_test_support.h"

namespace clay::anim {
namespace {

using parser_test::dancer;
using parser_test::kDancerJump;
using parser_test::parse;

// ---------------------------------------------------------------------------------------
// Diagnostics: the exact first line of what(), then the quoted line and a caret under the
// column.

struct BadScript {
  const char* script;
  const char* override;  // parsed as "--set" when not null
  const char* expected;  // file:line:col: message
};

const BadScript kBadScripts[] = {
    {"object Dancer\ntimes 1 2\n  plane l_thihg (10, 0)\n", nullptr,
     "bad.anim:3:9: unknown component 'l_thihg' in object 'Dancer'; did you mean 'l_thigh'?"},
    {"object Dancer\ntimes 1 2\n  plnae l_thigh (10, 0)\n", nullptr,
     "bad.anim:3:3: expected a statement keyword, found 'plnae'; did you mean 'plane'?"},
    {"timestpe 0.1", nullptr,
     "bad.anim:1:1: expected a statement keyword, found 'timestpe'; did you mean 'timestep'?"},
    {"object Dancer\ntimes 1 2\n  move head 3 (0, 1, 0)\n", nullptr,
     "bad.anim:3:13: primitive index 3 is out of range: 'Dancer/head' has 3 primitives "
     "(indices 0 to 2)"},
    {"object Dancer connect head 0 neck -1", nullptr,
     "bad.anim:1:35: primitive index -1 is out of range: 'Dancer/neck' has 1 primitive "
     "(indices 0 to 0)"},
    {"firmness 0.9 1.5", nullptr, "bad.anim:1:14: firmness must be in [0, 1], found 1.5"},
    {"flesh firmness -0.1 0.5", nullptr,
     "bad.anim:1:16: flesh firmness must be in [0, 1], found -0.1"},
    {"object Dancer\ntimes 1 1\nplane torso (20, 45\nend\n", nullptr,
     "bad.anim:4:1: expected ')' in the angles of `plane` (alpha, beta), found 'end'"},
    {"object Dancer\ntimes 1 1\nplane torso 20, 45)\n", nullptr,
     "bad.anim:3:13: expected the angles of `plane` as (alpha, beta) in degrees, found "
     "number 20"},
    {"object Dancer\ntimes 1 1\ntranslate waist (0,1)\n", nullptr,
     "bad.anim:3:21: expected ',' in the translation (x,y,z), found ')'"},
    {"object Dancer\ntimes 5 3\n", nullptr,
     "bad.anim:2:9: the last frame 3 is before the first frame 5"},
    {"object Dancer\ntimes 1.5 2\n", nullptr,
     "bad.anim:2:7: a frame number must be a whole number, found 1.5"},
    {"knob exaggeration 1.5", nullptr,
     "bad.anim:1:19: the exaggeration knob must be in [-1, 1], found 1.5"},
    {"preserve volume 0.7", nullptr,
     "bad.anim:1:17: the volume tolerance must be greater than 0 and less than 0.5 (0.01 is "
     "1%), found 0.7"},
    {"firmness 0.9 0.8\npreserve volume 0", nullptr,
     "bad.anim:2:17: the volume tolerance must be greater than 0 and less than 0.5 (0.01 is "
     "1%), found 0"},
    {"object Dancer\n", "preserve volume -0.01",
     "--set:1:17: the volume tolerance must be greater than 0 and less than 0.5 (0.01 is "
     "1%), found -0.01"},
    {"preserve volme 0.01", nullptr,
     "bad.anim:1:10: expected `volume` after `preserve`, found 'volme'; did you mean "
     "'volume'?"},
    {"preserve volume 0.01 spacing 0", nullptr,
     "bad.anim:1:30: the spacing must be positive, found 0"},
    {"knob squash_strech 0.5", nullptr,
     "bad.anim:1:6: unknown knob 'squash_strech'; did you mean 'squash_stretch'?"},
    {"object Dancer\n", "times 1 2",
     "--set:1:1: `times` is not allowed in an override, which takes parameter statements only"},
    {"object Dancer\n", "firmness 0.5 2", "--set:1:14: firmness must be in [0, 1], found 2"},
    {"lennard_jones b1 10 cutof 2", nullptr,
     "bad.anim:1:21: expected an option of `lennard_jones` (`b1`, `n`, `m` or `cutoff`) or "
     "the next statement, found 'cutof'; did you mean 'cutoff'?"},
    {"lennard_jones m 4", nullptr,
     "bad.anim:1:17: n must be greater than m, found n = 4 and m = 4"},
    {"coat Dancer/head radius 1 stength 2", nullptr,
     "bad.anim:1:27: expected an option of `coat` (`radius`, `strength` or `steps`) or the "
     "next statement, found 'stength'; did you mean 'strength'?"},
    {"object Dancer\ncoat head radius 1 radius 2", nullptr,
     "bad.anim:2:20: `radius` is given twice in this `coat` statement"},
    {"object Dancer\ntimes 1 2\nrotatory low_neck (10)\n", nullptr,
     "bad.anim:3:10: 'low_neck' has 3 instances in object 'Dancer': name one of them, "
     "'low_neck#1' ... 'low_neck#3'"},
    {"object Dancer\ntimes 1 1\nplane groin#3 (1, 0)", nullptr,
     "bad.anim:3:7: 'groin' has 2 instances, so '#3' does not exist"},
    {"object Dancer\nplane torso (1, 2)\n", nullptr,
     "bad.anim:2:1: `plane` outside a motion element: start one with `times FIRST LAST`"},
    {"times 1 2\n", nullptr,
     "bad.anim:1:1: expected `object NAME` before `times`: motion elements belong to an "
     "object's section"},
    {"object Dancer\nend\ntimes 1 2\n", nullptr,
     "bad.anim:3:1: expected the end of the file after `end`, found 'times'"},
    {"object Dancr\n", nullptr, "bad.anim:1:8: unknown object 'Dancr'; did you mean 'Dancer'?"},
    {"floor (0,0,0) 1", nullptr, "bad.anim:1:7: the floor's normal must not be zero"},
    {"floor of", nullptr,
     "bad.anim:1:7: expected the floor's normal (x,y,z) or `off`, found 'of'; did you mean "
     "'off'?"},
    {"network nieghbours\niterate 2", nullptr,
     "bad.anim:1:9: expected `chain`, `neighbours` or `none` after `network`, found "
     "'nieghbours'; did you mean 'neighbours'?"},
    {"object Dancer\ntimes 1 2\nplane\ntimes 3 4\n", nullptr,
     "bad.anim:4:1: expected a component name after `plane`, found the keyword `times`"},
    {"object Dancer\nstrand head 0 at (0,0,0) direction (0,1,0)", nullptr,
     "bad.anim:2:43: expected `count N` to complete the `strand` on 'Dancer/head', found end "
     "of file"},
    {"object Dancer strand head 0 at (0,0,0) direction (0,0,0) count 3", nullptr,
     "bad.anim:1:50: the strand's direction must not be zero"},
    {"damping 0.5 1.2", nullptr, "bad.anim:1:13: the damping factor must be in [-1, 1], found 1.2"},
    {"substeps 0", nullptr, "bad.anim:1:10: substeps must be in [1, 1000], found 0"},
    {"timestep 0", nullptr, "bad.anim:1:10: the time step must be positive, found 0"},
    // Absurd physics would overflow the integration (tests/data/reliability).
    {"timestep 1e308", nullptr,
     "bad.anim:1:10: the time step must be at most 10 time units, found 1e308"},
    {"gravity (0, -1e308, 0)", nullptr,
     "bad.anim:1:9: the gravity acceleration must be at most 1e+06 world units per time unit "
     "squared along each axis"},
    {"drag -1", nullptr, "bad.anim:1:6: drag must be at least 0, found -1"},
    {"settle 100001", nullptr,
     "bad.anim:1:8: the number of settling frames must be in [0, 100000], found 100001"},
    {"setle 10", nullptr,
     "bad.anim:1:1: expected a statement keyword, found 'setle'; did you mean 'settle'?"},
    {"object Dancer\nconnect head 0 head 0", nullptr,
     "bad.anim:2:21: a primitive cannot be connected to itself"},
    {"adjacent yes", nullptr,
     "bad.anim:1:10: expected `on` or `off` after `adjacent`, found 'yes'"},
    {"iterate 1e999", nullptr, "bad.anim:1:9: number '1e999' is out of range"},
};

TEST(AnimParserErrors, BadScriptsGiveTheExactDiagnostic) {
  for (const BadScript& bad : kBadScripts) {
    const SourceText source("bad.anim", bad.script);
    std::vector<SourceText> overrides;
    if (bad.override) overrides.emplace_back("--set", bad.override);
    try {
      parseAnimation(source, dancer(), overrides);
      ADD_FAILURE() << "no error for: " << bad.script;
    } catch (const ScriptError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.substr(0, what.find('\n')), bad.expected) << bad.script;
      // The excerpt quotes the offending line and puts the caret under the column.
      const SourceText& where = bad.override ? overrides[0] : source;
      const std::string line = where.lineText(e.location().line);
      if (!line.empty()) {
        const std::string caret = std::string(static_cast<size_t>(e.location().column) - 1, ' ');
        EXPECT_EQ(what.substr(what.find('\n')), "\n    " + line + "\n    " + caret + "^")
            << bad.expected;
      }
    }
  }
}

TEST(AnimParserErrors, UnknownLimbQuotesTheLineWithACaret) {
  try {
    parse("object Dancer\ntimes 1 2\n  plane l_thihg (10, 0)\n");
    FAIL();
  } catch (const ScriptError& e) {
    EXPECT_EQ(std::string(e.what()),
              "t.anim:3:9: unknown component 'l_thihg' in object 'Dancer'; did you mean "
              "'l_thigh'?\n"
              "      plane l_thihg (10, 0)\n"
              "            ^");
  }
}

// ---------------------------------------------------------------------------------------
// Robustness: truncations and garbled versions of a valid script parse or throw a
// ScriptError located inside the text; nothing else escapes.

// Empty if `text` parses or fails with a well-located ScriptError; else the problem.
std::string problemWith(const std::string& text, const std::vector<SourceText>& overrides = {}) {
  try {
    parseAnimation(SourceText("r.anim", text), dancer(), overrides);
    return {};
  } catch (const ScriptError& e) {
    const SourceLocation& at = e.location();
    const std::string& name = at.file == "r.anim" ? text : overrides.at(0).text();
    const int lines = static_cast<int>(std::count(name.begin(), name.end(), '\n')) + 1;
    if (at.line < 1 || at.line > lines || at.column < 1) return "bad location: " + at.str();
    const std::string prefix = at.str() + ": ";
    if (std::string(e.what()).compare(0, prefix.size(), prefix) != 0) return e.what();
    return {};
  } catch (const std::exception& e) {
    return std::string("not a ScriptError: ") + e.what();
  } catch (...) {
    return "a non-standard exception";
  }
}

TEST(AnimParserRobustness, EveryPrefixParsesOrFailsCleanly) {
  const std::string text = kDancerJump;
  for (size_t n = 0; n <= text.size(); ++n) {
    const std::string problem = problemWith(text.substr(0, n));
    ASSERT_EQ(problem, "") << "truncated to " << n << " bytes";
  }
}

TEST(AnimParserRobustness, GarbledScriptsParseOrFailCleanly) {
  static const char* const kPieces[] = {"(",        ")",
                                        ",",        "#",
                                        "\n",       "-",
                                        "1e999",    "0",
                                        "-1",       "1.5",
                                        "times",    "end",
                                        "object",   "plane",
                                        "move",     "conical",
                                        "coat",     "strand",
                                        "at",       "count",
                                        "tip",      "firmness",
                                        "flesh",    "network",
                                        "knob",     "connect",
                                        "low_neck", "groin#0",
                                        "groin#9",  "Dancer/",
                                        "X/head",   "\xff",
                                        "floor",    "lennard_jones",
                                        "n",        "m",
                                        "off",      "(0,0,0)",
                                        "damping",  "\t"};
  std::mt19937 rng(20240612u);
  auto uniform = [&](size_t n) { return std::uniform_int_distribution<size_t>(0, n - 1)(rng); };
  const std::string original = std::string(kDancerJump) +
                               "firmness torso 0.5 0.5 coat head radius 1 strand head 0 at "
                               "(0,0,0) direction (0,1,0) count 3 tip 1 1\n";
  int parsed = 0, rejected = 0;
  for (int i = 0; i < 3000; ++i) {
    std::string text = original.substr(0, original.rfind("end"));
    for (int k = 0, count = 1 + static_cast<int>(uniform(3)); k < count; ++k) {
      const size_t at = uniform(text.size() + 1);
      switch (uniform(4)) {
        case 0:
          text.erase(at, 1 + uniform(12));
          break;
        case 1:
          text.insert(at, 1, static_cast<char>(uniform(256)));
          break;
        default:
          text.insert(at, std::string(" ") + kPieces[uniform(std::size(kPieces))] + " ");
          break;
      }
    }
    const std::string problem = problemWith(text);
    ASSERT_EQ(problem, "") << "mutant " << i << ":\n" << text;
    const std::string asOverride = problemWith("", {SourceText("--set", text)});
    ASSERT_EQ(asOverride, "") << "override mutant " << i << ":\n" << text;
    try {
      parseAnimation(SourceText("r.anim", text), dancer());
      ++parsed;
    } catch (const ScriptError&) {
      ++rejected;
    }
  }
  EXPECT_GT(parsed, 0);
  EXPECT_GT(rejected, 0);
}

TEST(AnimParserRobustness, PathologicalInputsFailCleanly) {
  EXPECT_EQ(problemWith(std::string(100000, '(')), "");
  EXPECT_EQ(problemWith("object Dancer times 1 2 plane torso " + std::string(100000, '(')), "");
  EXPECT_EQ(problemWith("object Dancer times 1 2 plane " + std::string(100000, 'x') + " (1,2)"),
            "");
  EXPECT_EQ(problemWith("damping" + std::string(100000, ' ') + "0.5"), "");
  for (int b = 0; b < 256; ++b) {
    EXPECT_EQ(problemWith(std::string(1, static_cast<char>(b))), "") << b;
    EXPECT_EQ(problemWith("object Dancer times 1 2 " + std::string(1, static_cast<char>(b))), "")
        << b;
  }
}

}  // namespace
}  // namespace clay::anim
