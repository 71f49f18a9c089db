// SPDX-License-Identifier: Apache-2.0
#include "frames/frame.h"

namespace clay::frames {

FrameMetadata sceneMetadata(const Scene& scene) {
  FrameMetadata meta;
  meta.iso = scene.iso;
  meta.components = scene.componentNames();
  meta.blendable = scene.blending.pairs();
  return meta;
}

}  // namespace clay::frames
