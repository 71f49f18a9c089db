// SPDX-License-Identifier: Apache-2.0
// Writing a frame's grids as a `.vdb` file that Houdini, Blender and OpenVDB's tools read:
// named grids with their classes, metadata saying what made them, Blosc compression, and
// an atomic replace (io/atomic_file.h) so an interrupted bake never leaves a truncated file.
#pragma once

#include <cstdint>
#include <string>

#include "frames/frame.h"

namespace clay::frames {

struct WriteOptions {
  bool half = false;     ///< Save float grids as 16-bit halves.
  bool compress = true;  ///< Blosc (zip if OpenVDB was built without Blosc).
};

/// Writes the frame's non-null grids and its metadata to `path`, whole or not at all.
/// Returns the file's size in bytes. Throws IoError with the path and the reason.
std::uintmax_t writeFrame(const std::string& path, const Frame& frame, const WriteOptions& options);

}  // namespace clay::frames
