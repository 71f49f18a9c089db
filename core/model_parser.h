// SPDX-License-Identifier: Apache-2.0
// The modelling language of thesis 3.2.2 (Fig 4.4, Fig 4.21), extended with line segments,
// the other potentials, colours per component and blending directives. The grammar is in
// docs/modelling-language.md.
#pragma once

#include "core/model.h"
#include "core/source.h"

namespace clay {

/// Parses a modelling script. Checks syntax and the primitives' parameters; names are
/// resolved by `buildScene`. Throws ScriptError (file:line:column, excerpt, caret).
ModelDef parseModel(const SourceText& source);

}  // namespace clay
