// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: motion caches (anim/motion_cache.h) for the Dancer: opening checks every
// line, then the first and last frames are read back as scenes.
#include <cstdint>

#include "anim/motion_cache.h"
#include "core/error.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = clay::fuzz::scratchFile(data, size, ".motion.jsonl");
  try {
    clay::anim::MotionCache cache(clay::fuzz::dancer(), path);
    const clay::anim::FrameRange r = cache.frames();
    (void)cache.sceneAt(r.first);
    (void)cache.sceneAt(r.last);
  } catch (const clay::Error&) {
  }
  return 0;
}
