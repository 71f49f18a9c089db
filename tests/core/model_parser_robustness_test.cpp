// SPDX-License-Identifier: Apache-2.0
// No input crashes or hangs the modelling-script parser and the scene builder: truncated
// examples, random mutations of the examples and pathological files either load or throw a
// ScriptError located inside the text (anything else is a failure).
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/model_parser.h"
#include "core/scene_builder.h"

namespace clay {
namespace {

std::string readExample(const std::string& name) {
  const std::string path = std::string(CLAY_SOURCE_DIR) + "/examples/" + name;
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in) << "cannot read " << path;
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

enum class OutcomeKind { Loaded, ScriptError, OtherException };

struct Outcome {
  OutcomeKind kind = OutcomeKind::Loaded;
  std::string what;            // ScriptError::what() or the other exception's what()
  SourceLocation location;     // For ScriptError.
  std::optional<Scene> scene;  // For Loaded.
};

// Parses and builds `text` as the script `name`, catching everything.
Outcome load(const std::string& name, const std::string& text) {
  Outcome out;
  try {
    const SourceText source(name, text);
    out.scene = buildScene(parseModel(source), &source);
    out.kind = OutcomeKind::Loaded;
  } catch (const ScriptError& e) {
    out.kind = OutcomeKind::ScriptError;
    out.what = e.what();
    out.location = e.location();
  } catch (const std::exception& e) {
    out.kind = OutcomeKind::OtherException;
    out.what = e.what();
  } catch (...) {
    out.kind = OutcomeKind::OtherException;
    out.what = "a non-standard exception";
  }
  return out;
}

// A short, printable rendering of a script for failure messages.
std::string excerptOf(const std::string& text, size_t limit = 400) {
  std::string out;
  for (char c : text.substr(0, limit)) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n\n";
    } else if (u < 0x20 || u >= 0x7f) {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[u >> 4];
      out += hex[u & 0xf];
    } else {
      out += c;
    }
  }
  if (text.size() > limit) out += "...";
  return out;
}

// Length of each 1-based line (index 0 unused), in bytes, newline excluded.
std::vector<size_t> lineLengths(const std::string& text) {
  std::vector<size_t> lengths{0};
  size_t start = 0;
  while (true) {
    const size_t nl = text.find('\n', start);
    if (nl == std::string::npos) {
      lengths.push_back(text.size() - start);
      break;
    }
    lengths.push_back(nl - start);
    start = nl + 1;
  }
  return lengths;
}

// Empty if `out` is acceptable for `text`: loaded, or a ScriptError that points inside the
// text, names the file and starts its what() with the location. Otherwise the problem.
std::string problemWith(const Outcome& out, const std::string& name, const std::string& text) {
  switch (out.kind) {
    case OutcomeKind::Loaded:
      return {};
    case OutcomeKind::OtherException:
      return "threw something other than ScriptError: " + out.what;
    case OutcomeKind::ScriptError:
      break;
  }
  const std::vector<size_t> lengths = lineLengths(text);
  const int lines = static_cast<int>(lengths.size()) - 1;  // newlines + 1
  const SourceLocation& loc = out.location;
  if (loc.file != name) return "error names file '" + loc.file + "': " + out.what;
  if (loc.line < 1 || loc.line > lines + 1 || loc.column < 1) {
    return "error location " + loc.str() + " is outside the text (" + std::to_string(lines) +
           " lines): " + out.what;
  }
  if (loc.line <= lines &&
      static_cast<size_t>(loc.column) > lengths[static_cast<size_t>(loc.line)] + 1) {
    return "error column " + loc.str() + " lies beyond the end of its line (" +
           std::to_string(lengths[static_cast<size_t>(loc.line)]) + " bytes): " + out.what;
  }
  const std::string prefix = loc.str() + ": ";
  if (out.what.compare(0, prefix.size(), prefix) != 0) {
    return "what() does not start with '" + prefix + "': " + out.what;
  }
  return {};
}

void expectLoadsOrScriptError(const std::string& name, const std::string& text,
                              const std::string& what) {
  const Outcome out = load(name, text);
  const std::string problem = problemWith(out, name, text);
  EXPECT_TRUE(problem.empty()) << what << ": " << problem << "\ninput:\n" << excerptOf(text);
}

// ---------------------------------------------------------------------------------------
// (a) Every prefix of the examples.

