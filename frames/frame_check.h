// SPDX-License-Identifier: Apache-2.0
// What a frame read from a .vdb file is held to, beyond the file's structure
// (frames/file_check.h): the grids clay reads have the right types and linear transforms, fit
// the voxel and memory limits before OpenVDB allocates them, and hold valid values once
// read. Frames from outside are input like scripts.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "frames/file_check.h"
#include "frames/frame.h"

namespace clay::frames {

/// Component indices a "component" grid may hold when the file names no components.
inline constexpr int kMaxUnnamedComponents = 1 << 16;

struct FrameLimits {
  /// Active voxels a grid may hold, its tiles counted voxel by voxel (what meshing and
  /// sampling expand them to); 0: defaultMaxVoxels().
  std::uint64_t maxActiveVoxels = 0;
  /// Memory the grids' trees may take once read; 0: defaultMemoryBudget().
  std::uint64_t maxTreeBytes = 0;
};

/// Checks the frame grids of a checked file before they are read: a grid named as in
/// kGrids (frames/vocabulary.h) must have the type clay reads and a linear transform
/// (DataError otherwise, naming the grid and both types); each must hold at most limits.maxActiveVoxels and
/// all of them at most limits.maxTreeBytes (RefusedError saying what to change).
void checkFrameFile(const FileCheck& file, const FrameLimits& limits);

/// Checks the values of a frame read from `path`: every value (active or not, and the
/// background) of the float grids, of vel and of Cd is finite, and the component grid holds -1 or
/// an index of a named component (below kMaxUnnamedComponents when none are named).
/// Throws DataError naming the grid, the voxel and the value.
void checkFrameValues(const Frame& frame, const std::string& path);

/// Whether `path` is a whole frame file holding each grid of `grids`: its structure checks
/// out (so a truncated or empty leftover of an interrupted run does not). Sets `why` to the
/// reason when not. Never throws for a bad file.
bool isWholeFrameFile(const std::string& path, const std::vector<std::string>& grids,
                      std::string* why);

}  // namespace clay::frames
