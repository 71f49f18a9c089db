// SPDX-License-Identifier: Apache-2.0
// The animation language (thesis 4.8, Fig 4.11, with Clay's parameter statements): motion
// elements of dance-notation movements, primitive-level moves and the parameters of
// coherence, flesh and knobs. The grammar is in docs/animation-language.md.
#pragma once

#include <string>
#include <vector>

#include "anim/anim_script.h"
#include "core/scene.h"
#include "core/source.h"

namespace clay::anim {

/// Parses an animation script for `model`, resolving every component name against it: a
/// name is looked up in the current `object` section (`l_thigh` -> "Dancer/l_thigh"),
/// may be qualified (`Dancer/l_thigh`) and may pick a joint instance (`low_neck#2`).
/// Primitive indices are 0-based and checked against the component's primitive count.
/// Then each text of `overrides` (named e.g. "--set" by the caller, so diagnostics read
/// `--set:1:9: ...`) is parsed as parameter statements only and applied after the
/// script's, so it wins. Knob values are stored, not applied. Throws ScriptError
/// (file:line:column, excerpt, caret) at the offending token.
AnimScript parseAnimation(const SourceText& source, const Scene& model,
                          const std::vector<SourceText>& overrides = {});

/// Reads the animation script at `path` and parses it as `parseAnimation` does. Throws
/// IoError if the file cannot be read, ScriptError for a malformed script.
AnimScript loadAnimation(const std::string& path, const Scene& model,
                         const std::vector<SourceText>& overrides = {});

}  // namespace clay::anim
