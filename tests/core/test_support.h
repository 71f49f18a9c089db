// SPDX-License-Identifier: Apache-2.0
// Shared helpers of the core tests: paths of bundled files, scripts from strings, scenes
// assembled by code.
#pragma once

#include <string>
#include <utility>
#include <vector>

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

/// A scene of one object whose components own `prims` (world = local coordinates), with
/// the given blendable pairs.
inline Scene assembleScene(const std::vector<std::vector<Primitive>>& prims,
                           const std::vector<std::pair<int, int>>& blendable = {},
                           double iso = 0.5) {
  Scene s;
  s.iso = iso;
  SceneObject object;
  object.name = "Obj";
  for (size_t c = 0; c < prims.size(); ++c) {
    SceneComponent comp;
    comp.name = "Obj/c" + std::to_string(c);
    comp.definition = "c" + std::to_string(c);
    comp.colour = {0.1 + 0.1 * double(c % 8), 0.9 - 0.1 * double(c % 8), 0.5};
    object.components.push_back(s.addComponent(comp, prims[c]));
  }
  s.objects.push_back(object);
  for (auto [a, b] : blendable) s.blending.addPair(a, b);
  s.validate();
  return s;
}

}  // namespace clay::test
