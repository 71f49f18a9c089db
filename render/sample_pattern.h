// SPDX-License-Identifier: Apache-2.0
// The sub-pixel sample positions both renderers use (mesh and exact): correlated
// multi-jittered sampling, hashed from the pixel and a fixed seed, so that renders are
// reproducible whatever the thread count and the two methods sample the same points.
#pragma once

#include <Eigen/Core>

#include <cstdint>

namespace clay::render {

/// The pattern index of pixel (x, y) (a hash of the pixel and the fixed seed).
std::uint32_t pixelPattern(int x, int y);

/// The s-th of n sub-pixel positions in [0, 1)^2 of pattern p; (0.5, 0.5) when n == 1.
/// Precondition: s < n.
Eigen::Vector2d subPixel(std::uint32_t s, std::uint32_t n, std::uint32_t p);

}  // namespace clay::render
