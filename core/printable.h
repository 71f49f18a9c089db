// SPDX-License-Identifier: Apache-2.0
// Text from files made safe to show on a terminal.
#pragma once

#include <string>
#include <string_view>

namespace clay {

/// `text` safe to print to a terminal: control characters (C0, DEL and C1) and bytes that
/// are not UTF-8 become escapes (\n, \t, \xNN, \u0080); valid UTF-8 passes unchanged. For
/// names and metadata read from files, which may hold escape sequences.
std::string printable(std::string_view text);

}  // namespace clay
