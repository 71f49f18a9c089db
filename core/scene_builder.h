// SPDX-License-Identifier: Apache-2.0
// From a parsed modelling script to a positioned scene: resolves names, builds the
// appearance graph (READING-NOTES decisions 1-3), positions the components (3.2.3) and
// derives the default blending properties, plus the script's blending directives.
#pragma once

#include <string>

#include "core/model.h"
#include "core/scene.h"
#include "core/source.h"

namespace clay {

/// Builds the world scene of `model`. `source` (may be null) supplies the line excerpts of
/// diagnostics. Throws ScriptError for unknown names (with a suggestion), a joint used as a
/// link, a missing or ambiguous anchor, components the anchor does not reach, and cycles.
Scene buildScene(const ModelDef& model, const SourceText* source = nullptr);

/// Reads, parses and builds a modelling script. Throws IoError or ScriptError.
Scene loadScene(const std::string& path);

}  // namespace clay