void checkEveryPrefix(const std::string& example) {
  const std::string text = readExample(example);
  ASSERT_FALSE(text.empty());
  int failures = 0;
  for (size_t n = 0; n <= text.size() && failures < 10; ++n) {
    const std::string prefix = text.substr(0, n);
    const Outcome out = load(example, prefix);
    const std::string problem = problemWith(out, example, prefix);
    if (!problem.empty()) {
      ++failures;
      ADD_FAILURE() << example << " truncated to " << n << " bytes: " << problem;
    }
  }
  // The whole example loads.
  EXPECT_EQ(load(example, text).kind, OutcomeKind::Loaded) << example;
}

TEST(ModelParserRobustness, EveryPrefixOfTheDancerLoadsOrFailsCleanly) {
  checkEveryPrefix("dancer.model");
}

TEST(ModelParserRobustness, EveryPrefixOfSegmentsLoadsOrFailsCleanly) {
  checkEveryPrefix("segments.model");
}

// ---------------------------------------------------------------------------------------
// (b) Deterministic random mutations of the examples.

std::vector<std::string> splitKeepingNewlines(const std::string& text) {
  std::vector<std::string> lines;
  size_t start = 0;
  while (start < text.size()) {
    size_t nl = text.find('\n', start);
    nl = nl == std::string::npos ? text.size() : nl + 1;
    lines.push_back(text.substr(start, nl - start));
    start = nl;
  }
  return lines;
}

std::string joinLines(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l;
  return out;
}

class Mutator {
 public:
  explicit Mutator(std::uint32_t seed) : rng_(seed) {}

  std::string mutate(std::string text) {
    const int count = uniform(1, 3);
    for (int i = 0; i < count; ++i) text = mutateOnce(std::move(text));
    return text;
  }

 private:
  int uniform(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  size_t index(size_t size) {
    return size == 0 ? 0 : std::uniform_int_distribution<size_t>(0, size - 1)(rng_);
  }
  char anyByte() { return static_cast<char>(uniform(0, 255)); }
  // Bytes and words the grammar cares about, more likely to reach deep parser states.
  std::string interesting() {
    static const char* const kPieces[] = {
        "(",       ")",      ",",      "#",         "\n",        "\r\n",        " ",
        "-",       ".",      "e",      "0",         "-1",        "1e999",       "1e-999",
        "1.2.3",   "end",    "object", "iso",       "iso 0.5\n", "component",   "point",
        "segment", "blend",  "SUM",    "joint",     "between",   "attachedto",  "anchor",
        "skin",    "radius", "cover",  "blendable", "all",       "colour",      "r",
        "(0,0,0)", "POV",    "Blinn",  "groin#2",   "groin#0",   "Dancer/head", "x/y/z",
        "\t",      "\xff",   "\0",     "nan",       "inf",       "1e308",       "1e-308"};
    const size_t n = sizeof(kPieces) / sizeof(kPieces[0]);
    const char* piece = kPieces[index(n)];
    // "\0" must stay one NUL byte.
    return piece[0] == '\0' ? std::string(1, '\0') : std::string(piece);
  }

  std::string mutateOnce(std::string text) {
    switch (uniform(0, 7)) {
      case 0:  // delete a byte
        if (!text.empty()) text.erase(index(text.size()), 1);
        break;
      case 1:  // insert a byte (0x00-0xff)
        text.insert(index(text.size() + 1), 1, anyByte());
        break;
      case 2:  // replace a byte
        if (!text.empty()) text[index(text.size())] = anyByte();
        break;
      case 3:  // insert a piece of the language
        text.insert(index(text.size() + 1), interesting());
        break;
      case 4: {  // delete a run of bytes
        if (text.empty()) break;
        const size_t at = index(text.size());
        text.erase(at, static_cast<size_t>(uniform(1, 16)));
        break;
      }
      case 5: {  // duplicate a line
        auto lines = splitKeepingNewlines(text);
        if (lines.empty()) break;
        const size_t i = index(lines.size());
        lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(index(lines.size() + 1)),
                     lines[i]);
        text = joinLines(lines);
        break;
      }
      case 6: {  // swap two lines
        auto lines = splitKeepingNewlines(text);
        if (lines.size() < 2) break;
        std::swap(lines[index(lines.size())], lines[index(lines.size())]);
        text = joinLines(lines);
        break;
      }
      default: {  // delete a line
        auto lines = splitKeepingNewlines(text);
        if (lines.empty()) break;
        lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(index(lines.size())));
        text = joinLines(lines);
        break;
      }
    }
    return text;
  }

  std::mt19937 rng_;
};

