// SPDX-License-Identifier: Apache-2.0
#include "core/model_parser.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/suggest.h"
#include "core/token_stream.h"

namespace clay {
namespace {

const std::vector<std::string> kTopKeywords = {"iso", "contact", "object"};
const std::vector<std::string> kObjectKeywords = {"component", "joint",     "anchor",
                                                  "skin",      "blendable", "end"};
const std::vector<std::string> kComponentKeywords = {
    "point", "segment", "blend", "component", "joint", "anchor", "skin", "blendable", "end"};
const std::vector<std::string> kPotentialWords = {"POV",       "POVfunction", "Wyvill", "soft",
                                                  "Nishimura", "metaball",    "Blinn"};

std::optional<PotentialKind> potentialKeyword(std::string_view w) {
  auto eq = [&](std::string_view k) { return equalsIgnoreCase(w, k); };
  if (eq("POV") || eq("POVfunction")) return PotentialKind::Pov;
  if (eq("Wyvill") || eq("soft")) return PotentialKind::Wyvill;
  if (eq("Nishimura") || eq("metaball")) return PotentialKind::Nishimura;
  if (eq("Blinn")) return PotentialKind::Blinn;
  return std::nullopt;
}

std::string keywordList(const std::vector<std::string>& words) {
  std::string out;
  for (size_t i = 0; i < words.size(); ++i) {
    if (i > 0) out += i + 1 == words.size() ? " or " : ", ";
    out += "`" + words[i] + "`";
  }
  return out;
}

// Words that start statements: never names, so a forgotten argument is reported at the
// next statement instead of swallowing it.
const std::vector<std::string> kReserved = {"iso",    "object",  "component", "joint",
                                            "anchor", "skin",    "blendable", "end",
                                            "point",  "segment", "blend",     "contact"};

class ModelParser {
 public:
  explicit ModelParser(const SourceText& source) : ts_(source) { ts_.setReservedWords(kReserved); }

  ModelDef run() {
    ModelDef model;
    model.file = ts_.source().name();
    bool haveIso = false;
    while (!ts_.atEnd()) {
      const Token& t = ts_.peek();
      if (ts_.atWord("iso")) {
        Token kw = ts_.take();
        if (haveIso) {
          ts_.fail(kw,
                   fmt::format("the isovalue is already set at line {}", model.isoLocation.line));
        }
        SourceLocation where;
        model.iso = ts_.expectNumber("the isovalue after `iso`", &where);
        if (!(model.iso > 0.0)) {
          ts_.fail(where, fmt::format("the isovalue must be positive, got {}", model.iso));
        }
        model.isoLocation = kw.location;
        haveIso = true;
      } else if (ts_.atWord("contact")) {
        contact(model);
      } else if (ts_.atWord("object")) {
        if (!haveIso) {
          ts_.fail(t, "expected `iso VALUE` (the scene's isovalue) before the first object");
        }
        model.objects.push_back(object());
      } else {
        unexpected(t, kTopKeywords, "at the top level");
      }
    }
    if (!haveIso) ts_.fail(ts_.peek(), "expected `iso VALUE` (the scene's isovalue)");
    if (model.objects.empty()) ts_.fail(ts_.peek(), "expected at least one `object`");
    return model;
  }

 private:
  [[noreturn]] void unexpected(const Token& t, const std::vector<std::string>& expected,
                               std::string_view where) {
    std::string hint;
    if (t.kind == TokenKind::Word) hint = didYouMean(t.text, expected);
    ts_.fail(t, fmt::format("expected {} {}, found {}{}", keywordList(expected), where, describe(t),
                            hint));
  }

