// SPDX-License-Identifier: Apache-2.0
#include "pipeline/frame_numbering.h"

#include <fmt/format.h>

#include <limits>

#include "core/error.h"

namespace clay::pipeline {

int fileNumber(int animationFrame, int frameOffset) {
  const long long n = static_cast<long long>(animationFrame) + frameOffset;
  if (n < std::numeric_limits<int>::min() || n > std::numeric_limits<int>::max()) {
    throw UsageError(fmt::format("--frame-offset {}: frame {} would be file number {}, past "
                                 "the largest a frame file can have",
                                 frameOffset, animationFrame, n));
  }
  return static_cast<int>(n);
}

}  // namespace clay::pipeline
