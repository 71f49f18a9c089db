// SPDX-License-Identifier: Apache-2.0
#include "pipeline/progress_line.h"

#include <fmt/format.h>

namespace clay::pipeline {

std::string frameLine(int fileNumber, std::string_view text) {
  return fmt::format("frame {}: {}", fileNumber, text);
}

}  // namespace clay::pipeline
