// SPDX-License-Identifier: Apache-2.0
// `--grids`: which of a frame's grids a bake writes, by the names of frames/vocabulary.h.
#pragma once

#include <string>
#include <vector>

#include "vdb/frame_sampler.h"

namespace clay::pipeline {

/// The grids named in `names` (each a grid's file name, an alias — velocity; cd, colour,
/// color — or "all", which adds `field`); the default set (every grid but `field`, the raw
/// field over the areas of influence) when `names` is empty. Throws UsageError naming an
/// unknown grid and the known ones.
vdb::GridSet parseGrids(const std::vector<std::string>& names);

/// The file names of the grids a frame baked with `grids` holds, in the order `--grids`
/// lists them (field, density, surface, vel, component, Cd).
std::vector<std::string> gridNames(const vdb::GridSet& grids);

}  // namespace clay::pipeline
