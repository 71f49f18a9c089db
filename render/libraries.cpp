// SPDX-License-Identifier: Apache-2.0
#include "render/libraries.h"

#include <embree3/rtcore.h>
#include <fmt/format.h>

namespace clay::render {

std::vector<std::pair<std::string, std::string>> libraryVersions() {
  RTCDevice device = rtcNewDevice(nullptr);
  if (!device) return {{"Embree", "unavailable (rtcNewDevice failed)"}};
  const auto v = rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_VERSION);
  rtcReleaseDevice(device);
  return {{"Embree", fmt::format("{}.{}.{}", v / 10000, (v / 100) % 100, v % 100)}};
}

}  // namespace clay::render