TEST(ModelParserRobustness, RandomMutationsOfTheExamplesLoadOrFailCleanly) {
  const std::vector<std::string> examples = {
      "dancer.model", "segments.model",        "hip-legs-blend-all.model",
      "arm.model",    "collision-three.model", "two-objects-self-collision.model"};
  constexpr int kMutantsPerExample = 700;
  Mutator mutator(20240611u);
  int failures = 0;
  int loaded = 0;
  int rejected = 0;
  for (const auto& example : examples) {
    const std::string original = readExample(example);
    ASSERT_FALSE(original.empty()) << example;
    for (int i = 0; i < kMutantsPerExample && failures < 10; ++i) {
      const std::string mutant = mutator.mutate(original);
      const Outcome out = load(example, mutant);
      const std::string problem = problemWith(out, example, mutant);
      if (!problem.empty()) {
        ++failures;
        ADD_FAILURE() << example << " mutant " << i << ": " << problem << "\ninput:\n"
                      << excerptOf(mutant, 100000);
      }
      (out.kind == OutcomeKind::Loaded ? loaded : rejected)++;
    }
  }
  // The mutations are strong enough to reject most mutants but not all.
  EXPECT_GT(rejected, 0);
  EXPECT_GT(loaded, 0);
}

// ---------------------------------------------------------------------------------------
// (c) Pathological inputs.

TEST(ModelParserRobustness, EmptyFileAsksForTheIsovalue) {
  const Outcome out = load("empty.model", "");
  ASSERT_EQ(out.kind, OutcomeKind::ScriptError) << out.what;
  EXPECT_EQ(out.location.line, 1);
  EXPECT_EQ(out.location.column, 1);
  EXPECT_NE(out.what.find("expected `iso VALUE`"), std::string::npos) << out.what;
}

TEST(ModelParserRobustness, OnlyCommentsAsksForTheIsovalue) {
  const std::string text = "# a comment\n#another\n   # indented\n";
  const Outcome out = load("comments.model", text);
  ASSERT_EQ(out.kind, OutcomeKind::ScriptError) << out.what;
  EXPECT_EQ(problemWith(out, "comments.model", text), "");
  EXPECT_NE(out.what.find("expected `iso VALUE`"), std::string::npos) << out.what;
}

TEST(ModelParserRobustness, MegabyteLineOfDigitsIsRejected) {
  const std::string text = std::string(1 << 20, '7') + "\n";
  const Outcome out = load("digits.model", text);
  ASSERT_EQ(out.kind, OutcomeKind::ScriptError) << out.what.substr(0, 200);
  EXPECT_EQ(problemWith(out, "digits.model", text), "");
  EXPECT_EQ(out.location.line, 1);
  EXPECT_EQ(out.location.column, 1);
}

TEST(ModelParserRobustness, MegabyteNumberInsideAScriptIsRejected) {
  const std::string text = "iso 0." + std::string(1 << 20, '5') +
                           "\nobject A\n  component b\n    point (0,0,0) POV 1 1\nend\n";
  const Outcome out = load("long-number.model", text);
  EXPECT_EQ(problemWith(out, "long-number.model", text), "");
}

TEST(ModelParserRobustness, HundredThousandOpeningParenthesesAreRejected) {
  const std::string parens(100000, '(');
  const Outcome top = load("parens.model", parens);
  ASSERT_EQ(top.kind, OutcomeKind::ScriptError);
  EXPECT_EQ(problemWith(top, "parens.model", parens), "");

  const std::string inPoint = "iso 0.5\nobject A\n  component b\n    point " + parens + "\nend\n";
  const Outcome deep = load("parens-in-point.model", inPoint);
  ASSERT_EQ(deep.kind, OutcomeKind::ScriptError);
  EXPECT_EQ(problemWith(deep, "parens-in-point.model", inPoint), "");
  EXPECT_EQ(deep.location.line, 4);
  EXPECT_EQ(deep.location.column, 12);
}

TEST(ModelParserRobustness, FileOfFfBytesIsRejected) {
  const std::string text(4096, '\xff');
  const Outcome out = load("ff.model", text);
  ASSERT_EQ(out.kind, OutcomeKind::ScriptError);
  EXPECT_EQ(problemWith(out, "ff.model", text), "");
  EXPECT_EQ(out.location.column, 1);
  EXPECT_NE(out.what.find("0xff"), std::string::npos) << out.what.substr(0, 200);
}

