// SPDX-License-Identifier: Apache-2.0
// Versions of the libraries vdb/ is built on, for `clay --version` and bug reports.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace clay::vdb {

/// (name, version) of OpenVDB, from the headers built against.
std::vector<std::pair<std::string, std::string>> libraryVersions();

}  // namespace clay::vdb
