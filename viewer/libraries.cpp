// SPDX-License-Identifier: Apache-2.0
#include "viewer/libraries.h"

#include <vtkVersion.h>

namespace clay::viewer {

std::vector<std::pair<std::string, std::string>> libraryVersions() {
  return {{"VTK", vtkVersion::GetVTKVersion()}};
}

}  // namespace clay::viewer
