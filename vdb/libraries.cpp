#include "vdb/libraries.h"

#include <embree3/rtcore.h>
#include <fmt/format.h>
#include <openvdb/version.h>

#include <tetgen.h>

namespace clay::vdb {
namespace {

std::string embreeVersion() {
  RTCDevice device = rtcNewDevice(nullptr);
  if (!device) return "unavailable (rtcNewDevice failed)";
  const auto v = rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_VERSION);
  rtcReleaseDevice(device);
  return fmt::format("{}.{}.{}", v / 10000, (v / 100) % 100, v % 100);
}

}  // namespace

std::vector<std::pair<std::string, std::string>> libraryVersions() {
  return {
      {"OpenVDB", openvdb::getLibraryAbiVersionString()},
      {"Embree", embreeVersion()},
      // TetGen reports no version at run time; its header is 1.5's.
      {"TetGen", "1.5"},
  };
}

}  // namespace clay::vdb
