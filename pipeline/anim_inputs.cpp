// SPDX-License-Identifier: Apache-2.0
#include "pipeline/anim_inputs.h"

#include <fmt/format.h>

#include "anim/anim_parser.h"
#include "anim/flesh.h"
#include "core/error.h"
#include "core/printable.h"

#include <cstdio>

namespace clay::pipeline {
namespace {

// Coats of at least this many samples (about a tenth of a second) are announced.
constexpr std::int64_t kAnnouncedCoatSamples = 20000;

}  // namespace

std::vector<SourceText> overrideTexts(const AnimInputs& inputs) {
  std::vector<SourceText> out;
  for (const std::string& s : inputs.sets) out.emplace_back("--set", s);
  for (const std::string& k : inputs.knobs) {
    const size_t eq = k.find('=');
    if (eq == std::string::npos) {
      throw UsageError(fmt::format("--knob '{}': expected NAME=K, e.g. follow_through=0.5", k));
    }
    out.emplace_back("--knob", "knob " + k.substr(0, eq) + " " + k.substr(eq + 1));
  }
  return out;
}

std::unique_ptr<anim::AnimationSource> openAnimation(const Scene& model,
                                                     const std::string& animPath,
                                                     const AnimInputs& inputs,
                                                     std::optional<anim::FrameRange> range,
                                                     const anim::AnimationSource* previous) {
  anim::AnimScript script = anim::loadAnimation(animPath, model, overrideTexts(inputs));
  // Generating a fine coat takes seconds before the first frame: say what is going on (an
  // animation that takes over the previous one's set-up generates nothing).
  const bool generates =
      !previous || previous->editTo(script).firstFrame == anim::ScriptEdit::kSetUp;
  std::int64_t samples = 0;
  for (const anim::CoatDef& c : script.coats) {
    if (c.component < 0 || std::size_t(c.component) >= model.components.size()) continue;
    samples += std::int64_t{anim::coatSampleCount(c.dPhi, c.dPsi)} *
               model.components[std::size_t(c.component)].primitiveCount;
  }
  if (generates && samples >= kAnnouncedCoatSamples) {
    std::fprintf(stderr,
                 "clay: generating the flesh: %lld coat samples migrated onto the "
                 "isosurface...\n",
                 static_cast<long long>(samples));
  }
  if (previous) {
    return std::make_unique<anim::AnimationSource>(model, std::move(script), range, *previous);
  }
  return std::make_unique<anim::AnimationSource>(model, std::move(script), range);
}

std::unique_ptr<anim::MotionCache> openMotionCache(const Scene& model, const std::string& path) {
  // Lines every tenth of a large file (a terminal or a farm log alike).
  constexpr std::uint64_t kShownBytes = 32u << 20;
  int shown = 0;
  const auto progress = [&path, &shown](std::uint64_t done, std::uint64_t total) {
    if (total < kShownBytes) return;
    const int tenths = static_cast<int>(10 * done / total);
    if (tenths <= shown) return;
    shown = tenths;
    std::fprintf(stderr, "clay: checking motion cache %s: %d%% of %.0f MB\n",
                 printable(path).c_str(), 10 * tenths, double(total) / 1e6);
  };
  return std::make_unique<anim::MotionCache>(model, path, progress);
}

}  // namespace clay::pipeline
