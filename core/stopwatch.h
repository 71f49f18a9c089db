// SPDX-License-Identifier: Apache-2.0
// Wall-clock seconds for the progress lines and statistics every stage reports (never for
// decisions: work counters guard speed in the tests).
#pragma once

#include <chrono>

namespace clay {

/// Seconds of the steady clock since `start`.
inline double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace clay
