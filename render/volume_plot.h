// SPDX-License-Identifier: Apache-2.0
// A small line plot of per-frame values (the objects' volumes of `clay volume`), drawn
// into an image and written through the image plugin (PNG, JPEG or EXR).
#pragma once

#include <string>
#include <vector>

#include "render/render.h"

namespace clay::render {

struct PlotSeries {
  std::string name;
  std::vector<double> values;  ///< One per frame of the plot.
};

/// Writes the plot to `path` (writeImage), 800x450: one polyline per series over `frames`
/// (x) against value (y), on axes with a tick per frame (up to 20) and grid lines at round
/// values; the y range starts at 0 so that relative drifts read true. No text: the caller
/// prints the legend (plotColourName). Precondition: every series has frames.size() values.
/// Throws IoError.
void writeVolumePlot(const std::string& path, const std::vector<int>& frames,
                     const std::vector<PlotSeries>& series);

/// The colour of series i, in words ("blue", "orange", ...), for legends.
std::string plotColourName(size_t i);

}  // namespace clay::render
