// SPDX-License-Identifier: Apache-2.0
#include "anim/derived_components.h"

namespace clay::anim {

Scene frameBaseScene(const Scene& model) {
  Scene base = model;
  for (SceneComponent& comp : base.components) {
    comp.world = Mat4::Identity();
    comp.firstPrimitive = comp.primitiveCount = 0;
  }
  base.primitives.clear();
  base.localPrimitives.clear();
  return base;
}

int addDerivedComponent(Scene& scene, int parent, const std::string& suffix) {
  const SceneComponent& from = scene.components[parent];
  SceneComponent derived;
  derived.name = from.name + "/" + suffix;
  derived.definition = suffix;
  derived.object = from.object;
  derived.joint = false;
  derived.colour = from.colour;
  const auto object = static_cast<size_t>(from.object);  // `from` dies as components grow
  const int index = scene.addComponent(std::move(derived), {});
  scene.objects[object].components.push_back(index);
  return index;
}

void blendDerivedComponents(Scene& scene, const BlendingGraph& modelBlending,
                            int modelComponentCount, const std::vector<int>& derivedParent) {
  scene.blending.resize(scene.components.size());
  for (size_t d = 0; d < derivedParent.size(); ++d) {
    const int self = modelComponentCount + static_cast<int>(d);
    const int parent = derivedParent[d];
    scene.blending.addPair(self, parent);
    for (const auto other : modelBlending.blendableWith(parent)) {
      scene.blending.addPair(self, static_cast<int>(other));
    }
    for (size_t e = 0; e < d; ++e) {
      if (derivedParent[e] == parent) {
        scene.blending.addPair(self, modelComponentCount + static_cast<int>(e));
      }
    }
  }
}

}  // namespace clay::anim
