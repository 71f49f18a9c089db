// SPDX-License-Identifier: Apache-2.0
// Shared by the libFuzzer targets (fuzz/*_fuzz.cpp): the bundled Dancer as the model the
// animation inputs refer to, and a scratch file for readers that take a path.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/scene.h"
#include "core/scene_builder.h"

namespace clay::fuzz {

/// examples/dancer.model, loaded once (CLAY_SOURCE_DIR at build time).
inline const Scene& dancer() {
  static const Scene scene = loadScene(std::string(CLAY_SOURCE_DIR) + "/examples/dancer.model");
  return scene;
}

/// Writes the input to a file of this process's own in memory (/dev/shm when there is one)
/// and returns its path, for readers that open files themselves.
inline std::string scratchFile(const std::uint8_t* data, std::size_t size, const char* suffix) {
  static const std::string path = [suffix] {
    const char* dir = ::access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
    return std::string(dir) + "/clay-fuzz-" + std::to_string(::getpid()) + suffix;
  }();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (size && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  return path;
}

}  // namespace clay::fuzz
