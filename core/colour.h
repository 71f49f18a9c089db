// SPDX-License-Identifier: Apache-2.0
// Colours of objects and components: POV-Ray colour names (as the thesis's scripts use
// them) or explicit RGB triples in [0, 1].
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace clay {

struct Colour {
  double r = 0.752941, g = 0.752941, b = 0.752941;  // POV-Ray's Grey
  bool operator==(const Colour& o) const { return r == o.r && g == o.g && b == o.b; }
};

/// The colour of a POV-Ray name from colors.inc, matched without regard to case
/// ("Wheat", "wheat"). nullopt if unknown.
std::optional<Colour> povColour(std::string_view name);

/// A linear channel value in [0, 1] encoded with the sRGB transfer curve (IEC 61966-2-1), as
/// 8-bit images and displays show it. Inline: the image plugin uses it without linking core.
inline double linearToSrgb(double linear) {
  return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1 / 2.4) - 0.055;
}

/// The inverse of linearToSrgb: an sRGB-encoded value in [0, 1] as a linear one.
inline double srgbToLinear(double encoded) {
  return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}

/// Every POV-Ray colour name known, as colors.inc spells them.
const std::vector<std::string>& povColourNames();

}  // namespace clay
