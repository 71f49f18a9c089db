#include "cli/anim_inputs.h"

#include <fmt/format.h>

#include "cli/cli_support.h"
#include "anim/anim_parser.h"

namespace clay::cli {

void addAnimInputOptions(CLI::App* cmd, AnimInputs& inputs) {
  // One value per occurrence, so `--set 'damping 0.9' MODEL ANIM` leaves the positionals.
  cmd->add_option("--set", inputs.sets,
                  "Override a parameter with a statement of the animation language, e.g. "
                  "--set 'damping 0.9' or --set 'firmness stick 0.8 0.6' (repeatable; wins "
                  "over the script; docs/animation-language.md)")
      ->allow_extra_args(false);
  cmd->add_option("--knob", inputs.knobs,
                  "Set a knob (thesis 4.10), NAME=K with K in [-1, 1]: squash_stretch, "
                  "follow_through, exaggeration (repeatable)")
      ->allow_extra_args(false);
}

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
                                                     std::optional<anim::FrameRange> range) {
  anim::AnimScript script = anim::loadAnimation(animPath, model, overrideTexts(inputs));
  return std::make_unique<anim::AnimationSource>(model, std::move(script), range);
}

}  // namespace clay::cli
