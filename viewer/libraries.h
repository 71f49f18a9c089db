// SPDX-License-Identifier: Apache-2.0
// The version of VTK the viewer is built against, for `clay --version`.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace clay::viewer {

/// (name, version) of the viewer's libraries: VTK.
std::vector<std::pair<std::string, std::string>> libraryVersions();

}  // namespace clay::viewer
