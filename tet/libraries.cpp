// SPDX-License-Identifier: Apache-2.0
#include "tet/libraries.h"

namespace clay::tet {

std::vector<std::pair<std::string, std::string>> libraryVersions() {
  return {{"TetGen", "1.5"}};
}

}  // namespace clay::tet
