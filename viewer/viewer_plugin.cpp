// SPDX-License-Identifier: Apache-2.0
// libclay_viewer.so's entry point (viewer/viewer_api.h): built into the plugin only, never
// into clay, which would otherwise link VTK.
#include "viewer/viewer_api.h"

extern "C" const clay::viewer::ViewerApi* clay_viewer_api() {
  namespace v = clay::viewer;
  static const v::ViewerApi api{v::kViewerApiVersion, sizeof(v::ViewerApi), &v::runView,
                                &v::plotSize,         &v::contactSegments,  &v::renderSlice,
                                &v::requireDisplay,   &v::writeVtu};
  return &api;
}
