// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: the modelling language (core/model_parser.h) and the scene built from
// it. Any input must give a scene or a clay::Error, never a crash, a hang or UB.
#include <cstdint>
#include <string>

#include "core/error.h"
#include "core/model_parser.h"
#include "core/scene_builder.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const clay::SourceText source("fuzz.model",
                                std::string(reinterpret_cast<const char*>(data), size));
  try {
    const clay::ModelDef model = clay::parseModel(source);
    const clay::Scene scene = clay::buildScene(model, &source);
    (void)scene.influenceBounds();
  } catch (const clay::Error&) {
  }
  return 0;
}
