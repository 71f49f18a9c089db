// SPDX-License-Identifier: Apache-2.0
#include "anim/json_lines.h"

#include <fmt/format.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/source.h"
#include "core/suggest.h"

namespace clay::anim {
namespace {

// --- Finding a path in text nlohmann has parsed, so it is well-formed JSON. ---
size_t skipSpace(const std::string& s, size_t i) {
  while (i < s.size() && std::strchr(" \t\r\n", s[i]) != nullptr && s[i] != '\0') ++i;
  return i;
}
size_t skipString(const std::string& s, size_t i) {  // s[i] == '"'
  for (++i; i < s.size(); ++i) {
    if (s[i] == '\\') {
      ++i;
    } else if (s[i] == '"') {
      return i + 1;
    }
  }
  return s.size();
}
// Iterative, so deeply nested junk costs no stack.
size_t skipValue(const std::string& s, size_t i) {
  if (i >= s.size()) return i;
  if (s[i] == '"') return skipString(s, i);
  if (s[i] != '{' && s[i] != '[') {
    while (i < s.size() && std::strchr(",]} \t\r\n", s[i]) == nullptr) ++i;
    return i;
  }
  size_t depth = 0;
  while (i < s.size()) {
    const char c = s[i];
    if (c == '"') {
      i = skipString(s, i);
      continue;
    }
    if (c == '{' || c == '[') ++depth;
    if ((c == '}' || c == ']') && --depth == 0) return i + 1;
    ++i;
  }
  return i;
}
// Byte offset of what `path` leads to: a key's opening quote (of its last occurrence, the
// one nlohmann keeps), or an array element's first byte; npos if not found.
size_t locate(const std::string& s, const JsonPath& path) {
  size_t pos = s.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  pos = skipSpace(s, pos);
  for (size_t k = 0; k < path.size(); ++k) {
    const bool last = k + 1 == path.size();
    if (pos >= s.size()) return std::string::npos;
    if (path[k].isKey) {
      if (s[pos] != '{') return std::string::npos;
      size_t found = std::string::npos, value = 0;
      for (pos = skipSpace(s, pos + 1); pos < s.size() && s[pos] == '"';) {
        const size_t keyAt = pos;
        pos = skipString(s, pos);
        // Keys written with escapes do not match: the error is then shown at column 1.
        const bool match = s.compare(keyAt + 1, pos - keyAt - 2, path[k].key) == 0;
        pos = skipSpace(s, pos);
        if (pos >= s.size() || s[pos] != ':') return std::string::npos;
        pos = skipSpace(s, pos + 1);
        if (match) found = keyAt, value = pos;
        pos = skipSpace(s, skipValue(s, pos));
        if (pos >= s.size() || s[pos] != ',') break;
        pos = skipSpace(s, pos + 1);
      }
      if (found == std::string::npos || last) return found;
      pos = value;
    } else {
      if (s[pos] != '[') return std::string::npos;
      pos = skipSpace(s, pos + 1);
      for (size_t n = 0; n < path[k].index; ++n) {
        pos = skipSpace(s, skipValue(s, pos));
        if (pos >= s.size() || s[pos] != ',') return std::string::npos;
        pos = skipSpace(s, pos + 1);
      }
      if (last) return pos;
    }
  }
  return pos;
}

std::string describe(const Json& v) {
  if (v.is_string()) return fmt::format("the string \"{}\"", printable(v.get<std::string>()));
  if (v.is_array()) return fmt::format("an array of {} element(s)", v.size());
  if (v.is_object()) return "an object";
  return v.is_binary() ? "a binary value" : v.dump();  // numbers, true, false, null
}

std::string quotedList(const std::vector<std::string>& words) {
  std::string out;
  for (size_t i = 0; i < words.size(); ++i) {
    if (i > 0) out += i + 1 == words.size() ? " or " : ", ";
    out += "\"" + words[i] + "\"";
  }
  return out;
}

const char* signText(Sign sign) {
  return sign == Sign::Positive  ? "a positive number"
         : sign == Sign::NonZero ? "a non-zero number"
                                 : "a non-negative number";
}

std::string quote(const char* k) {
  return fmt::format("\"{}\"", k);
}

}  // namespace

std::string printable(std::string_view text, size_t maxBytes) {
  std::string out(text.substr(0, maxBytes));
  if (text.size() > maxBytes) {
    while (!out.empty() && (static_cast<unsigned char>(out.back()) & 0xC0) == 0x80) out.pop_back();
    if (!out.empty() && static_cast<unsigned char>(out.back()) >= 0xC0) out.pop_back();
    out += "...";
  }
  for (char& c : out) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  }
  return out;
}

