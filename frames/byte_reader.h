// SPDX-License-Identifier: Apache-2.0
// Reading a file's bytes with every length checked against what is left before a limit (the
// file's end, or the end a grid declares): the layer under the .vdb file checks, so that no
// size a file declares is believed before the bytes it needs are known to be there.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace clay::frames {

class ByteReader {
 public:
  /// Opens `path` for reading. Throws IoError naming it with the OS's reason (missing,
  /// unreadable, a directory or not a regular file).
  explicit ByteReader(const std::string& path);
  ~ByteReader();
  ByteReader(const ByteReader&) = delete;
  ByteReader& operator=(const ByteReader&) = delete;

  const std::string& path() const { return path_; }
  std::uint64_t size() const { return size_; }
  std::uint64_t position() const { return position_; }
  /// The end reads may not pass (the file's size unless set lower).
  std::uint64_t limit() const { return limit_; }
  std::uint64_t remaining() const { return limit_ - position_; }
  /// Bounds later reads to [position, end). Precondition: position <= end <= size.
  void setLimit(std::uint64_t end);
  /// Moves to byte `at`. Throws DataError if it is beyond the limit.
  void seek(std::uint64_t at, const char* what);

  /// Reads `n` bytes. Throws DataError ("truncated") if fewer than `n` remain.
  void read(void* out, std::uint64_t n, const char* what);
  /// Skips `n` bytes, same check.
  void skip(std::uint64_t n, const char* what);
  template <class T>
  T get(const char* what) {
    T value;
    read(&value, sizeof(T), what);
    return value;
  }
  /// A string as OpenVDB stores it (32-bit length, then the bytes), at most `maxBytes`.
  std::string string(const char* what, std::uint64_t maxBytes);

  /// Throws DataError "PATH: MESSAGE (at byte N)".
  [[noreturn]] void fail(const std::string& message) const;
  /// Throws DataError "PATH: truncated: WHAT needs N bytes at byte P, but ..." .
  [[noreturn]] void truncated(const char* what, std::uint64_t n) const;

 private:
  void fill(std::uint64_t at);

  std::string path_;
  int fd_ = -1;
  std::uint64_t size_ = 0, limit_ = 0, position_ = 0;
  std::vector<char> buffer_;
  std::uint64_t bufferStart_ = 0, bufferBytes_ = 0;  // what buffer_ holds of the file
};

}  // namespace clay::frames
