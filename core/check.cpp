#include "core/check.h"

#include <fmt/format.h>

namespace clay::detail {

void checkFailed(const char* condition, const char* file, int line, const std::string& message) {
  throw InternalError(fmt::format("{}:{}: check failed: {}{}{}", file, line, condition,
                                  message.empty() ? "" : ": ", message));
}

}  // namespace clay::detail
