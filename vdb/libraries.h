// Versions of the libraries vdb/ is built on, as they report themselves at run time, for
// `clay --version` and bug reports.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace clay::vdb {

/// (name, version) of OpenVDB, OpenImageIO, Embree and TetGen.
std::vector<std::pair<std::string, std::string>> libraryVersions();

}  // namespace clay::vdb