TEST(ModelParserRobustness, EveryByteValueAloneAndAfterIsoLoadsOrFailsCleanly) {
  for (int b = 0; b < 256; ++b) {
    const std::string byte(1, static_cast<char>(b));
    expectLoadsOrScriptError("byte.model", byte, "byte " + std::to_string(b));
    expectLoadsOrScriptError("byte.model", "iso 0.5\n" + byte + "\n",
                             "byte " + std::to_string(b) + " after iso");
  }
}

std::string withCrlf(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '\n') out += '\r';
    out += c;
  }
  return out;
}

void expectSameScene(const Scene& a, const Scene& b) {
  EXPECT_EQ(a.iso, b.iso);
  ASSERT_EQ(a.components.size(), b.components.size());
  for (size_t i = 0; i < a.components.size(); ++i) {
    const SceneComponent& ca = a.components[i];
    const SceneComponent& cb = b.components[i];
    EXPECT_EQ(ca.name, cb.name);
    EXPECT_EQ(ca.definition, cb.definition);
    EXPECT_EQ(ca.joint, cb.joint) << ca.name;
    EXPECT_EQ(ca.colour, cb.colour) << ca.name;
    EXPECT_EQ(ca.rotation, cb.rotation) << ca.name;
    EXPECT_EQ(ca.world, cb.world) << ca.name;
    EXPECT_EQ(ca.firstPrimitive, cb.firstPrimitive) << ca.name;
    EXPECT_EQ(ca.primitiveCount, cb.primitiveCount) << ca.name;
  }
  ASSERT_EQ(a.primitives.size(), b.primitives.size());
  for (size_t i = 0; i < a.primitives.size(); ++i) {
    const Primitive& pa = a.primitives[i];
    const Primitive& pb = b.primitives[i];
    EXPECT_EQ(pa.generator, pb.generator) << i;
    EXPECT_EQ(pa.center, pb.center) << i;
    EXPECT_EQ(pa.end, pb.end) << i;
    EXPECT_EQ(pa.potential.kind(), pb.potential.kind()) << i;
    EXPECT_EQ(pa.radius(), pb.radius()) << i;
    EXPECT_EQ(pa.strength(), pb.strength()) << i;
    EXPECT_EQ(pa.potential.blobbiness(), pb.potential.blobbiness()) << i;
  }
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (size_t o = 0; o < a.objects.size(); ++o) {
    EXPECT_EQ(a.objects[o].name, b.objects[o].name);
    EXPECT_EQ(a.objects[o].anchor, b.objects[o].anchor);
    EXPECT_EQ(a.objects[o].order, b.objects[o].order);
    EXPECT_EQ(a.objects[o].parent, b.objects[o].parent);
    EXPECT_EQ(a.objects[o].edges.size(), b.objects[o].edges.size());
  }
  EXPECT_TRUE(a.blending == b.blending);
  EXPECT_EQ(a.skins.size(), b.skins.size());
}

TEST(ModelParserRobustness, CrlfDancerGivesTheSameScene) {
  const std::string lf = readExample("dancer.model");
  const Outcome a = load("dancer.model", lf);
  const Outcome b = load("dancer.model", withCrlf(lf));
  ASSERT_EQ(a.kind, OutcomeKind::Loaded) << a.what;
  ASSERT_EQ(b.kind, OutcomeKind::Loaded) << b.what;
  expectSameScene(*a.scene, *b.scene);
}

TEST(ModelParserRobustness, CrlfErrorsHaveTheSameLocationAndNoCarriageReturn) {
  const std::string lf =
      "iso 0.5\nobject A\n  component b\n    point (0,0,0) POV 2 1\n  anchor c (0,0,0)\nend\n";
  const Outcome a = load("crlf.model", lf);
  const Outcome b = load("crlf.model", withCrlf(lf));
  ASSERT_EQ(a.kind, OutcomeKind::ScriptError);
  ASSERT_EQ(b.kind, OutcomeKind::ScriptError);
  EXPECT_EQ(a.location.line, b.location.line);
  EXPECT_EQ(a.location.column, b.location.column);
  EXPECT_EQ(a.what, b.what);
  EXPECT_EQ(b.what.find('\r'), std::string::npos);

  // The same for an error at the end of the file (the location after the last token).
  const std::string unclosed = "iso 0.5\nobject A\n  component b\n    point (0,0,0) POV 2 1\n";
  const Outcome c = load("crlf.model", unclosed);
  const Outcome d = load("crlf.model", withCrlf(unclosed));
  ASSERT_EQ(c.kind, OutcomeKind::ScriptError);
  ASSERT_EQ(d.kind, OutcomeKind::ScriptError);
  EXPECT_EQ(c.what, d.what);
}

