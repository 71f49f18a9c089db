// Shared helpers of the core tests: paths of bundled files and scripts from strings.
#pragma once

#include <string>

#include "core/model_parser.h"
#include "core/scene.h"
#include "core/scene_builder.h"
#include "core/source.h"

namespace clay::test {

/// Path of a file of the source tree, e.g. sourcePath("examples/dancer.model").
inline std::string sourcePath(const std::string& relative) {
  return std::string(CLAY_SOURCE_DIR) + "/" + relative;
}

inline Scene loadExample(const std::string& name) {
  return loadScene(sourcePath("examples/" + name));
}

/// Parses and builds a script given as text.
inline Scene sceneFromText(const std::string& text, const std::string& name = "test.model") {
  const SourceText src(name, text);
  return buildScene(parseModel(src), &src);
}

}  // namespace clay::test
