// SPDX-License-Identifier: Apache-2.0
#include "io/parent_directories.h"

#include <filesystem>
#include <system_error>

namespace clay::io {

void createParentDirectories(const std::string& path) {
  const auto parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
}

}  // namespace clay::io
