// SPDX-License-Identifier: Apache-2.0
#include "vdb/libraries.h"

#include <openvdb/version.h>

namespace clay::vdb {

std::vector<std::pair<std::string, std::string>> libraryVersions() {
  return {{"OpenVDB", openvdb::getLibraryAbiVersionString()}};
}

}  // namespace clay::vdb