std::string nearestOf(const std::string& word, const std::vector<std::string>& words) {
  const auto near = nearestName(word, words);
  return near ? fmt::format("; did you mean \"{}\"?", *near)
              : fmt::format(" (expected {})", quotedList(words));
}

bool isBlankLine(const std::string& line) {
  return line.find_first_not_of(" \t") == std::string::npos;
}

// --- LineCheck ---

void LineCheck::failAt(size_t offset, const std::string& message) const {
  const int column = static_cast<int>(std::min<size_t>(offset, text_.size()) + 1);
  throw ScriptError({file_, line_, column}, message, SourceText(file_, text_).lineText(1));
}

void LineCheck::fail(const JsonPath& at, const std::string& message) const {
  const size_t offset = locate(text_, at);
  failAt(offset == std::string::npos ? 0 : offset, message);
}

void LineCheck::wrong(const Json& v, const JsonPath& at, std::string_view name,
                      std::string_view expected) const {
  fail(at, fmt::format("expected {} to be {}, found {}", name, expected, describe(v)));
}

Json LineCheck::parse(const JsonLinesFormat& format) const {
  if (const void* nul = std::memchr(text_.data(), '\0', text_.size())) {
    failAt(static_cast<size_t>(static_cast<const char*>(nul) - text_.data()),
           fmt::format("invalid JSON: a NUL byte ({} is text, one JSON object per line)",
                       format.name));
  }
  try {
    return Json::parse(text_);
  } catch (const Json::parse_error& e) {
    if (e.byte > text_.size()) {
      failAt(text_.size(), "invalid JSON: the line ends inside a value (is the file truncated?)");
    }
    // nlohmann's "[json.exception...] parse error at line 1, column 9: syntax error ...;
    // last read: '...'; expected ...": keep the middle, the caret shows what was read.
    std::string what = e.what();
    const size_t colon = what.find(": ", what.find("column "));
    if (colon != std::string::npos) what = what.substr(colon + 2);
    const size_t lastRead = what.find("; last read: ");
    if (lastRead != std::string::npos) {
      const size_t next = what.find("; expected", lastRead);
      what = what.substr(0, lastRead) + (next == std::string::npos ? "" : what.substr(next));
    }
    failAt(e.byte > 0 ? e.byte - 1 : 0, "invalid JSON: " + printable(what, 200));
  } catch (const Json::exception& e) {
    // Number overflow (1e999) carries no position: find the number it quotes.
    const std::string what = e.what();
    const size_t q = what.find('\'');
    const size_t at =
        q == std::string::npos ? q : text_.find(what.substr(q + 1, what.rfind('\'') - q - 1));
    failAt(at == std::string::npos ? 0 : at,
           "invalid JSON: a number too large for a double (at most about 1.8e308)");
  }
}

const std::string& LineCheck::string(const Json& v, const JsonPath& at,
                                     std::string_view name) const {
  if (!v.is_string()) wrong(v, at, name, "a string");
  return v.get_ref<const std::string&>();
}

int LineCheck::integer(const Json& v, const JsonPath& at, std::string_view name, int min,
                       int max) const {
  const char* kind = min == 0 ? "a non-negative integer" : "an integer";
  if (!v.is_number_integer()) wrong(v, at, name, kind);
  // nlohmann keeps non-negative integers unsigned, negative ones signed.
  const bool isUnsigned = v.is_number_unsigned();
  const std::int64_t n = isUnsigned ? 0 : v.get<std::int64_t>();
  if (min == 0 && !isUnsigned && n < 0) wrong(v, at, name, kind);
  if (isUnsigned ? v.get<std::uint64_t>() > static_cast<std::uint64_t>(max) : n < min || n > max) {
    wrong(v, at, name, fmt::format("an integer from {} to {}", min, max));
  }
  return isUnsigned ? static_cast<int>(v.get<std::uint64_t>()) : static_cast<int>(n);
}

