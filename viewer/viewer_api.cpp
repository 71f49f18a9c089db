// SPDX-License-Identifier: Apache-2.0
#include "viewer/viewer_api.h"

#include "core/error.h"
#include "io/plugin_library.h"

namespace clay::viewer {

const ViewerApi& viewerApi() {
  using Entry = const ViewerApi* (*)();
  // POSIX guarantees object and function pointers convert through dlsym's void*.
  const auto entry =
      reinterpret_cast<Entry>(io::pluginSymbol(kViewerPluginName, "clay_viewer_api"));
  const ViewerApi* api = entry();
  if (!api || api->abiVersion != kViewerApiVersion || api->size != sizeof(ViewerApi)) {
    throw IoError(std::string(kViewerPluginName) +
                  " is of another version than this clay: reinstall clay");
  }
  return *api;
}

}  // namespace clay::viewer
