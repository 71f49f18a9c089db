// SPDX-License-Identifier: Apache-2.0
// The parameter statements of the animation language (docs/animation-language.md):
// coherence, physical flesh and knobs. The last setting of each wins.
#include <fmt/format.h>

#include <optional>
#include <string>

#include "anim/anim_parser_impl.h"
#include "core/suggest.h"

namespace clay::anim::detail {
namespace {

// The same names as anim/knobs.h, kept here so the parser does not depend on the module
// that applies the knobs. Knob's enumerators are in this order.
std::optional<Knob> knobFromName(std::string_view name) {
  for (size_t i = 0; i < kKnobNames.size(); ++i) {
    if (kKnobNames[i] == name) return static_cast<Knob>(i);
  }
  return std::nullopt;
}

template <class T>
void setFor(std::vector<std::pair<int, T>>& list, int component, const T& value) {
  for (auto& entry : list) {
    if (entry.first == component) {
      entry.second = value;
      return;
    }
  }
  list.emplace_back(component, value);
}

}  // namespace

void AnimParser::parameter() {
  const Token kw = ts_.take();
  const std::string& w = kw.text;
  AnimParameters& p = out_.parameters;
  PhysicsParameters& ph = p.physics;
  if (w == "frames") {
    p.frames = frameRange("frames");
  } else if (w == "firmness") {
    if (ts_.peek().kind == TokenKind::Number) {
      p.firmness = firmness("firmness");
    } else {
      const auto cs = components("a component name or f_min after `firmness`", false);
      const Firmness f = firmness("firmness");
      for (int c : cs) setFor(p.componentFirmness, c, f);
    }
  } else if (w == "flesh") {
    const size_t what = choice({"firmness", "motion"}, "after `flesh`");
    if (what == 0) {
      p.fleshFirmness = firmness("flesh firmness");
    } else {
      p.fleshMotion = choice({"geometric", "physical"}, "after `flesh motion`") == 0
                          ? FleshMotion::Geometric
                          : FleshMotion::Physical;
    }
  } else if (w == "network") {
    networkStatement();
  } else if (w == "connect") {
    connectStatement(kw);
  } else if (w == "adjacent") {
    p.connectAdjacent = choice({"on", "off"}, "after `adjacent`") == 0;
  } else if (w == "iterate") {
    p.iterations = integer("the number of coherence sweeps after `iterate`", "the number of sweeps",
                           0, kMaxIterations);
  } else if (w == "floor") {
    if (ts_.peek().kind == TokenKind::Word) {
      if (ts_.peek().text != "off") {
        unexpected(ts_.peek(), {"off"}, "expected the floor's normal (x,y,z) or `off`");
      }
      ts_.take();
      p.floor.reset();
      return;
    }
    SourceLocation at;
    Vec3 n = ts_.expectVector("the floor's normal", &at);
    const double scale = n.cwiseAbs().maxCoeff();  // so that huge normals do not overflow
    if (!(scale > 0.0)) ts_.fail(at, "the floor's normal must not be zero");
    n = (n / scale).normalized();
    const Token offset = number("the floor's offset along its normal");
    p.floor = FloorPlane{n, offset.number};
  } else if (w == "gravity") {
    SourceLocation at;
    ph.gravity = ts_.expectVector("the gravity acceleration", &at);
    if (!(ph.gravity.cwiseAbs().maxCoeff() <= kMaxGravity)) {
      ts_.fail(at, fmt::format("the gravity acceleration must be at most {:g} world units per "
                               "time unit squared along each axis",
                               kMaxGravity));
    }
  } else if (w == "damping") {
    std::vector<double> values;
    do {
      const Token d = number("a damping factor D");
      // Negative values are allowed: alternated with a positive one they give the
      // "suspended" hair of Fig 4.19d (D = -0.1 and 0.5).
      check(d.number >= -1.0 && d.number <= 1.0, d, "the damping factor", "in [-1, 1]");
      values.push_back(d.number);
    } while (ts_.peek().kind == TokenKind::Number);
    ph.damping = values;
  } else if (w == "drag") {
    const Token k = number("the viscous drag per time unit after `drag`");
    check(k.number >= 0.0, k, "drag", "at least 0");
    ph.drag = k.number;
  } else if (w == "bounce") {
    ph.radialBounce = choice({"full", "radial"}, "after `bounce`") == 1;
  } else if (w == "timestep") {
    const Token t = number("the time step after `timestep`");
    check(t.number > 0.0, t, "the time step", "positive");
    check(t.number <= kMaxTimeStep, t, "the time step",
          fmt::format("at most {:g} time units", kMaxTimeStep));
    ph.timeStep = t.number;
  } else if (w == "substeps") {
    ph.substeps = integer("the number of substeps per frame", "substeps", 1, 1000);
  } else if (w == "settle") {
    p.settleFrames = integer("the number of frames to settle the flesh before frame 0",
                             "the number of settling frames", 0, kMaxSettleFrames);
  } else if (w == "mass") {
    ph.massScale = positive("the mass scale after `mass`", "the mass scale");
  } else if (w == "lennard_jones") {
    lennardJones();
  } else if (w == "velocity_adjust") {
    const Token c = number("the velocity adjustment factor c");
    check(c.number >= 0.0, c, "the velocity adjustment factor", "at least 0");
    ph.velocityAdjust = c.number;
  } else if (w == "knob") {
    knobStatement();
  } else if (w == "preserve") {
    preserveStatement();
  } else if (w == "coat") {
    coatStatement(kw);
  } else {
    strandStatement(kw);
  }
}

void AnimParser::networkStatement() {
  AnimParameters& p = out_.parameters;
  const Token& t = ts_.peek();
  const Token& next = ts_.peek(1);
  const bool nextIsWord = next.kind == TokenKind::Word;
  // `network COMPONENT KIND` unless the word is a kind and no kind follows; a misspelt kind
  // followed by the next statement is reported as a kind.
  const bool perComponent =
      t.kind == TokenKind::Word &&
      ((nextIsWord && contains(kNetworkWords, next.text)) ||
       (!contains(kNetworkWords, t.text) && nextIsWord && !isStatementWord(next.text)));
  if (!perComponent) {
    p.network = static_cast<NetworkKind>(choice(kNetworkWords, "after `network`"));
    return;
  }
  const auto cs = components("a component name after `network`", false);
  const auto kind = static_cast<NetworkKind>(choice(kNetworkWords, "after the component"));
  for (int c : cs) setFor(p.componentNetwork, c, kind);
}

void AnimParser::lennardJones() {
  static const Words kOptions = {"b1", "n", "m", "cutoff"};
  PhysicsParameters& ph = out_.parameters.physics;
  const Token& first = ts_.peek();
  if (first.kind != TokenKind::Word || !contains(kOptions, first.text)) {
    unexpected(first, kOptions,
               fmt::format("expected {} after `lennard_jones`", keywordList(kOptions)));
  }
  std::optional<Token> exponentAt;
  options(kOptions, "lennard_jones", [&](size_t i) {
    Token t;
    switch (i) {
      case 0:
        t = number("b1, the strength of the forces");
        check(t.number >= 0.0, t, "b1", "at least 0");
        ph.ljB1 = t.number;
        break;
      case 1:
        ph.ljN = integer("the repulsion exponent n", "n", 2, 64, &t);
        exponentAt = t;
        break;
      case 2:
        ph.ljM = integer("the attraction exponent m", "m", 1, 63, &t);
        exponentAt = t;
        break;
      default:
        t = number("the cut-off, in equilibrium distances r_ij");
        check(t.number > 1.0, t, "the cut-off", "greater than 1");
        ph.ljCutoff = t.number;
        break;
    }
  });
  if (ph.ljN <= ph.ljM && exponentAt) {
    ts_.fail(*exponentAt,
             fmt::format("n must be greater than m, found n = {} and m = {}", ph.ljN, ph.ljM));
  }
}

// `preserve volume [TOLERANCE] [spacing H]` or `preserve volume off`.
void AnimParser::preserveStatement() {
  static const Words kWhat = {"volume"};
  choice(kWhat, "after `preserve`");
  AnimParameters& p = out_.parameters;
  if (ts_.peek().kind == TokenKind::Word && ts_.peek().text == "off") {
    ts_.take();
    p.preserveVolume.reset();
    return;
  }
  VolumePreservation v;
  if (ts_.peek().kind == TokenKind::Number) {
    const Token t = number("the volume tolerance, a fraction of the rest volume");
    check(t.number > 0.0 && t.number < 0.5, t, "the volume tolerance",
          "greater than 0 and less than 0.5 (0.01 is 1%)");
    v.tolerance = t.number;
  }
  options({"spacing"}, "preserve volume", [&](size_t) {
    v.spacing = positive("the lattice spacing of the volume estimate", "the spacing");
  });
  p.preserveVolume = v;
}

void AnimParser::knobStatement() {
  const Token& t = ts_.peek();
  if (t.kind != TokenKind::Word) {
    ts_.fail(t, fmt::format("expected a knob name ({}) after `knob`, found {}",
                            keywordList(kKnobNames), describe(t)));
  }
  const Token name = ts_.take();
  const auto knob = knobFromName(name.text);
  if (!knob) {
    std::string hint = didYouMean(name.text, kKnobNames);
    if (hint.empty()) hint = fmt::format(" (the knobs are {})", keywordList(kKnobNames));
    ts_.fail(name, fmt::format("unknown knob '{}'{}", abbreviate(name.text), hint));
  }
  const Token k = number(fmt::format("the value of the {} knob", name.text));
  check(k.number >= -1.0 && k.number <= 1.0, k, fmt::format("the {} knob", name.text),
        "in [-1, 1]");
  out_.parameters.knobs[static_cast<size_t>(*knob)] = k.number;
}

}  // namespace clay::anim::detail
