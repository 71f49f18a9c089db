// SPDX-License-Identifier: Apache-2.0
// Drawing a SliceRaster (vdb/slice_raster.h) with VTK, as the thesis draws its 2D
// cross-sections: each component's inside region filled in its colour, the isocontour,
// contact lines between unblendable components, the primitives' areas of influence cut
// by the plane (lighter outlines for positive strengths, darker for negative, Fig 3.3a),
// optionally the field as a colour map with contour lines (Figs 2.3-2.9), axes in world
// units, a scale bar and a legend of component names.
//
// VTK here renders through X: off screen it needs a display (xvfb-run -a).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "render/render.h"
#include "vdb/slice_raster.h"


namespace clay::viewer {

struct SliceStyle {
  int width = 900, height = 700;  ///< Whole image, pixels.
  bool fieldMap = false;          ///< Colour map of F instead of the region fills.
  std::vector<double> contours;   ///< Extra contour lines at these field values.
  bool primitives = true;         ///< Outlines of the areas of influence.
  bool legend = true;
  bool axes = true;
  std::string title;                                       ///< Top line, e.g. "z = 0".
  std::string horizontalLabel = "u", verticalLabel = "v";  ///< Axis titles.
};

/// The plot area a style leaves for the raster (pixels): the image minus the margins for
/// axes, title and legend. sliceScene/sliceGrids should sample a window of this size.
std::array<int, 2> plotSize(const SliceStyle& style);

/// One contact line as segments in plane coordinates: the zero contour of the pair's
/// contact field, kept where both components' inside regions are within a pixel.
std::vector<std::array<Eigen::Vector2d, 2>> contactSegments(const vdb::SliceRaster& raster,
                                                            std::size_t pair);

/// The colours the regions are filled with and the legend shows (linear RGB, by component):
/// each component's own, except that the second, third, ... component present in the slice
/// with the same colour as an earlier one (an object's components share the object's) gets
/// a darker or lighter shade of it, so that the regions and swatches can be told apart.
std::vector<Vec3> fillColours(const vdb::SliceRaster& raster);

/// Renders the whole picture off screen: style.width x style.height, row 0 at the top,
/// linear RGB with alpha 1 (for render::writeImage). Precondition: the raster's window has
/// plotSize(style) pixels. Throws IoError when there is no X display to render with.
render::RenderedImage renderSlice(const vdb::SliceRaster& raster, const SliceStyle& style);

/// Throws IoError naming xvfb-run when DISPLAY is unset (VTK would abort).
void requireDisplay(const char* what);

}  // namespace clay::viewer
