// SPDX-License-Identifier: Apache-2.0
// The per-frame progress line `clay bake` writes on stderr, "frame N: ...", N the file
// number. `clay farm` reads it back to follow a chunk (clay._core.FRAME_PROGRESS_PATTERN).
#pragma once

#include <string>
#include <string_view>

namespace clay::pipeline {

/// A regular expression (ECMAScript and Python `re` alike) matching the start of a
/// frame's progress line; group 1 is the file number.
inline constexpr const char* kFrameLinePattern = R"(^frame (-?\d+): )";

/// "frame N: TEXT", the line for file number `fileNumber`.
std::string frameLine(int fileNumber, std::string_view text);

}  // namespace clay::pipeline
