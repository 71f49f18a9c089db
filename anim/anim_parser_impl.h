// SPDX-License-Identifier: Apache-2.0
// Private to the animation parser (core/anim_parser*.cpp): the parser class shared by its
// translation units. anim_parser.cpp has the statement loop, the value readers, the motion
// elements, connect, coat and strand; anim_parser_names.cpp the name resolution and its
// suggestions; anim_parser_parameters.cpp the parameter statements.
#pragma once

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "anim/anim_script.h"
#include "anim/frame_source.h"
#include "core/scene.h"
#include "core/source.h"
#include "core/token_stream.h"

// A named namespace (not an anonymous one) because the class's members are defined in
// several files; the name keeps it apart from other parsers' helpers.
namespace clay::anim::detail {

using Words = std::vector<std::string>;

inline const Words kSectionWords = {"object", "times", "end"};
inline const Words kMovementWords = {"rotatory", "plane", "conical", "translate", "move"};
inline const Words kParameterWords = {
    "frames", "firmness", "flesh",         "network",         "connect", "adjacent", "iterate",
    "floor",  "gravity",  "damping",       "bounce",          "drag",    "timestep", "substeps",
    "settle", "mass",     "lennard_jones", "velocity_adjust", "knob",    "coat",     "strand",
    "preserve"};
inline const Words kNetworkWords = {"chain", "neighbours", "none"};
inline const Words kKnobNames = {"squash_stretch", "follow_through", "exaggeration"};

constexpr int kMaxFrame = kMaxAnimationFrame;  // anim/frame_source.h
constexpr int kMaxIterations = 100000;
constexpr int kMaxSettleFrames = 100000;
// Physical parameters beyond these are mistakes, and would overflow the integration.
constexpr double kMaxGravity = 1e6;  // world units per time unit squared, each axis
constexpr double kMaxTimeStep = 10.0;  // time units per substep

inline bool contains(const Words& words, std::string_view w) {
  return std::find(words.begin(), words.end(), w) != words.end();
}

/// True if `w` starts a statement (section, movement or parameter keyword).
bool isStatementWord(std::string_view w);

/// "`a`, `b` or `c`".
std::string keywordList(const Words& words);

/// A component's name within its object: "low_neck" for "Dancer/low_neck#2".
std::string baseName(const SceneComponent& c);

/// Parses one source text into `out`. `isOverride`: parameter statements only (`--set`).
/// Every failure throws ScriptError at the offending token.
class AnimParser {
 public:
  AnimParser(const SourceText& source, const Scene& scene, AnimScript& out, bool isOverride)
      : ts_(source), scene_(scene), out_(out), override_(isOverride) {}

  void run();

 private:
  // Value readers (anim_parser.cpp).
  [[noreturn]] void unexpected(const Token& t, const Words& candidates,
                               std::string_view expected) const;
  Token number(std::string_view what);
  void check(bool ok, const Token& t, std::string_view name, std::string_view range) const;
  // A whole number in [lo, hi]; `name` names it in range errors.
  int integer(std::string_view what, std::string_view name, int lo, int hi, Token* where = nullptr);
  double positive(std::string_view what, std::string_view name);
  double nonZero(std::string_view what, std::string_view name);
  Firmness firmness(std::string_view name);
  FrameRange frameRange(std::string_view statement);
  // Consumes one of `words` and returns its index.
  size_t choice(const Words& words, std::string_view after);
  // After a statement's optional parts the next token must start a statement, so that a
  // misspelt option is reported as one (with a suggestion).
  void endOfStatement(const Words& options, std::string_view statement) const;

  // Keyword options in any order, each at most once; `parse(i)` reads option i's values.
  // Returns which were given.
  template <class Parse>
  std::vector<bool> options(const Words& words, std::string_view statement, Parse&& parse);

  // Names (anim_parser_names.cpp).
  int findObject(std::string_view name) const;
  Words objectNames() const;
  // Names a user may write for the components of object o, for suggestions.
  Words componentCandidates(int o) const;
  // Resolves the component name at the cursor to its instances. `single`: the statement
  // needs one instance, so a joint with several must be named as `joint#k`.
  std::vector<int> components(std::string_view what, bool single);
  int component(std::string_view what) { return components(what, true).front(); }
  int primitiveIndex(int component);

  // Sections and motion elements (anim_parser.cpp).
  void objectSection();
  void times();
  // (a1, ..., an) in degrees, named by `names`.
  std::array<double, 4> angles(const std::string& statement, const Words& names);
  void movement();
  void connectStatement(const Token& kw);
  void coatStatement(const Token& kw);
  void strandStatement(const Token& kw);

  // Parameter statements (anim_parser_parameters.cpp).
  void parameter();
  void networkStatement();
  void lennardJones();
  void knobStatement();
  void preserveStatement();

  TokenStream ts_;
  const Scene& scene_;
  AnimScript& out_;
  bool override_ = false;
  int object_ = -1;         // The current `object` section's object, -1 before any.
  bool inElement_ = false;  // Movements go to out_.elements.back().
};

template <class Parse>
std::vector<bool> AnimParser::options(const Words& words, std::string_view statement,
                                      Parse&& parse) {
  std::vector<bool> seen(words.size(), false);
  while (ts_.peek().kind == TokenKind::Word) {
    const auto it = std::find(words.begin(), words.end(), ts_.peek().text);
    if (it == words.end()) break;
    const auto i = static_cast<size_t>(it - words.begin());
    const Token opt = ts_.take();
    if (seen[i]) {
      ts_.fail(opt, fmt::format("`{}` is given twice in this `{}` statement", opt.text, statement));
    }
    seen[i] = true;
    parse(i);
  }
  endOfStatement(words, statement);
  return seen;
}

}  // namespace clay::anim::detail