double LineCheck::number(const Json& v, const JsonPath& at, std::string_view name,
                         Sign sign) const {
  const double x = v.is_number() ? v.get<double>() : std::nan("");
  const bool ok = sign == Sign::Positive ? x > 0.0 : sign == Sign::NonZero ? x != 0.0 : x >= 0.0;
  if (!std::isfinite(x) || !ok) wrong(v, at, name, signText(sign));
  return x;
}

Vec3 LineCheck::vector(const Json& v, const JsonPath& at, std::string_view name) const {
  if (!v.is_array() || v.size() != 3) wrong(v, at, name, "[x, y, z]");
  Vec3 p;
  for (size_t i = 0; i < 3; ++i) {
    if (!v[i].is_number()) wrong(v[i], at, fmt::format("{}[{}]", name, i), "a number");
    p[static_cast<Eigen::Index>(i)] = v[i].get<double>();
  }
  return p;
}

// --- Fields ---

Fields::Fields(const LineCheck& check, const Json& obj, JsonPath at, std::string where,
               const std::vector<std::string>& keys, std::string_view example)
    : check_(check), obj_(obj), at_(std::move(at)), where_(std::move(where)) {
  if (!obj.is_object()) check.wrong(obj, at_, where_, fmt::format("an object {}", example));
  for (const auto& entry : obj.items()) {
    if (std::find(keys.begin(), keys.end(), entry.key()) != keys.end()) continue;
    check.fail(at_ + atKey(entry.key()),
               fmt::format("unknown key \"{}\" in {}{}", printable(entry.key()), where_,
                           nearestOf(entry.key(), keys)));
  }
}

bool Fields::has(const char* k) const {
  return obj_.contains(k);
}

const std::string& Fields::string(const char* k) const {
  return check_.string(need(k, "a string"), at(k), quote(k));
}

int Fields::integer(const char* k, int min, int max) const {
  return check_.integer(need(k, min == 0 ? "a non-negative integer" : "an integer"), at(k),
                        quote(k), min, max);
}

double Fields::number(const char* k, Sign sign) const {
  return check_.number(need(k, signText(sign)), at(k), quote(k), sign);
}

Vec3 Fields::vector(const char* k) const {
  return check_.vector(need(k, "[x, y, z]"), at(k), quote(k));
}

const Json& Fields::need(const char* k, std::string_view expected) const {
  const auto it = obj_.find(k);
  if (it == obj_.end()) {
    check_.fail(at_, fmt::format("expected \"{}\" ({}) in {}", k, expected, where_));
  }
  return *it;
}

// --- LineReader ---

LineReader::LineReader(const std::string& path, const JsonLinesFormat& format)
    : path_(path), format_(format), in_(path, std::ios::binary) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw IoError(fmt::format("{}: is a directory, not {}", path, format_.name));
  }
  if (!in_) throw IoError(fmt::format("{}: cannot open file for reading", path));
}

bool LineReader::next(std::string& line, std::uint64_t& offset) {
  line.clear();
  offset = offset_;
  const std::uint64_t maxBytes = format_.maxLineMiB << 20;
  bool any = false;
  while (true) {
    if (at_ == size_ && !fill()) break;
    any = true;
    const char* begin = buffer_.data() + at_;
    const auto* nl = static_cast<const char*>(std::memchr(begin, '\n', size_ - at_));
    const size_t n = nl ? static_cast<size_t>(nl - begin) : size_ - at_;
    if (line.size() + n > maxBytes) {
      throw ScriptError({path_, lineNumber_ + 1, 1},
                        fmt::format("line is longer than {} MiB (a line holds {})",
                                    format_.maxLineMiB, format_.lineHolds),
                        SourceText(path_, line.substr(0, 200)).lineText(1));
    }
    line.append(begin, n);
    at_ += n + (nl ? 1 : 0);
    offset_ += n + (nl ? 1 : 0);
    if (nl) break;
  }
  if (!any) return false;
  if (lineNumber_ == INT_MAX) throw ScriptError({path_, INT_MAX, 1}, "too many lines", "");
  ++lineNumber_;
  length_ = line.size();
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return true;
}

bool LineReader::fill() {
  in_.read(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
  if (in_.bad()) throw IoError(fmt::format("{}: read error", path_));
  size_ = static_cast<size_t>(in_.gcount());
  at_ = 0;
  return size_ > 0;
}

}  // namespace clay::anim
