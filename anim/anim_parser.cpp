// SPDX-License-Identifier: Apache-2.0
// The animation parser's statement loop, value readers, motion elements and the flesh and
// connection statements; names are resolved in anim_parser_names.cpp and the parameter
// statements read in anim_parser_parameters.cpp.
#include "anim/anim_parser.h"

#include <fmt/format.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <optional>

#include "anim/anim_parser_impl.h"
#include "core/error.h"
#include "core/suggest.h"
#include "core/token_stream.h"

namespace clay::anim {
namespace detail {

bool isStatementWord(std::string_view w) {
  return contains(kSectionWords, w) || contains(kMovementWords, w) || contains(kParameterWords, w);
}

std::string keywordList(const Words& words) {
  std::string out;
  for (size_t i = 0; i < words.size(); ++i) {
    if (i > 0) out += i + 1 == words.size() ? " or " : ", ";
    out += "`" + words[i] + "`";
  }
  return out;
}

void AnimParser::run() {
  while (!ts_.atEnd()) {
    const Token& t = ts_.peek();
    const std::string word = t.kind == TokenKind::Word ? t.text : std::string();
    if (override_ && (contains(kSectionWords, word) || contains(kMovementWords, word))) {
      ts_.fail(t, fmt::format("`{}` is not allowed in an override, which takes parameter "
                              "statements only",
                              word));
    }
    if (word == "end") {
      ts_.take();
      if (!ts_.atEnd()) {
        ts_.fail(ts_.peek(), fmt::format("expected the end of the file after `end`, found {}",
                                         describe(ts_.peek())));
      }
      return;
    }
    if (word == "object") {
      objectSection();
    } else if (word == "times") {
      times();
    } else if (contains(kMovementWords, word)) {
      movement();
    } else if (contains(kParameterWords, word)) {
      parameter();
    } else {
      Words candidates = kParameterWords;
      if (!override_) {
        candidates.insert(candidates.begin(), kMovementWords.begin(), kMovementWords.end());
        candidates.insert(candidates.begin(), kSectionWords.begin(), kSectionWords.end());
      }
      unexpected(t, candidates, "expected a statement keyword");
    }
  }
}

void AnimParser::unexpected(const Token& t, const Words& candidates,
                            std::string_view expected) const {
  const std::string hint = t.kind == TokenKind::Word ? didYouMean(t.text, candidates) : "";
  ts_.fail(t, fmt::format("{}, found {}{}", expected, describe(t), hint));
}

Token AnimParser::number(std::string_view what) {
  if (ts_.peek().kind != TokenKind::Number) {
    ts_.fail(ts_.peek(),
             fmt::format("expected {} (a number), found {}", what, describe(ts_.peek())));
  }
  return ts_.take();
}

void AnimParser::check(bool ok, const Token& t, std::string_view name,
                       std::string_view range) const {
  if (!ok) ts_.fail(t, fmt::format("{} must be {}, found {}", name, range, t.text));
}

int AnimParser::integer(std::string_view what, std::string_view name, int lo, int hi,
                        Token* where) {
  Token t = number(what);
  if (where) *where = t;
  if (t.number != std::floor(t.number)) {
    ts_.fail(t, fmt::format("{} must be a whole number, found {}", name, t.text));
  }
  check(t.number >= lo && t.number <= hi, t, name,
        hi == INT_MAX ? fmt::format("at least {}", lo) : fmt::format("in [{}, {}]", lo, hi));
  return static_cast<int>(t.number);
}

double AnimParser::positive(std::string_view what, std::string_view name) {
  const Token t = number(what);
  check(t.number > 0.0, t, name, "positive");
  return t.number;
}

double AnimParser::nonZero(std::string_view what, std::string_view name) {
  const Token t = number(what);
  if (t.number == 0.0) ts_.fail(t, fmt::format("{} must not be 0", name));
  return t.number;
}

Firmness AnimParser::firmness(std::string_view name) {
  const Token lo = number(fmt::format("f_min of the {} (squash)", name));
  check(lo.number >= 0.0 && lo.number <= 1.0, lo, name, "in [0, 1]");
  const Token hi = number(fmt::format("f_max of the {} (stretch)", name));
  check(hi.number >= 0.0 && hi.number <= 1.0, hi, name, "in [0, 1]");
  return {lo.number, hi.number};
}

FrameRange AnimParser::frameRange(std::string_view statement) {
  FrameRange r;
  r.first =
      integer(fmt::format("the first frame after `{}`", statement), "a frame number", 0, kMaxFrame);
  Token at;
  r.last = integer("the last frame", "a frame number", 0, kMaxFrame, &at);
  if (r.last < r.first) {
    ts_.fail(at, fmt::format("the last frame {} is before the first frame {}", r.last, r.first));
  }
  return r;
}

size_t AnimParser::choice(const Words& words, std::string_view after) {
  const Token& t = ts_.peek();
  for (size_t i = 0; i < words.size(); ++i) {
    if (t.kind == TokenKind::Word && t.text == words[i]) {
      ts_.take();
      return i;
    }
  }
  unexpected(t, words, fmt::format("expected {} {}", keywordList(words), after));
}

void AnimParser::endOfStatement(const Words& options, std::string_view statement) const {
  const Token& t = ts_.peek();
  if (t.kind == TokenKind::EndOfFile || (t.kind == TokenKind::Word && isStatementWord(t.text)))
    return;
  unexpected(t, options,
             fmt::format("expected an option of `{}` ({}) or the next statement", statement,
                         keywordList(options)));
}

void AnimParser::objectSection() {
  ts_.take();
  const Token& t = ts_.peek();
  if (t.kind != TokenKind::Word) {
    ts_.fail(t, fmt::format("expected an object name after `object`, found {}", describe(t)));
  }
  const Token name = ts_.take();
  object_ = findObject(name.text);
  if (object_ < 0) {
    ts_.fail(name, fmt::format("unknown object '{}'{}", abbreviate(name.text),
                               didYouMean(name.text, objectNames())));
  }
  inElement_ = false;
}

void AnimParser::times() {
  const Token kw = ts_.take();
  if (object_ < 0) {
    ts_.fail(kw,
             "expected `object NAME` before `times`: motion elements belong to an "
             "object's section");
  }
  MotionElement e;
  e.location = kw.location;
  const FrameRange r = frameRange("times");
  e.first = r.first;
  e.last = r.last;
  out_.elements.push_back(std::move(e));
  inElement_ = true;
}

std::array<double, 4> AnimParser::angles(const std::string& statement, const Words& names) {
  std::string shape = "(";
  for (size_t i = 0; i < names.size(); ++i) shape += (i > 0 ? ", " : "") + names[i];
  shape += ")";
  const std::string context = fmt::format("in the angles of `{}` {}", statement, shape);
  if (ts_.peek().kind != TokenKind::LParen) {
    ts_.fail(ts_.peek(), fmt::format("expected the angles of `{}` as {} in degrees, found {}",
                                     statement, shape, describe(ts_.peek())));
  }
  ts_.take();
  std::array<double, 4> a{0.0, 0.0, 0.0, 0.0};
  for (size_t i = 0; i < names.size(); ++i) {
    if (ts_.peek().kind != TokenKind::Number) {
      ts_.fail(ts_.peek(),
               fmt::format("expected {} {}, found {}", names[i], context, describe(ts_.peek())));
    }
    a[i] = ts_.take().number;
    const bool last = i + 1 == names.size();
    if (ts_.peek().kind != (last ? TokenKind::RParen : TokenKind::Comma)) {
      ts_.fail(ts_.peek(), fmt::format("expected {} {}, found {}", last ? "')'" : "','", context,
                                       describe(ts_.peek())));
    }
    ts_.take();
  }
  return a;
}

void AnimParser::movement() {
  const Token kw = ts_.take();
  if (!inElement_) {
    ts_.fail(kw, fmt::format("`{}` outside a motion element: start one with `times FIRST LAST`",
                             kw.text));
  }
  MotionElement& e = out_.elements.back();
  const int c = component(fmt::format("a component name after `{}`", kw.text));
  if (kw.text == "move") {
    PrimitiveMove m;
    m.component = c;
    m.index = primitiveIndex(c);
    m.perFrame = ts_.expectVector("the translation per frame");
    m.location = kw.location;
    e.moves.push_back(m);
    return;
  }
  Movement m;
  m.component = c;
  m.location = kw.location;
  if (kw.text == "translate") {
    m.kind = MovementKind::Translate;
    m.translation = ts_.expectVector("the translation");
  } else if (kw.text == "rotatory") {
    m.kind = MovementKind::Rotatory;
    m.angles = angles(kw.text, {"alpha"});
  } else if (kw.text == "plane") {
    m.kind = MovementKind::Plane;
    m.angles = angles(kw.text, {"alpha", "beta"});
  } else {
    m.kind = MovementKind::Conical;
    m.angles = angles(kw.text, {"alpha", "beta", "gamma", "delta"});
  }
  e.movements.push_back(m);
}

void AnimParser::connectStatement(const Token& kw) {
  ConnectDef d;
  d.location = kw.location;
  d.a = component("the first component's name after `connect`");
  d.aIndex = primitiveIndex(d.a);
  d.b = component("the second component's name in `connect`");
  const Token at = ts_.peek();
  d.bIndex = primitiveIndex(d.b);
  if (d.a == d.b && d.aIndex == d.bIndex) {
    ts_.fail(at, "a primitive cannot be connected to itself");
  }
  options({"firmness"}, "connect", [&](size_t) { d.firmness = firmness("firmness"); });
  // Naming the same pair again (either way round) replaces it: the last setting wins.
  for (auto& c : out_.connections) {
    const bool same = (c.a == d.a && c.aIndex == d.aIndex && c.b == d.b && c.bIndex == d.bIndex) ||
                      (c.a == d.b && c.aIndex == d.bIndex && c.b == d.a && c.bIndex == d.aIndex);
    if (same) {
      c = d;
      return;
    }
  }
  out_.connections.push_back(d);
}

void AnimParser::coatStatement(const Token& kw) {
  CoatDef d;
  d.location = kw.location;
  const auto cs = components("a component name after `coat`", false);
  options({"radius", "strength", "steps"}, "coat", [&](size_t i) {
    if (i == 0) {
      d.radius = positive("the flesh primitives' radius of influence", "the coat's radius");
    } else if (i == 1) {
      d.strength = nonZero("the flesh primitives' strength", "the coat's strength");
    } else {
      for (double* step : {&d.dPhi, &d.dPsi}) {
        const Token t = number(step == &d.dPhi ? "the sampling step dphi in degrees"
                                               : "the sampling step dpsi in degrees");
        // Below a degree a coat would take millions of samples per primitive.
        check(t.number >= 1.0 && t.number <= 180.0, t, "a sampling step", "in [1, 180]");
        *step = t.number;
      }
    }
  });
  for (int c : cs) {
    d.component = c;
    auto same = std::find_if(out_.coats.begin(), out_.coats.end(),
                             [&](const CoatDef& o) { return o.component == c; });
    if (same != out_.coats.end()) {
      *same = d;
    } else {
      out_.coats.push_back(d);
    }
  }
}

void AnimParser::strandStatement(const Token& kw) {
  static const Words kOptions = {"at", "direction", "count", "radius", "strength", "tip"};
  StrandDef d;
  d.location = kw.location;
  d.component = component("a component name after `strand`");
  d.index = primitiveIndex(d.component);
  const auto seen = options(kOptions, "strand", [&](size_t i) {
    switch (i) {
      case 0:
        d.attachment = ts_.expectVector("the strand's attachment point");
        break;
      case 1: {
        SourceLocation at;
        d.direction = ts_.expectVector("the strand's direction", &at);
        if (d.direction == Vec3::Zero()) ts_.fail(at, "the strand's direction must not be zero");
        break;
      }
      case 2:
        d.count = integer("the number of primitives in the strand", "the strand's count", 1, 1000);
        break;
      case 3:
        d.radius = positive("the strand primitives' radius of influence", "the strand's radius");
        break;
      case 4:
        d.strength = nonZero("the strand primitives' strength", "the strand's strength");
        break;
      default:
        d.tipRadius = positive("the tip's radius of influence", "the tip's radius");
        d.tipStrength = nonZero("the tip's strength", "the tip's strength");
        break;
    }
  });
  static const char* const kRequired[] = {"at (x,y,z)", "direction (x,y,z)", "count N"};
  for (size_t i = 0; i < 3; ++i) {
    if (!seen[i]) {
      ts_.fail(ts_.peek(),
               fmt::format("expected `{}` to complete the `strand` on '{}', found {}", kRequired[i],
                           scene_.components[d.component].name,
                           describe(ts_.peek())));
    }
  }
  out_.strands.push_back(d);
}

}  // namespace detail

AnimScript parseAnimation(const SourceText& source, const Scene& model,
                          const std::vector<SourceText>& overrides) {
  AnimScript script;
  script.file = source.name();
  detail::AnimParser(source, model, script, false).run();
  for (const SourceText& o : overrides)
    detail::AnimParser(o, model, script, true).run();
  return script;
}

AnimScript loadAnimation(const std::string& path, const Scene& model,
                         const std::vector<SourceText>& overrides) {
  return parseAnimation(SourceText::fromFile(path), model, overrides);
}

}  // namespace clay::anim
