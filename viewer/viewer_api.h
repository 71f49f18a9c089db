// SPDX-License-Identifier: Apache-2.0
// The viewer's VTK half as a plugin, libclay_viewer.so, loaded the first time a command
// draws or writes through VTK (`clay view`, `clay slice`, `clay tet --vtu`): linked into
// clay, VTK's 41 libraries and their X and OpenGL dependencies made every command, `clay
// info` and `clay --version` too, start several times slower (issue 23). The plugin is built
// from the same sources in the same build as clay, so the table passes C++ types; its ABI
// version and size guard against a stale plugin.
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "render/render.h"
#include "tet/tet_mesh.h"
#include "vdb/slice_raster.h"
#include "viewer/interactive_view.h"
#include "viewer/slice_view.h"
#include "viewer/vtu_writer.h"

namespace clay::viewer {

/// Bumped whenever ViewerApi or the meaning of its functions changes.
inline constexpr int kViewerApiVersion = 3;
/// The plugin's file name (beside clay; in the Python package beside clay._core).
inline constexpr const char* kViewerPluginName = "libclay_viewer.so";

/// The plugin's functions: those of viewer/interactive_view.h, slice_view.h and vtu_writer.h
/// of the same names, with the same contracts.
struct ViewerApi {
  int abiVersion = kViewerApiVersion;
  std::size_t size = sizeof(ViewerApi);
  void (*runView)(const std::function<ViewFrame(int)>& frameAt, const ViewOptions& options);
  std::array<int, 2> (*plotSize)(const SliceStyle& style);
  std::vector<std::array<Eigen::Vector2d, 2>> (*contactSegments)(const vdb::SliceRaster& raster,
                                                                 std::size_t pair);
  render::RenderedImage (*renderSlice)(const vdb::SliceRaster& raster, const SliceStyle& style);
  void (*requireDisplay)(const char* what);
  void (*writeVtu)(const std::string& path, const tet::TetMesh& tets, const TetArrays& arrays);
};

/// The plugin's table, loading it on first use (io/plugin_library.h says where it is
/// looked for). Throws IoError when it cannot be loaded or is of another version.
/// Thread-safe.
const ViewerApi& viewerApi();

}  // namespace clay::viewer

/// What libclay_viewer.so exports: its table (static storage).
extern "C" __attribute__((visibility("default"))) const clay::viewer::ViewerApi* clay_viewer_api();
