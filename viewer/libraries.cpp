// SPDX-License-Identifier: Apache-2.0
#include "viewer/libraries.h"

// The version macro only: asking VTK at run time would load it (viewer/viewer_api.h), and
// the plugin is built against these same headers.
#include <vtkVersionMacros.h>

namespace clay::viewer {

std::vector<std::pair<std::string, std::string>> libraryVersions() {
  return {{"VTK", VTK_VERSION}};
}

}  // namespace clay::viewer
