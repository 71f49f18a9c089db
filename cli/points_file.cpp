// SPDX-License-Identifier: Apache-2.0
#include "cli/points_file.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>

#include "core/error.h"
#include "core/source.h"

namespace clay::cli {
namespace {

// Splits `line` into number fields separated by spaces, tabs or commas. Returns false and
// sets `badColumn` (1-based) at the first field that is not a finite number.
bool parseNumbers(const std::string& line, std::vector<double>& out, int& badColumn,
                  std::string& badText) {
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() &&
           (line[i] == ' ' || line[i] == '\t' || line[i] == ',' || line[i] == '\r')) {
      ++i;
    }
    if (i >= line.size() || line[i] == '#') break;
    size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != ',' &&
           line[j] != '\r') {
      ++j;
    }
    const std::string field = line.substr(i, j - i);
    const char* first = field.data() + (field[0] == '+' ? 1 : 0);
    double v = 0.0;
    auto [ptr, ec] = std::from_chars(first, field.data() + field.size(), v);
    if (ec != std::errc() || ptr != field.data() + field.size() || !std::isfinite(v)) {
      badColumn = static_cast<int>(i) + 1;
      badText = field;
      return false;
    }
    out.push_back(v);
    i = j;
  }
  return true;
}

}  // namespace

Vec3 parsePointArgument(const std::string& text) {
  std::vector<double> v;
  int col = 0;
  std::string bad;
  if (!parseNumbers(text, v, col, bad)) {
    throw Error(fmt::format("'{}': '{}' is not a finite number", text, bad));
  }
  if (v.size() != 3) {
    throw Error(fmt::format("'{}': expected three numbers x,y,z, found {}", text, v.size()));
  }
  return Vec3(v[0], v[1], v[2]);
}

std::vector<Vec3> readPointsFile(const std::string& path) {
  // Points files are data, not scripts: as large as the caller likes.
  const SourceText src = SourceText::fromFile(path, UINT64_MAX);
  std::vector<Vec3> points;
  const std::string& text = src.text();
  int lineNo = 0;
  size_t start = 0;
  while (start < text.size()) {
    ++lineNo;
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    std::vector<double> v;
    int col = 0;
    std::string bad;
    if (!parseNumbers(line, v, col, bad)) {
      throw ScriptError({path, lineNo, col}, fmt::format("expected a number, found '{}'", bad),
                        src.lineText(lineNo));
    }
    if (v.empty()) continue;
    if (v.size() != 3) {
      throw ScriptError({path, lineNo, 1},
                        fmt::format("expected three numbers x y z, found {}", v.size()),
                        src.lineText(lineNo));
    }
    points.emplace_back(v[0], v[1], v[2]);
  }
  return points;
}

}  // namespace clay::cli