  // `contact sum|max [smooth R]` or `contact overlap`, once, at the top level
  // (core/contact.h).
  void contact(ModelDef& model) {
    Token kw = ts_.take();
    if (model.contactLocation) {
      ts_.fail(kw, fmt::format("the contact rule is already set at line {}",
                               model.contactLocation->line));
    }
    const Token& how = ts_.peek();
    if (ts_.acceptWord("sum")) {
      model.contact.rule = ContactRule::Sum;
    } else if (ts_.acceptWord("max")) {
      model.contact.rule = ContactRule::Max;
    } else if (ts_.acceptWord("overlap")) {
      model.contact.rule = ContactRule::Overlap;
    } else {
      std::string hint;
      if (how.kind == TokenKind::Word) hint = didYouMean(how.text, {"sum", "max", "overlap"});
      ts_.fail(how, fmt::format("expected `sum` (the thesis's collision term), `max` (the "
                                "largest unblendable field only) or `overlap` (no contact "
                                "surface) after `contact`, found {}{}",
                                describe(how), hint));
    }
    if (model.contact.rule == ContactRule::Overlap && ts_.atWord("smooth")) {
      ts_.fail(ts_.peek(), "`contact overlap` has no contact surface whose rims `smooth` "
                           "could blend");
    }
    if (ts_.acceptWord("smooth")) {
      SourceLocation where;
      const double r = ts_.expectNumber("the range R of the rim blend after `smooth`", &where);
      if (!(r > 0.0) || !std::isfinite(r)) {
        ts_.fail(where, fmt::format("the range of the rim blend must be positive, got {}", r));
      }
      model.contact.smooth = r;
    }
    model.contactLocation = kw.location;
  }

  std::optional<Colour> colour() {
    if (!ts_.acceptWord("colour") && !ts_.acceptWord("color")) return std::nullopt;
    const Token& t = ts_.peek();
    if (t.kind == TokenKind::LParen) {
      SourceLocation where;
      Vec3 rgb = ts_.expectVector("the colour", &where, "rgb");
      if ((rgb.array() < 0.0).any() || (rgb.array() > 1.0).any()) {
        ts_.fail(where, "colour components must lie in [0, 1]");
      }
      return Colour{rgb.x(), rgb.y(), rgb.z()};
    }
    NameRef name = ts_.expectName("a colour name (POV-Ray's, e.g. Grey) or (r,g,b)");
    if (auto c = povColour(name.name)) return c;
    ts_.fail(name.location, fmt::format("unknown colour '{}'{}", abbreviate(name.name),
                                        didYouMean(name.name, povColourNames())));
  }

  // Names that are defined may not contain '#' or '/': those mark instances and objects
  // when names are referred to.
  NameRef definitionName(std::string_view what) {
    NameRef name = ts_.expectName(what);
    const auto bad = name.name.find_first_of("#/");
    if (bad != std::string::npos) {
      SourceLocation at = name.location;
      at.column += static_cast<int>(bad);
      ts_.fail(at, fmt::format("'{}' may not contain '{}', which marks {} in references",
                               abbreviate(name.name), name.name[bad],
                               name.name[bad] == '#' ? "instances (joint#2)"
                                                     : "objects (Object/component)"));
    }
    return name;
  }

  ObjectDef object() {
    Token kw = ts_.take();
    ObjectDef obj;
    obj.location = kw.location;
    lastBlendSum_.reset();
    NameRef name = definitionName("an object name after `object`");
    obj.name = name.name;
    obj.colour = colour();
    while (true) {
      const Token& t = ts_.peek();
      if (t.kind == TokenKind::EndOfFile) {
        ts_.fail(t, fmt::format("expected `end` to close object '{}' (opened at line {})", obj.name,
                                obj.location.line));
      }
      if (ts_.atWord("end")) {
        Token end = ts_.take();
        if (obj.components.empty()) {
          ts_.fail(end, fmt::format("object '{}' has no components: add `component NAME` with "
                                    "its primitives before `end`",
                                    obj.name));
        }
        break;
      }
      if (ts_.atWord("component")) {
        obj.components.push_back(component(obj));
      } else if (ts_.atWord("joint")) {
        joint(obj);
      } else if (ts_.atWord("anchor")) {
        anchor(obj);
      } else if (ts_.atWord("skin")) {
        obj.skins.push_back(skin());
      } else if (ts_.atWord("blendable")) {
        blendable(obj);
      } else if (ts_.atWord("point") || ts_.atWord("segment") || ts_.atWord("blend")) {
        if (lastBlendSum_ && !obj.components.empty()) {
          ts_.fail(t, fmt::format("`{}` after the `blend SUM` (line {}) that closed component "
                                  "'{}': move it before that line",
                                  t.text, lastBlendSum_->line, obj.components.back().name));
        }
        ts_.fail(t, fmt::format("`{}` outside a component: primitives and `blend SUM` follow a "
                                "`component NAME` line",
                                t.text));
      } else {
        // Right after the header, `colour` is also possible: offer it for typos.
        std::vector<std::string> expected = kObjectKeywords;
        if (obj.components.empty() && !obj.colour) expected.push_back("colour");
        unexpected(t, expected, fmt::format("in object '{}'", obj.name));
      }
    }
    return obj;
  }

