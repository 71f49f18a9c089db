// SPDX-License-Identifier: Apache-2.0
#include "frames/frame_check.h"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <unistd.h>

#include <cmath>
#include <map>

#include "core/error.h"
#include "core/memory_budget.h"

namespace clay::frames {
namespace {

// The value type clay reads each frame grid as, by name (checked in name order).
const std::map<std::string, std::string>& frameTypes() {
  static const std::map<std::string, std::string> types = [] {
    std::map<std::string, std::string> t;
    for (const GridSpec& g : kGrids) t.emplace(g.name, g.valueType);
    return t;
  }();
  return types;
}

std::string where(const openvdb::Coord& c, bool voxel) {
  return fmt::format("{} ({}, {}, {})", voxel ? "voxel" : "tile at", c.x(), c.y(), c.z());
}

template <class GridT, class Valid>
void checkValues(const GridT& grid, const char* name, const std::string& path,
                 const char* expected, Valid&& valid) {
  if (!valid(grid.background())) {
    throw DataError(fmt::format("{}: grid '{}' has background {}, expected {}", path, name,
                                fmt::streamed(grid.background()), expected));
  }
  for (auto it = grid.tree().cbeginValueAll(); it; ++it) {
    if (valid(*it)) continue;
    const openvdb::Coord c = it.getCoord();
    const openvdb::Vec3d w = grid.indexToWorld(c);
    throw DataError(fmt::format("{}: grid '{}' holds {} at {} (world ({:g}, {:g}, {:g})), expected "
                                "{}",
                                path, name, fmt::streamed(*it), where(c, it.isVoxelValue()),
                                w.x(), w.y(), w.z(), expected));
  }
}

}  // namespace

void checkFrameFile(const FileCheck& file, const FrameLimits& limits) {
  const std::uint64_t maxVoxels = limits.maxActiveVoxels ? limits.maxActiveVoxels : defaultMaxVoxels();
  const std::uint64_t maxBytes = limits.maxTreeBytes ? limits.maxTreeBytes : defaultMemoryBudget();
  std::uint64_t bytes = 0;
  for (const auto& [name, type] : frameTypes()) {
    const GridCheck* g = file.find(name);
    if (!g) continue;
    if (g->valueType != type) {
      throw DataError(fmt::format("{}: grid '{}' is a {} grid, expected {}", file.path, name,
                                g->valueType.empty() ? g->gridType : g->valueType, type));
    }
    if (!g->linear) {
      throw DataError(fmt::format("{}: grid '{}' has a frustum transform; clay reads grids with "
                                  "linear transforms",
                                  file.path, name));
    }
    if (g->activeVoxels > maxVoxels) {
      throw RefusedError(fmt::format(
          "{}: grid '{}' has {} active voxels (its tiles counted voxel by voxel), over the "
          "limit of {} (--max-voxels); meshing or sampling it would exhaust memory",
          file.path, name, g->activeVoxels, maxVoxels));
    }
    bytes += g->treeBytes;
  }
  if (bytes > maxBytes) {
    throw RefusedError(fmt::format("{}: its grids would take {:.1f} GB of memory, over the {:.1f} GB "
                                 "allowed (half of this machine's memory)",
                                 file.path, double(bytes) / 1e9, double(maxBytes) / 1e9));
  }
}

void checkFrameValues(const Frame& frame, const std::string& path) {
  const auto finite = [](float v) { return std::isfinite(v); };
  const auto finite3 = [](const openvdb::Vec3s& v) {
    return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
  };
  // An old file's density is read as its field (Frame::legacyDensity): named as stored.
  if (frame.field) {
    checkValues(*frame.field, gridName(frame.legacyDensity ? GridKind::Density : GridKind::Field), path, "a finite value",
                finite);
  }
  if (frame.density) checkValues(*frame.density, gridName(GridKind::Density), path, "a finite value", finite);
  if (frame.surface) checkValues(*frame.surface, gridName(GridKind::Surface), path, "a finite value", finite);
  if (frame.velocity) checkValues(*frame.velocity, gridName(GridKind::Velocity), path, "a finite velocity", finite3);
  if (frame.colour) checkValues(*frame.colour, gridName(GridKind::Colour), path, "a finite colour", finite3);
  if (frame.component) {
    const int named = static_cast<int>(frame.meta.components.size());
    const int count = named > 0 ? named : kMaxUnnamedComponents;
    const std::string expected =
        named > 0 ? fmt::format("-1 or one of the {} components the file names", named)
                  : fmt::format("-1 or a component index below {}", count);
    checkValues(*frame.component, gridName(GridKind::Component), path, expected.c_str(),
                [count](std::int32_t v) { return v >= -1 && v < count; });
  }
}

bool isWholeFrameFile(const std::string& path, const std::vector<std::string>& grids,
                      std::string* why) {
  try {
    const FileCheck file = checkVdbFile(path);
    for (const std::string& name : grids) {
      if (!file.find(name)) {
        if (why) *why = fmt::format("it has no grid '{}'", name);
        return false;
      }
    }
    return true;
  } catch (const Error& e) {
    if (why) *why = e.what();
    return false;
  }
}

}  // namespace clay::frames
