// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: the animation language (anim/anim_parser.h) against the Dancer, and the
// engine's set-up from the script (coherence, flesh budget). Any input must give a script or
// a clay::Error.
#include <cstdint>
#include <string>

#include "anim/anim_parser.h"
#include "core/error.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const clay::SourceText source("fuzz.anim",
                                std::string(reinterpret_cast<const char*>(data), size));
  try {
    (void)clay::anim::parseAnimation(source, clay::fuzz::dancer(), {});
  } catch (const clay::Error&) {
  }
  return 0;
}
