// SPDX-License-Identifier: Apache-2.0
#include "render/sample_pattern.h"

#include <cmath>

namespace clay::render {
namespace {

constexpr std::uint32_t kSeed = 0x2545f491u;  // fixed: renders are reproducible

// Kensler, "Correlated Multi-Jittered Sampling" (Pixar 2013): a hashed permutation of
// [0, l) and a hashed uniform number, so sample positions depend only on (pixel, index).
std::uint32_t permute(std::uint32_t i, std::uint32_t l, std::uint32_t p) {
  std::uint32_t w = l - 1;
  w |= w >> 1;
  w |= w >> 2;
  w |= w >> 4;
  w |= w >> 8;
  w |= w >> 16;
  do {
    i ^= p;
    i *= 0xe170893du;
    i ^= p >> 16;
    i ^= (i & w) >> 4;
    i ^= p >> 8;
    i *= 0x0929eb3fu;
    i ^= p >> 23;
    i ^= (i & w) >> 1;
    i *= 1u | p >> 27;
    i *= 0x6935fa69u;
    i ^= (i & w) >> 11;
    i *= 0x74dcb303u;
    i ^= (i & w) >> 2;
    i *= 0x9e501cc3u;
    i ^= (i & w) >> 2;
    i *= 0xc860a3dfu;
    i &= w;
    i ^= i >> 5;
  } while (i >= l);
  // A power of two (the common sample counts 4, 16, 64 and their strata) by its mask: the
  // same value, without an integer division.
  return (l & w) == 0 ? (i + p) & w : (i + p) % l;
}

double randUnit(std::uint32_t i, std::uint32_t p) {
  i ^= p;
  i ^= i >> 17;
  i ^= i >> 10;
  i *= 0xb36534e5u;
  i ^= i >> 12;
  i ^= i >> 21;
  i *= 0x93fc4795u;
  i ^= 0xdf6e307fu;
  i ^= i >> 17;
  i *= 1u | p >> 18;
  return double(i) / 4294967808.0;
}

}  // namespace

std::uint32_t pixelPattern(int x, int y) {
  std::uint32_t h = kSeed ^ (std::uint32_t(x) * 0x8da6b343u) ^ (std::uint32_t(y) * 0xd8163841u);
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  return h;
}

// Sub-pixel offset in [0, 1)^2 of sample s of n: stratified in 2D and in each axis.
Eigen::Vector2d subPixel(std::uint32_t s, std::uint32_t n, std::uint32_t p) {
  if (n == 1) return {0.5, 0.5};
  const auto m = std::uint32_t(std::sqrt(double(n)));
  const std::uint32_t rows = (n + m - 1) / m;
  s = permute(s, n, p * 0x51633e2du);
  const std::uint32_t column = s % m, row = s / m;
  const std::uint32_t sx = permute(column, m, p * 0x68bc21ebu);
  const std::uint32_t sy = permute(row, rows, p * 0x02e5be93u);
  const double jx = randUnit(s, p * 0x967a889bu), jy = randUnit(s, p * 0x368cc8b7u);
  return {(double(column) + (double(sy) + jx) / double(rows)) / double(m),
          (double(row) + (double(sx) + jy) / double(m)) / double(rows)};
}

}  // namespace clay::render
