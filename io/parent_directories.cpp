// SPDX-License-Identifier: Apache-2.0
#include "io/parent_directories.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "core/error.h"

namespace clay::io {

void createParentDirectories(const std::string& path) {
  const auto parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
}

void prepareOutput(const std::string& path) {
  if (path == "-") return;
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(path, ec) && !fs::is_regular_file(path, ec) && !fs::is_directory(path, ec)) {
    return;  // a device or FIFO, written in place (io/atomic_file.h)
  }
  const fs::path parent = fs::path(path).parent_path();
  const fs::path dir = parent.empty() ? fs::path(".") : parent;
  if (!parent.empty() && !fs::create_directories(parent, ec) && ec) {
    throw IoError(fmt::format("cannot write {}: cannot make directory {}: {}", path,
                              parent.string(), ec.message()));
  }
  if (!fs::is_directory(dir, ec)) {
    throw IoError(fmt::format("cannot write {}: {} is not a directory", path, dir.string()));
  }
  if (::access(dir.c_str(), W_OK | X_OK) != 0) {
    throw IoError(fmt::format("cannot write {}: {}", path, std::strerror(errno)));
  }
}

}  // namespace clay::io
