// SPDX-License-Identifier: Apache-2.0
// Opening an animation's frames: a script with its parameter overrides (--set, --knob), or
// a motion cache. Shared by `clay animate`, `clay bake`, the frame commands and Python.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "anim/animation.h"
#include "anim/motion_cache.h"
#include "core/scene.h"
#include "core/source.h"

namespace clay::pipeline {

struct AnimInputs {
  std::vector<std::string> sets;   ///< --set 'STATEMENT', e.g. 'damping 0.9'.
  std::vector<std::string> knobs;  ///< --knob NAME=K.
};

/// The overrides as script texts, in command-line order: each --set as written (named
/// "--set" in diagnostics), each --knob NAME=K as `knob NAME K` (named "--knob").
/// Throws UsageError for a --knob without '='.
std::vector<SourceText> overrideTexts(const AnimInputs& inputs);

/// Loads `animPath` for `model` with the overrides and sets up the engine over `range`
/// (the script's frames when absent), taking over from `previous` if given (the animation
/// of an earlier version of the script for the same model, with the same overrides:
/// anim::AnimationSource's second constructor). Throws IoError, ScriptError, ModelError.
std::unique_ptr<anim::AnimationSource> openAnimation(
    const Scene& model, const std::string& animPath, const AnimInputs& inputs,
    std::optional<anim::FrameRange> range, const anim::AnimationSource* previous = nullptr);

/// Opens the motion cache `path` for `model`, showing on stderr how far the check of a large
/// cache has got. Throws what MotionCache throws.
std::unique_ptr<anim::MotionCache> openMotionCache(const Scene& model, const std::string& path);

}  // namespace clay::pipeline
