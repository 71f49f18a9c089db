// SPDX-License-Identifier: Apache-2.0
#include "frames/byte_reader.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>

#include "core/check.h"
#include "core/error.h"

namespace clay::frames {
namespace {

constexpr std::uint64_t kBufferBytes = 1u << 18;

}  // namespace

ByteReader::ByteReader(const std::string& path) : path_(path) {
  // Non-blocking: opening a FIFO must not wait for a writer (it is then refused below).
  fd_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) throw IoError(fmt::format("cannot read {}: {}", path, std::strerror(errno)));
  struct stat st;
  if (::fstat(fd_, &st) != 0) {
    const int error = errno;
    ::close(fd_);
    throw IoError(fmt::format("cannot read {}: {}", path, std::strerror(error)));
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd_);
    throw IoError(fmt::format("cannot read {}: {}", path,
                              S_ISDIR(st.st_mode) ? "it is a directory" : "not a regular file"));
  }
  size_ = limit_ = static_cast<std::uint64_t>(st.st_size);
  buffer_.resize(kBufferBytes);
}

ByteReader::~ByteReader() {
  if (fd_ >= 0) ::close(fd_);
}

void ByteReader::setLimit(std::uint64_t end) {
  CLAY_CHECK(position_ <= end && end <= size_);
  limit_ = end;
}

void ByteReader::seek(std::uint64_t at, const char* what) {
  if (at > limit_) {
    fail(fmt::format("{} at byte {} lies beyond the end at byte {}", what, at, limit_));
  }
  position_ = at;
}

void ByteReader::fill(std::uint64_t at) {
  bufferStart_ = at;
  bufferBytes_ = 0;
  const std::uint64_t want = std::min<std::uint64_t>(kBufferBytes, size_ - at);
  while (bufferBytes_ < want) {
    const ssize_t n = ::pread(fd_, buffer_.data() + bufferBytes_, want - bufferBytes_,
                              static_cast<off_t>(at + bufferBytes_));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw IoError(fmt::format("cannot read {}: {}", path_, std::strerror(errno)));
    if (n == 0) {
      throw IoError(fmt::format("cannot read {}: it shrank while being read", path_));
    }
    bufferBytes_ += static_cast<std::uint64_t>(n);
  }
}

void ByteReader::read(void* out, std::uint64_t n, const char* what) {
  if (n > remaining()) truncated(what, n);
  char* to = static_cast<char*>(out);
  while (n > 0) {
    if (position_ < bufferStart_ || position_ >= bufferStart_ + bufferBytes_) fill(position_);
    const std::uint64_t offset = position_ - bufferStart_;
    const std::uint64_t take = std::min(n, bufferBytes_ - offset);
    std::memcpy(to, buffer_.data() + offset, take);
    to += take;
    position_ += take;
    n -= take;
  }
}

void ByteReader::skip(std::uint64_t n, const char* what) {
  if (n > remaining()) truncated(what, n);
  position_ += n;
}

std::string ByteReader::string(const char* what, std::uint64_t maxBytes) {
  const auto n = get<std::uint32_t>(what);
  if (n > maxBytes) {
    fail(fmt::format("{} declares {} bytes, more than the {} allowed", what, n, maxBytes));
  }
  std::string out(n, '\0');
  read(out.data(), n, what);
  return out;
}

void ByteReader::fail(const std::string& message) const {
  throw DataError(fmt::format("{}: {} (at byte {})", path_, message, position_));
}

void ByteReader::truncated(const char* what, std::uint64_t n) const {
  const bool fileEnd = limit_ == size_;
  throw DataError(fmt::format(
      "{}: truncated or corrupt: {} needs {} bytes at byte {}, but the {} ends at byte {}",
      path_, what, n, position_, fileEnd ? "file" : "grid", limit_));
}

}  // namespace clay::frames
