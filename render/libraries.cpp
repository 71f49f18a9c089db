// SPDX-License-Identifier: Apache-2.0
#include "render/libraries.h"

// The version macro only: asking Embree at run time needs a device, whose worker threads
// cost `clay --version` more than the rest of its start (issue 23).
#include <embree3/rtcore_config.h>

namespace clay::render {

std::vector<std::pair<std::string, std::string>> libraryVersions() {
  return {{"Embree", RTC_VERSION_STRING}};
}

}  // namespace clay::render
