// The VTK side of viewer/slice_view.h for code inside viewer/ (the public header keeps VTK
// out of its includers' way).
#pragma once

#include <vtkProp3D.h>
#include <vtkSmartPointer.h>

#include <vector>

#include "viewer/slice_view.h"

namespace clay::viewer {

/// The slice's actors (fills or field map, contours, contacts, outlines) in plane
/// coordinates on z = 0, to place in 3D with a user matrix.
std::vector<vtkSmartPointer<vtkProp3D>> sliceProps(const vdb::SliceRaster& raster,
                                                   const SliceStyle& style);

}  // namespace clay::viewer
