// SPDX-License-Identifier: Apache-2.0
// The VTK side of viewer/ shared by its files: slice actors and reading a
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

/// The window's current picture (rendered first), row 0 at the top, as linear RGB with
/// alpha 1 for render::writeImage.
render::RenderedImage windowImage(vtkRenderWindow* window);

}  // namespace clay::viewer
