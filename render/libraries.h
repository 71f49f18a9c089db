// SPDX-License-Identifier: Apache-2.0
// Versions of the libraries render/ is built on, for `clay --version` and bug reports.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace clay::render {

/// (name, version) of Embree, from the library at run time. OpenImageIO is left out on purpose: it loads some 260 shared libraries, which would triple clay's start-up time for every command; it is loaded only where images are written.
std::vector<std::pair<std::string, std::string>> libraryVersions();

}  // namespace clay::render