  ComponentDef component(const ObjectDef& obj) {
    ts_.take();
    ComponentDef c;
    lastBlendSum_.reset();
    NameRef name = definitionName("a component name after `component`");
    c.name = name.name;
    c.location = name.location;
    if (ts_.acceptWord("r") || ts_.acceptWord("rotation")) {
      c.rotation = ts_.expectVector("the rotation angles in degrees");
    }
    c.colour = colour();
    while (true) {
      if (ts_.atWord("point") || ts_.atWord("segment")) {
        primitive(obj, c);
      } else if (ts_.atWord("blend")) {
        ts_.take();
        const Token& how = ts_.peek();
        if (how.kind != TokenKind::Word || how.text != "SUM") {
          ts_.fail(how, fmt::format("expected `SUM` after `blend` (components blend their "
                                    "primitives by summation), found {}",
                                    describe(how)));
        }
        lastBlendSum_ = ts_.take().location;
        break;
      } else if ((ts_.peek().kind == TokenKind::Word && !isObjectKeyword(ts_.peek().text)) ||
                 (ts_.peek().kind != TokenKind::Word && !ts_.atEnd())) {
        // Before the first primitive the header's optional parts are possible too.
        std::vector<std::string> expected = kComponentKeywords;
        if (c.primitives.empty()) {
          if (!c.colour) expected.push_back("colour");
          if (c.rotation == Vec3::Zero()) expected.push_back("rotation");
        }
        unexpected(ts_.peek(), expected, fmt::format("in component '{}'", c.name));
      } else {
        break;  // The next object-level line (or end of file) closes the component.
      }
    }
    if (c.primitives.empty()) {
      ts_.fail(c.location, fmt::format("component '{}' has no primitives: add a `point` or "
                                       "`segment` line",
                                       c.name));
    }
    return c;
  }

  static bool isObjectKeyword(const std::string& w) {
    return std::find(kObjectKeywords.begin(), kObjectKeywords.end(), w) != kObjectKeywords.end();
  }

  void primitive(const ObjectDef& obj, ComponentDef& c) {
    Token kw = ts_.take();
    const bool isSegment = kw.text == "segment";
    Vec3 a = ts_.expectVector(isSegment ? "the segment's first end" : "the point's position");
    Vec3 b = a;
    if (isSegment) {
      SourceLocation where;
      b = ts_.expectVector("the segment's second end", &where);
      if (a == b) ts_.fail(where, "the segment's ends coincide: use `point` instead");
    }
    const Token& pt = ts_.peek();
    std::optional<PotentialKind> kind;
    if (pt.kind == TokenKind::Word) kind = potentialKeyword(pt.text);
    if (!kind) {
      std::string hint;
      if (pt.kind == TokenKind::Word) hint = didYouMean(pt.text, kPotentialWords);
      ts_.fail(pt, fmt::format("expected a potential ({}) after the {}, found {}{}",
                               keywordList(kPotentialWords), isSegment ? "segment" : "point",
                               describe(pt), hint));
    }
    ts_.take();
    SourceLocation radiusAt, strengthAt, blobAt;
    const double radius = ts_.expectNumber("the radius of influence R", &radiusAt);
    const double strength = ts_.expectNumber("the strength s", &strengthAt);
    double blob = kDefaultBlinnBlobbiness;
    if (*kind == PotentialKind::Blinn && ts_.peek().kind == TokenKind::Number) {
      blob = ts_.expectNumber("the Blinn blobbiness", &blobAt);
    }
    const Potential pot(*kind, radius, strength, blob);
    if (auto problem = pot.problem()) {
      using P = PotentialProblem::Parameter;
      const SourceLocation& at = problem->parameter == P::Radius     ? radiusAt
                                 : problem->parameter == P::Strength ? strengthAt
                                                                     : blobAt;
      ts_.fail(at, fmt::format("primitive {} of component '{}/{}': {}", c.primitives.size() + 1,
                               obj.name, c.name, problem->message));
    }
    c.primitives.push_back(isSegment ? Primitive::segment(a, b, pot) : Primitive::point(a, pot));
    c.primitiveLocations.push_back(kw.location);
  }

