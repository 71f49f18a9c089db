// SPDX-License-Identifier: Apache-2.0
#include "pipeline/grid_selection.h"

#include <fmt/format.h>

#include "core/error.h"
#include "frames/vocabulary.h"

namespace clay::pipeline {

using frames::GridKind;
using frames::gridName;

vdb::GridSet parseGrids(const std::vector<std::string>& names) {
  if (names.empty()) {  // every grid but the raw field, which would cost the band-limiting
    vdb::GridSet g;
    g.field = false;
    return g;
  }
  vdb::GridSet g{false, false, false, false, false, false};
  for (const auto& n : names) {
    if (n == gridName(GridKind::Density))
      g.density = true;
    else if (n == gridName(GridKind::Surface))
      g.surface = true;
    else if (n == gridName(GridKind::Velocity) || n == "velocity")
      g.velocity = true;
    else if (n == gridName(GridKind::Component))
      g.component = true;
    else if (n == gridName(GridKind::Colour) || n == "cd" || n == "colour" || n == "color")
      g.colour = true;
    else if (n == gridName(GridKind::Field))
      g.field = true;
    else if (n == "all")
      g = vdb::GridSet::all();
    else
      throw UsageError(fmt::format(
          "--grids: unknown grid '{}' (density, vel, surface, Cd, component, field, all)", n));
  }
  return g;
}

std::vector<std::string> gridNames(const vdb::GridSet& g) {
  std::vector<std::string> names;
  if (g.field) names.push_back(gridName(GridKind::Field));
  if (g.density) names.push_back(gridName(GridKind::Density));
  if (g.surface) names.push_back(gridName(GridKind::Surface));
  if (g.velocity) names.push_back(gridName(GridKind::Velocity));
  if (g.component) names.push_back(gridName(GridKind::Component));
  if (g.colour) names.push_back(gridName(GridKind::Colour));
  return names;
}

}  // namespace clay::pipeline
