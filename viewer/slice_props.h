// The VTK side of viewer/ shared by its files: slice actors, colour encoding and reading a
// window back (the public headers keep VTK out of their includers' way).
#pragma once

#include <vtkProp3D.h>
#include <vtkRenderWindow.h>
#include <vtkSmartPointer.h>

#include <vector>

#include "viewer/slice_view.h"

namespace clay::viewer {

/// The slice's actors (fills or field map, contours, contacts, outlines) in plane
/// coordinates on z = 0, to place in 3D with a user matrix.
std::vector<vtkSmartPointer<vtkProp3D>> sliceProps(const vdb::SliceRaster& raster,
                                                   const SliceStyle& style);

/// A linear colour channel in [0, 1] as the display value VTK draws (sRGB encoded).
double displayValue(double linear);

/// The window's current picture (rendered first), row 0 at the top, as linear RGB with
/// alpha 1 for vdb::writeImage.
vdb::RenderedImage windowImage(vtkRenderWindow* window);

}  // namespace clay::viewer