  void joint(ObjectDef& obj) {
    Token kw = ts_.take();
    NameRef j = ts_.expectName("a joint name after `joint`");
    if (ts_.acceptWord("between")) {
      ArticulationDef a;
      a.location = kw.location;
      a.joint = j;
      a.linkA = ts_.expectName("the first link's name after `between`");
      a.tA = ts_.expectVector(fmt::format("the position of '{}' in '{}'", j.name, a.linkA.name));
      a.linkB = ts_.expectName("the second link's name");
      a.tB = ts_.expectVector(fmt::format("the position of '{}' in '{}'", j.name, a.linkB.name));
      obj.articulations.push_back(a);
    } else if (ts_.acceptWord("attachedto")) {
      AttachmentDef a;
      a.location = kw.location;
      a.joint = j;
      a.link = ts_.expectName("a link's name after `attachedto`");
      a.t = ts_.expectVector(fmt::format("the position of '{}' in '{}'", j.name, a.link.name));
      obj.attachments.push_back(a);
    } else {
      obj.singleJoints.push_back(j);
    }
  }

  void anchor(ObjectDef& obj) {
    Token kw = ts_.take();
    if (obj.anchor) {
      ts_.fail(kw, fmt::format("object '{}' already has an anchor ('{}', line {})", obj.name,
                               obj.anchor->component.name, obj.anchor->location.line));
    }
    AnchorDef a;
    a.location = kw.location;
    a.component = ts_.expectName("the anchor component's name after `anchor`");
    a.t = ts_.expectVector("the anchor's world position");
    obj.anchor = a;
  }

  SkinDef skin() {
    Token kw = ts_.take();
    SkinDef s;
    s.location = kw.location;
    ts_.expectWord("radius", "after `skin`");
    SourceLocation where;
    s.radius = ts_.expectNumber("the skin radius", &where);
    if (!(s.radius > 0.0)) {
      ts_.fail(where, fmt::format("the skin radius must be positive, got {}", s.radius));
    }
    ts_.expectWord("cover", "after the skin radius");
    while (!ts_.atWord("end")) {
      if (ts_.peek().kind != TokenKind::Word) {
        ts_.fail(ts_.peek(), fmt::format("expected a component name or `end` to close the "
                                         "skin started at line {}, found {}",
                                         s.location.line, describe(ts_.peek())));
      }
      s.cover.push_back(ts_.expectName("a component name"));
    }
    if (s.cover.empty()) ts_.fail(ts_.peek(), "a skin must cover at least one component");
    ts_.take();
    return s;
  }

  void blendable(ObjectDef& obj) {
    Token kw = ts_.take();
    if (ts_.acceptWord("all")) {
      obj.blendAll = kw.location;
      return;
    }
    BlendableDef b;
    b.location = kw.location;
    b.a = ts_.expectName("a component name (or `all`) after `blendable`");
    b.b = ts_.expectName("a second component name");
    obj.blendables.push_back(b);
  }

  TokenStream ts_;
  std::optional<SourceLocation> lastBlendSum_;  // of the component just closed, if any
};

}  // namespace

ModelDef parseModel(const SourceText& source) {
  return ModelParser(source).run();
}

}  // namespace clay
