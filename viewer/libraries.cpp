#include "viewer/libraries.h"

#include <vtkVersion.h>

namespace clay::viewer {

std::vector<std::pair<std::string, std::string>> libraryVersions() {
  return {{"VTK", vtkVersion::GetVTKVersion()}};
}

}  // namespace clay::viewer
