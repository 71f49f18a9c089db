// SPDX-License-Identifier: Apache-2.0
#include "anim/motion_cache.h"

#include <fmt/format.h>

#include <algorithm>
#include <climits>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <tuple>

#include "anim/derived_components.h"
#include "core/error.h"
#include "anim/json_lines.h"
#include "core/suggest.h"

namespace clay::anim {
namespace {

// A frame line holds one frame; 256 MiB is about 1.5 million primitives.
constexpr JsonLinesFormat kFormat{"a motion cache", "one frame's primitives", 256};

const std::vector<std::string> kHeaderKeys = {"model", "iso", "connections"};
const std::vector<std::string> kConnectionKeys = {"a", "b", "r_min", "r_max"};
const std::vector<std::string> kFrameKeys = {"frame", "primitives", "changed"};
const std::vector<std::string> kPrimitiveKeys = {"component", "index", "center",    "radius",
                                                 "strength",  "end",   "potential", "blobbiness"};

// A reference to a primitive, ["Obj/comp", index]: the component name and the index. The
// name is checked against the components by the caller, which knows which may be derived.
constexpr const char* kRefText = "[\"Obj/comp\", index]";
std::pair<const std::string*, int> primitiveRef(const LineCheck& check, const Json& v,
                                                const JsonPath& at, const std::string& name) {
  if (!v.is_array() || v.size() != 2) check.wrong(v, at, name, kRefText);
  return {&check.string(v[0], at, name + "[0]"), check.integer(v[1], at, name + "[1]", 0)};
}
// The reference under key `k` of `fields`.
std::pair<const std::string*, int> primitiveRef(const LineCheck& check, const Fields& fields,
                                                const char* k) {
  return primitiveRef(check, fields.need(k, kRefText), fields.at(k), fmt::format("\"{}\"", k));
}

}  // namespace

struct MotionCache::ParsedFrame {
  struct Prim {
    int component = 0;
    int index = 0;
    size_t position = 0;  // in the line's "primitives" array
    Primitive primitive;
  };
  int frame = 0;
  std::vector<Prim> prims;  // sorted by (component, index)
};

MotionCache::MotionCache(const Scene& model, const std::string& path, ScanProgress progress)
    : path_(path),
      base_(frameBaseScene(model)),
      modelComponentCount_(static_cast<int>(model.components.size())),
      modelBlending_(model.blending),
      iso_(model.iso) {
  for (int c = 0; c < modelComponentCount_; ++c) {
    const SceneComponent& comp = model.components[c];
    modelPrimitives_.emplace_back(
        model.primitives.begin() + comp.firstPrimitive,
        model.primitives.begin() + comp.firstPrimitive + comp.primitiveCount);
    componentIndex_.emplace(comp.name, c);
  }
  scan(progress);
  blendDerivedComponents();
  file_.open(path, std::ios::binary);
  if (!file_) throw IoError(fmt::format("{}: cannot open file for reading", path));
}

MotionCache::~MotionCache() = default;

FrameRange MotionCache::frames() const {
  return {firstFrame_, firstFrame_ + (static_cast<int>(frameLines_.size()) - 1)};
}

void MotionCache::scan(const ScanProgress& progress) {
  LineReader reader(path_, kFormat);
  constexpr std::uint64_t kReportBytes = 1u << 20;
  std::error_code ec;
  const std::uint64_t total = progress ? std::filesystem::file_size(path_, ec) : 0;
  std::uint64_t nextReport = kReportBytes;
  std::string text;
  std::uint64_t offset = 0;
  bool haveHeader = false;
  int previous = 0, previousLine = 0;
  std::optional<std::pair<std::int64_t, std::int64_t>> gap;  // first missing frames
  std::string gapText;
  int gapLine = 0;
  while (reader.next(text, offset)) {
    const int line = reader.lineNumber();
    if (progress && offset >= nextReport) {
      progress(offset, total);
      nextReport = offset + kReportBytes;
    }
    if (isBlankLine(text)) continue;
    if (!haveHeader) {
      parseHeader(text, line);
      haveHeader = true;
      continue;
    }
    const ParsedFrame frame = parseFrame(text, line, true);
    if (!frameLines_.empty()) {
      if (frame.frame <= previous) {
        LineCheck(path_, line, text)
            .fail({atKey("frame")},
                  fmt::format("expected a frame number greater than {} (line {}), found {}: "
                              "frames must increase strictly",
                              previous, previousLine, frame.frame));
      }
      if (frame.frame > previous + 1 && !gap) {
        gap.emplace(std::int64_t{previous} + 1, std::int64_t{frame.frame} - 1);
        gapText = text;
        gapLine = line;
      }
    }
    // Missing frames are reported once the last frame is known; until then only the first
    // frame and the count matter for the index.
    if (frameLines_.empty()) firstFrame_ = frame.frame;
    frameLines_.push_back({offset, reader.length(), line});
    previous = frame.frame;
    previousLine = line;
  }
  if (!haveHeader) {
    throw ScriptError({path_, 1, 1},
                      "empty motion cache: expected a header line {\"model\": NAME, ...}", "");
  }
  if (frameLines_.empty()) {
    throw ScriptError(
        {path_, reader.lineNumber() + 1, 1},
        "expected a frame line {\"frame\": N, \"primitives\": [...]} after the header", "");
  }
  if (gap) {
    const std::string which =
        gap->first == gap->second
            ? fmt::format("frame {} is missing", gap->first)
            : fmt::format("frames {} to {} are missing", gap->first, gap->second);
    LineCheck(path_, gapLine, gapText)
        .fail({atKey("frame")},
              fmt::format("{} (frames go from {} to {})", which, firstFrame_, previous));
  }
}

void MotionCache::parseHeader(const std::string& text, int line) {
  const LineCheck check(path_, line, text);
  const Json root = check.parse(kFormat);
  if (root.is_object() && root.contains("frame")) {
    check.fail({},
               "expected a header line {\"model\": NAME, ...} before the frames, found a "
               "frame line");
  }
  const Fields header(check, root, {}, "the header line", kHeaderKeys,
                      "{\"model\": NAME, \"iso\": VALUE}");
  modelName_ = header.string("model");
  if (header.has("iso")) iso_ = header.number("iso", Sign::Positive);
  if (!header.has("connections")) return;
  const Json& list = root.at("connections");
  if (!list.is_array()) check.wrong(list, header.at("connections"), "\"connections\"", "an array");
  for (size_t i = 0; i < list.size(); ++i) {
    const Fields c(check, list[i], header.at("connections") + atItem(i),
                   fmt::format("connections[{}]", i), kConnectionKeys,
                   "{\"a\": [\"Obj/comp\", index], \"b\": ..., \"r_min\": ..., \"r_max\": ...}");
    MotionConnection mc;
    for (const char* side : {"a", "b"}) {
      const auto [name, index] = primitiveRef(check, c, side);
      if (resolveComponent(*name, true) < 0) check.fail(c.at(side), unknownComponentMessage(*name));
      (*side == 'a' ? mc.a : mc.b) = *name;
      (*side == 'a' ? mc.aIndex : mc.bIndex) = index;
    }
    mc.rMin = c.number("r_min", Sign::NonNegative);
    mc.rMax = c.number("r_max", Sign::NonNegative);
    if (mc.rMax < mc.rMin) {
      check.fail(c.at("r_max"),
                 fmt::format("expected \"r_max\" >= \"r_min\" ({}), found {}", mc.rMin, mc.rMax));
    }
    connections_.push_back(std::move(mc));
  }
}

MotionCache::ParsedFrame MotionCache::parseFrame(const std::string& text, int line,
                                                 bool mayDerive) {
  const LineCheck check(path_, line, text);
  const Json root = check.parse(kFormat);
  const Fields fields(check, root, {}, "a frame line", kFrameKeys,
                      "{\"frame\": N, \"primitives\": [...]}");
  ParsedFrame out;
  // Frame numbers leave room for arithmetic on them (the next frame, a file offset).
  out.frame = fields.integer("frame", kAnyFrames.first, kAnyFrames.last);
  const Json& prims = fields.need("primitives", "an array of primitives");
  if (!prims.is_array()) check.wrong(prims, fields.at("primitives"), "\"primitives\"", "an array");
  for (size_t i = 0; i < prims.size(); ++i) {
    const Fields p(check, prims[i], fields.at("primitives") + atItem(i),
                   fmt::format("primitives[{}]", i), kPrimitiveKeys,
                   "{\"component\": ..., \"index\": ..., ...}");
    const std::string& name = p.string("component");
    ParsedFrame::Prim prim;
    prim.position = i;
    prim.component = resolveComponent(name, mayDerive);
    if (prim.component < 0) check.fail(p.at("component"), unknownComponentMessage(name));
    prim.index = p.integer("index", 0);
    const Vec3 center = p.vector("center");
    const double radius = p.number("radius", Sign::Positive);
    const double strength = p.number("strength", Sign::NonZero);
    // Defaults come from the model's primitive at the same (component, index), if any.
    const Primitive* model = nullptr;
    if (prim.component < modelComponentCount_) {
      const auto& own = modelPrimitives_[prim.component];
      if (static_cast<size_t>(prim.index) < own.size())
        model = &own[prim.index];
    }
    PotentialKind kind = model ? model->potential.kind() : PotentialKind::Pov;
    double blobbiness = model ? model->potential.blobbiness() : kDefaultBlinnBlobbiness;
    if (p.has("potential")) {
      const std::string& kindName = p.string("potential");
      const auto parsed = potentialFromName(kindName);
      if (!parsed) {
        check.fail(p.at("potential"),
                   fmt::format("unknown potential \"{}\"{}", printable(kindName),
                               nearestOf(kindName, {"pov", "wyvill", "nishimura", "blinn"})));
      }
      kind = *parsed;
    }
    if (p.has("blobbiness")) {
      blobbiness = p.number("blobbiness", Sign::Positive);
      if (kind != PotentialKind::Blinn) {
        check.fail(p.at("blobbiness"), fmt::format("\"blobbiness\" applies to the \"blinn\" "
                                                   "potential only, and this primitive's is \"{}\"",
                                                   potentialName(kind)));
      }
    }
    const Potential potential(kind, radius, strength, blobbiness);
    if (auto problem = potential.problem()) {
      using P = PotentialProblem::Parameter;
      check.fail(p.at(problem->parameter == P::Radius     ? "radius"
                      : problem->parameter == P::Strength ? "strength"
                                                          : "blobbiness"),
                 problem->message);
    }
    if (p.has("end")) {
      prim.primitive = Primitive::segment(center, p.vector("end"), potential);
    } else if (model && model->generator == GeneratorKind::Segment) {
      check.fail(p.at(), fmt::format("expected \"end\" ([x, y, z]) in {}: primitive {} of '{}' is "
                                     "a segment in the model",
                                     p.where(), prim.index, name));
    } else {
      prim.primitive = Primitive::point(center, potential);
    }
    out.prims.push_back(std::move(prim));
  }
  std::sort(out.prims.begin(), out.prims.end(), [](const auto& a, const auto& b) {
    return std::tie(a.component, a.index, a.position) < std::tie(b.component, b.index, b.position);
  });
  for (size_t k = 1; k < out.prims.size(); ++k) {
    const auto &a = out.prims[k - 1], &b = out.prims[k];
    if (a.component == b.component && a.index == b.index) {
      check.fail(
          fields.at("primitives") + atItem(b.position) + atKey("index"),
          fmt::format("duplicate index {} for component '{}' (also in primitives[{}])", b.index,
                      base_.components[b.component].name, a.position));
    }
  }
  if (!fields.has("changed")) return out;
  const Json& changed = root.at("changed");
  if (!changed.is_array()) check.wrong(changed, fields.at("changed"), "\"changed\"", "an array");
  for (size_t i = 0; i < changed.size(); ++i) {
    const JsonPath at = fields.at("changed") + atItem(i);
    // A hint for other readers: checked, not kept (the sampler finds what moved itself).
    const auto ref = primitiveRef(check, changed[i], at, fmt::format("changed[{}]", i));
    if (resolveComponent(*ref.first, mayDerive) < 0) {
      check.fail(at, unknownComponentMessage(*ref.first));
    }
  }
  return out;
}

int MotionCache::resolveComponent(const std::string& name, bool mayDerive) {
  if (const auto it = componentIndex_.find(name); it != componentIndex_.end()) return it->second;
  if (!mayDerive) return -1;
  // `<model component>/<suffix>`: model names are "Object/component", so the parent is the
  // prefix before a later '/'.
  for (size_t slash = name.find('/'); slash != std::string::npos;
       slash = name.find('/', slash + 1)) {
    const auto parent = componentIndex_.find(name.substr(0, slash));
    if (parent == componentIndex_.end() || parent->second >= modelComponentCount_) continue;
    const std::string suffix = name.substr(slash + 1);
    const bool clean = std::none_of(suffix.begin(), suffix.end(), [](char c) {
      return static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
    });
    if (suffix.empty() || !clean) return -1;
    const int index = addDerivedComponent(base_, parent->second, suffix);
    derivedParent_.push_back(parent->second);
    componentIndex_.emplace(name, index);
    return index;
  }
  return -1;
}

std::string MotionCache::unknownComponentMessage(const std::string& name) const {
  std::string hint = didYouMean(name, base_.componentNames());
  const size_t second = name.find('/', name.find('/') + 1);
  if (hint.empty() && name.find('/') != std::string::npos && second != std::string::npos) {
    std::vector<std::string> modelNames = base_.componentNames();
    modelNames.resize(static_cast<size_t>(modelComponentCount_));
    if (auto near = nearestName(name.substr(0, second), modelNames)) {
      hint = fmt::format("; did you mean '{}{}'?", *near, printable(name.substr(second)));
    }
  }
  if (hint.empty()) {
    hint = fmt::format(
        " (expected a model component such as '{}', or one followed by "
        "'/suffix' for derived flesh)",
        base_.components.empty() ? "Object/component" : base_.components[0].name);
  }
  return fmt::format("unknown component '{}'{}", printable(name), hint);
}

void MotionCache::blendDerivedComponents() {
  anim::blendDerivedComponents(base_, modelBlending_, modelComponentCount_, derivedParent_);
}

MotionCache::ParsedFrame MotionCache::readFrame(int frame) {
  if (!frames().contains(frame)) {
    throw ModelError(fmt::format("{}: frame {} is outside the cache's frames {} to {}", path_,
                                 frame, frames().first, frames().last));
  }
  const FrameLine& at = frameLines_[static_cast<size_t>(std::int64_t{frame} - firstFrame_)];
  std::string text(static_cast<size_t>(at.length), '\0');
  file_.clear();
  file_.seekg(static_cast<std::streamoff>(at.offset));
  file_.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (static_cast<std::uint64_t>(file_.gcount()) != at.length) {
    throw IoError(
        fmt::format("{}: cannot read frame {} at line {} (was the file changed since "
                    "it was opened?)",
                    path_, frame, at.line));
  }
  if (!text.empty() && text.back() == '\r') text.pop_back();
  ParsedFrame parsed = parseFrame(text, at.line, false);
  if (parsed.frame != frame) {
    LineCheck(path_, at.line, text)
        .fail({atKey("frame")}, fmt::format("expected frame {} on this line, found {} (was the "
                                            "file changed since it was opened?)",
                                            frame, parsed.frame));
  }
  return parsed;
}

Scene MotionCache::sceneAt(int frame) {
  const ParsedFrame parsed = readFrame(frame);
  Scene scene = base_;
  scene.iso = iso_;
  scene.primitives.reserve(parsed.prims.size());
  size_t k = 0;
  for (size_t c = 0; c < scene.components.size(); ++c) {
    SceneComponent& comp = scene.components[c];
    comp.firstPrimitive = static_cast<std::uint32_t>(scene.primitives.size());
    for (; k < parsed.prims.size() && parsed.prims[k].component == static_cast<int>(c); ++k) {
      scene.primitives.push_back(parsed.prims[k].primitive);
    }
    comp.primitiveCount = static_cast<std::uint32_t>(scene.primitives.size()) - comp.firstPrimitive;
  }
  scene.localPrimitives = scene.primitives;
  try {
    scene.validate();
  } catch (const ModelError& e) {
    const FrameLine& at = frameLines_[static_cast<size_t>(std::int64_t{frame} - firstFrame_)];
    throw ScriptError({path_, at.line, 1}, fmt::format("frame {}: {}", frame, e.what()), "");
  }
  return scene;
}

}  // namespace clay::anim
