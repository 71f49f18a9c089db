// Versions of the libraries vdb/ is built on, for `clay --version` and bug reports:
// Embree's from the library at run time, the others' from the headers built against.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace clay::vdb {

/// (name, version) of OpenVDB, Embree and TetGen. OpenImageIO is left out on purpose: it
/// loads some 260 shared libraries, which would triple clay's start-up time for every
/// command; it is linked only where images are written.
std::vector<std::pair<std::string, std::string>> libraryVersions();

}  // namespace clay::vdb