TEST(ModelParserRobustness, ManyComponentsAndJointsBuildQuickly) {
  // A chain of 1000 links and 999 joints, with `blendable all`.
  std::string text = "iso 0.5\nobject Chain\n";
  constexpr int kLinks = 1000;
  for (int i = 0; i < kLinks; ++i) {
    text += "  component l" + std::to_string(i) + "\n    point (0,0,0) POV 1 1\n";
  }
  for (int i = 0; i + 1 < kLinks; ++i) {
    text += "  component j" + std::to_string(i) + "\n    point (0,0,0) POV 0.5 1\n";
    text += "  joint j" + std::to_string(i) + " between l" + std::to_string(i) + " (1,0,0) l" +
            std::to_string(i + 1) + " (0,0,0)\n";
  }
  text += "  anchor l0 (0,0,0)\n  blendable all\nend\n";
  const Outcome out = load("chain.model", text);
  ASSERT_EQ(out.kind, OutcomeKind::Loaded) << out.what.substr(0, 300);
  EXPECT_EQ(out.scene->components.size(), static_cast<size_t>(2 * kLinks - 1));
}

// ---------------------------------------------------------------------------------------
// Known problems found while writing these tests (not fixed here; enable once fixed).

// `#0` is not an instance number, but `hip#0` silently means every instance of `hip`.
TEST(ModelParserRobustness, InstanceNumberZeroIsRejected) {
  const std::string text =
      "iso 0.5\nobject H\n  component p\n    point (0,0,0) POV 1 1\n"
      "  component l\n    point (0,0,0) POV 1 1\n  component r\n    point (0,0,0) POV 1 1\n"
      "  component hip\n    point (0,0,0) POV 1 1\n"
      "  joint hip between p (0,0,0) l (0,0,0)\n  joint hip between p (0,0,0) r (0,0,0)\n"
      "  anchor p (0,0,0)\n  blendable l hip#0\nend\n";
  const Outcome out = load("hash0.model", text);
  ASSERT_EQ(out.kind, OutcomeKind::ScriptError);
  EXPECT_EQ(out.location.line, 14);
  EXPECT_EQ(out.location.column, 15);
}

// A positive, finite radius whose square over- or underflows is rejected at the radius (it
// was once located at 0:0 in no file, at the Blinn blobbiness the parser never read).
TEST(ModelParserRobustness, RadiusOutOfRangeIsLocatedAtTheRadius) {
  for (const char* radius : {"1e200", "1e-200"}) {
    const std::string text =
        std::string("iso 0.5\nobject A\n  component b\n    point (0,0,0) POV ") + radius +
        " 1\nend\n";
    const Outcome out = load("radius.model", text);
    ASSERT_EQ(out.kind, OutcomeKind::ScriptError) << radius;
    EXPECT_EQ(problemWith(out, "radius.model", text), "") << radius;
    EXPECT_EQ(out.location.line, 4) << radius;
    EXPECT_EQ(out.location.column, 23) << radius;
  }
}

// Positions that overflow once placed in the world escape as a ModelError from
// Scene::validate, without a location.
TEST(ModelParserRobustness, WorldPositionOverflowIsAScriptError) {
  const std::string text =
      "iso 0.5\nobject A\n  component b\n    point (1e308,0,0) POV 1 1\n"
      "  anchor b (1e308,0,0)\nend\n";
  const Outcome out = load("overflow.model", text);
  EXPECT_EQ(problemWith(out, "overflow.model", text), "");
}

// The "did you mean" search is O(length x candidates): a long unknown colour name takes
// tens of seconds (1 MB: ~37 s with `clay info`) unless bounded; the timeout catches that.
TEST(ModelParserRobustness, LongUnknownColourNameIsRejectedQuickly) {
  const std::string text = "iso 0.5\nobject A colour " + std::string(100000, 'x') +
                           "\n  component b\n    point (0,0,0) POV 1 1\nend\n";
  const Outcome out = load("colour.model", text);
  EXPECT_EQ(out.kind, OutcomeKind::ScriptError);
}

}  // namespace
}  // namespace clay
