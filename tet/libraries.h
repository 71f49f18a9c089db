// SPDX-License-Identifier: Apache-2.0
// Versions of the libraries tet/ is built on, for `clay --version` and bug reports.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace clay::tet {

/// (name, version) of TetGen, which reports no version at run time (its header is 1.5's).
std::vector<std::pair<std::string, std::string>> libraryVersions();

}  // namespace clay::tet
