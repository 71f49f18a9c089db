// SPDX-License-Identifier: Apache-2.0
#include "core/check.h"

#include <fmt/format.h>

#include <string_view>

namespace clay::detail {

namespace {

// The path from the source root ("core/field.cpp"): the part after the last room folder.
std::string_view sourcePath(std::string_view file) {
  size_t best = std::string_view::npos;
  for (std::string_view room : {"/core/", "/anim/", "/io/", "/vdb/", "/render/", "/tet/",
                                "/viewer/", "/cli/", "/python/"}) {
    const size_t at = file.rfind(room);
    if (at != std::string_view::npos && (best == std::string_view::npos || at > best)) best = at;
  }
  return best == std::string_view::npos ? file : file.substr(best + 1);
}

}  // namespace

void checkFailed(const char* condition, const char* file, int line, const std::string& message) {
  throw InternalError(fmt::format("{}:{}: check failed: {}{}{}", sourcePath(file), line,
                                  condition, message.empty() ? "" : ": ", message));
}

}  // namespace clay::detail
