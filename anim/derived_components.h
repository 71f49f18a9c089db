// SPDX-License-Identifier: Apache-2.0
// Derived flesh components (docs/motion-cache.md): a coat or strand of flesh is its own
// component named `<model component>/<suffix>`, with the parent's object and colour, that
// blends with its parent, with everything the parent blends with in the model and with the
// parent's other derived components. The motion cache reader and the animation engine
// both build their scenes with these functions, so `clay bake --anim` and baking the cache
// `clay animate` wrote give the same scenes.
#pragma once

#include <string>
#include <vector>

#include "core/blending.h"
#include "core/scene.h"

namespace clay::anim {

/// The model scene as a frame's scene starts: the same objects, components, graph and
/// blending, every component's world matrix the identity and no primitives (frames give
/// world primitives directly).
Scene frameBaseScene(const Scene& model);

/// Appends the component `<name of parent>/<suffix>` (no primitives, not a joint, the
/// parent's object and colour, `definition` = suffix) and returns its index. Preconditions:
/// parent is a component of `scene`; the name is not taken yet.
int addDerivedComponent(Scene& scene, int parent, const std::string& suffix);

/// Makes each derived component (indices modelComponentCount, modelComponentCount + 1, ...,
/// with derivedParent[d] the parent of the d-th) blendable with its parent, with every
/// component the parent blends with in `modelBlending`, and with the parent's other derived
/// components. Grows scene.blending to the component count first.
void blendDerivedComponents(Scene& scene, const BlendingGraph& modelBlending,
                            int modelComponentCount, const std::vector<int>& derivedParent);

}  // namespace clay::anim
