// SPDX-License-Identifier: Apache-2.0
#include "core/colour.h"

#include "core/suggest.h"

namespace clay {
namespace {

struct NamedColour {
  const char* name;
  Colour colour;
};

constexpr NamedColour kTable[] = {
#include "core/colour_table.inc"
};

}  // namespace

std::optional<Colour> povColour(std::string_view name) {
  for (const auto& entry : kTable) {
    if (equalsIgnoreCase(entry.name, name)) return entry.colour;
  }
  return std::nullopt;
}

const std::vector<std::string>& povColourNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& entry : kTable) out.emplace_back(entry.name);
    return out;
  }();
  return names;
}

}  // namespace clay
