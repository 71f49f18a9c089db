// SPDX-License-Identifier: Apache-2.0
// Point lists for `clay field`: "x,y,z" on the command line, or a text file with one
// "x y z" per line (commas allowed between numbers, `#` comments, blank lines skipped).
#pragma once

#include <string>
#include <vector>

#include "core/math.h"

namespace clay::cli {

/// Parses "x,y,z" (spaces allowed). Throws clay::Error with a message naming `text`.
Vec3 parsePointArgument(const std::string& text);

/// Reads a points file. Throws IoError, or ScriptError at the offending line and column.
std::vector<Vec3> readPointsFile(const std::string& path);

}  // namespace clay::cli
