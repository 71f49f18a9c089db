// SPDX-License-Identifier: Apache-2.0
// Unsigned arithmetic that sticks at the largest value instead of wrapping: for counts
// computed from untrusted sizes (voxel estimates, a file's declared tiles), where a wrapped
// count would pass a limit it far exceeds.
#pragma once

#include <cstdint>
#include <limits>

namespace clay {

inline constexpr std::uint64_t kSaturated = std::numeric_limits<std::uint64_t>::max();

inline std::uint64_t saturatingAdd(std::uint64_t a, std::uint64_t b) {
  return a > kSaturated - b ? kSaturated : a + b;
}

inline std::uint64_t saturatingMul(std::uint64_t a, std::uint64_t b) {
  return b != 0 && a > kSaturated / b ? kSaturated : a * b;
}

}  // namespace clay
