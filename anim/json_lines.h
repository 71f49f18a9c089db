// SPDX-License-Identifier: Apache-2.0
// Checked reading of JSON Lines files (one JSON value per line) with file:line:column
// diagnostics. LineReader splits a file into lines; LineCheck and Fields check the JSON of
// one line and throw ScriptError at the column where the offending key or element is
// written, so a user can fix a file that a tool wrote without counting bytes. What the
// lines mean is up to the format built on top (motion_cache.cpp).
#pragma once

#include <climits>

#include <array>
#include <cstdint>
#include <fstream>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/math.h"

namespace clay::anim {

using Json = nlohmann::json;

/// How a JSON Lines format is called in messages, and how long its lines may be.
struct JsonLinesFormat {
  /// With its article, as in "x: is a directory, not a motion cache".
  std::string_view name;
  /// What one line holds, to explain the length limit ("one frame's primitives").
  std::string_view lineHolds;
  /// The longest line accepted, in MiB. The limit keeps a file without newlines (binary
  /// junk) from being read into memory whole.
  std::uint64_t maxLineMiB = 0;
};

/// One step of a path into a line's JSON value: a key of an object or an index of an array.
/// Paths exist only to find where the offending part of a line is written.
struct JsonStep {
  bool isKey = true;
  std::string key;
  size_t index = 0;
};
using JsonPath = std::vector<JsonStep>;
inline JsonStep atKey(std::string k) {
  return {true, std::move(k), 0};
}
inline JsonStep atItem(size_t i) {
  return {false, {}, i};
}
inline JsonPath operator+(JsonPath p, JsonStep s) {
  p.push_back(std::move(s));
  return p;
}

/// `text` from a file, made safe to quote in a message: cut to at most `maxBytes` bytes
/// (at a UTF-8 character boundary, then "..."), control characters shown as '?'.
std::string printable(std::string_view text, size_t maxBytes = 64);

/// "; did you mean \"x\"?" for the candidate nearest to `word`, else " (expected \"a\",
/// \"b\" or \"c\")" listing all `words`: the tail of an "unknown key/name" message.
std::string nearestOf(const std::string& word, const std::vector<std::string>& words);

/// True if `line` holds nothing but spaces and tabs.
bool isBlankLine(const std::string& line);

/// What a number must be, for LineCheck::number.
enum class Sign { Positive, NonZero, NonNegative };

/// Checks the JSON of one line and throws ScriptError located in it. In the checks, `name`
/// is how the value is called in messages ("\"radius\"", "changed[2][0]") and `at` is the
/// path to where it is written in the line.
class LineCheck {
 public:
  /// `file` names the file in diagnostics; `line` is the 1-based line number and `text` the
  /// line without its newline. Both strings are referenced and must outlive the check.
  LineCheck(const std::string& file, int line, const std::string& text)
      : file_(file), line_(line), text_(text) {}

  /// Throws ScriptError at byte `offset` of the line (clamped to its end).
  [[noreturn]] void failAt(size_t offset, const std::string& message) const;
  /// Throws ScriptError where `at` is written: a key's opening quote or an element's first
  /// byte; column 1 if the path cannot be found in the text. The line must have parsed.
  [[noreturn]] void fail(const JsonPath& at, const std::string& message) const;
  /// Throws "expected <name> to be <expected>, found <what v is>" at `at`.
  [[noreturn]] void wrong(const Json& v, const JsonPath& at, std::string_view name,
                          std::string_view expected) const;

  /// The line's JSON value. Throws ScriptError "invalid JSON: ..." at the first bad byte;
  /// `format` names the file's kind in the message about a NUL byte.
  Json parse(const JsonLinesFormat& format) const;

  /// `v` if it is a string.
  const std::string& string(const Json& v, const JsonPath& at, std::string_view name) const;
  /// `v` if it is an integer from `min` to `max`. `min` is 0 (a non-negative integer) or
  /// negative: the messages word a positive minimum wrongly.
  int integer(const Json& v, const JsonPath& at, std::string_view name, int min,
              int max = INT_MAX) const;
  /// `v` if it is a finite number of the sign `sign`.
  double number(const Json& v, const JsonPath& at, std::string_view name, Sign sign) const;
  /// `v` if it is an array of 3 numbers, [x, y, z].
  Vec3 vector(const Json& v, const JsonPath& at, std::string_view name) const;

 private:
  const std::string& file_;
  int line_;
  const std::string& text_;
};

/// The keys of one JSON object of a line: checks each by name, locating errors at the key.
class Fields {
 public:
  /// Checks that `obj`, written at `at`, is an object with none but `keys`: otherwise fails
  /// with `example` (how such an object looks) or with the unknown key, calling the object
  /// `where` ("the header line", "primitives[3]"). `check` and `obj` are referenced and
  /// must outlive the Fields.
  Fields(const LineCheck& check, const Json& obj, JsonPath at, std::string where,
         const std::vector<std::string>& keys, std::string_view example);

  bool has(const char* k) const;
  /// Where key `k` is written (its opening quote).
  JsonPath at(const char* k) const { return at_ + atKey(k); }
  /// Where the object is written (its '{').
  const JsonPath& at() const { return at_; }
  const std::string& where() const { return where_; }
  /// The value of key `k`, checked as LineCheck's checks of the same name do. A missing
  /// key fails like need.
  const std::string& string(const char* k) const;
  int integer(const char* k, int min, int max = INT_MAX) const;
  double number(const char* k, Sign sign) const;
  Vec3 vector(const char* k) const;
  /// The value of key `k`; if it is missing, fails at the object with "expected \"k\"
  /// (<expected>) in <where>".
  const Json& need(const char* k, std::string_view expected) const;

 private:
  const LineCheck& check_;
  const Json& obj_;
  JsonPath at_;
  std::string where_;
};

/// Reads a file line by line, counting lines and byte offsets, so that a format can index
/// its lines and re-read one later by its byte range.
class LineReader {
 public:
  /// Opens `path`. Throws IoError if it is a directory or cannot be opened.
  LineReader(const std::string& path, const JsonLinesFormat& format);

  /// The next line without its '\n' (and '\r') into `line`, and its byte offset in the file
  /// into `offset`; false at the end of the file. Throws ScriptError for a line longer
  /// than the format allows or past line INT_MAX, IoError for a read error.
  bool next(std::string& line, std::uint64_t& offset);
  /// The 1-based number of the last line `next` returned; 0 before the first.
  int lineNumber() const { return lineNumber_; }
  /// The byte length of the last line `next` returned, without its '\n' but with a '\r'
  /// before it, as it is to be re-read from the file.
  std::uint64_t length() const { return length_; }

 private:
  bool fill();

  std::string path_;
  JsonLinesFormat format_;
  std::ifstream in_;
  std::array<char, 1 << 16> buffer_{};
  size_t size_ = 0, at_ = 0;
  std::uint64_t offset_ = 0, length_ = 0;
  int lineNumber_ = 0;
};

}  // namespace clay::anim
