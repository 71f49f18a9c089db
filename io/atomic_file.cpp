// SPDX-License-Identifier: Apache-2.0
#include "io/atomic_file.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <streambuf>
#include <vector>

#include "core/check.h"
#include "core/error.h"
#include "io/stale_temporaries.h"

namespace clay::io {
namespace {

// The temporaries open now, readable from a signal handler: a slot is Free, being Filled by
// its owner, or Ready (its path complete). Only Ready slots are unlinked.
enum SlotState : int { kFree = 0, kFilling = 1, kReady = 2 };
constexpr size_t kSlots = 16;
constexpr size_t kPathBytes = 4096;
struct Slot {
  std::atomic<int> state{kFree};
  char path[kPathBytes];
};
std::array<Slot, kSlots> gSlots;

int registerTemporary(const std::string& path) {
  if (path.size() >= kPathBytes) return -1;
  for (size_t i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (gSlots[i].state.compare_exchange_strong(expected, kFilling)) {
      std::memcpy(gSlots[i].path, path.c_str(), path.size() + 1);
      gSlots[i].state.store(kReady, std::memory_order_release);
      return static_cast<int>(i);
    }
  }
  return -1;  // more open at once than the table holds: still removed on error, not on signal
}

void unregisterTemporary(int slot) {
  if (slot >= 0) gSlots[slot].state.store(kFree, std::memory_order_release);
}

// Files are created as open(2) with mode 0666 would make them; mkstemp makes them 0600.
mode_t creationMode() {
  static std::once_flag once;
  static mode_t mode = 0644;
  std::call_once(once, [] {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode = static_cast<mode_t>(0666 & ~mask);
  });
  return mode;
}

std::string reason(int error) {
  return std::strerror(error);
}

}  // namespace

// A buffered, seekable streambuf over a file descriptor that remembers the first error.
class AtomicFile::Buffer : public std::streambuf {
 public:
  explicit Buffer(int fd) : fd_(fd), data_(1u << 20) { setp(data_.data(), data_.data() + data_.size()); }
  int error() const { return error_; }
  /// Writes out what is buffered; false (with error() set) on failure.
  bool drain() {
    const char* p = pbase();
    while (p < pptr() && error_ == 0) {
      const ssize_t n = ::write(fd_, p, static_cast<size_t>(pptr() - p));
      if (n < 0) {
        if (errno == EINTR) continue;
        error_ = errno;
      } else {
        p += n;
      }
    }
    setp(data_.data(), data_.data() + data_.size());
    return error_ == 0;
  }

 protected:
  int_type overflow(int_type c) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return drain() ? 0 : -1; }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    std::streamsize done = 0;
    while (done < n) {
      if (pptr() == epptr() && !drain()) return done;
      const std::streamsize room = std::min<std::streamsize>(epptr() - pptr(), n - done);
      std::memcpy(pptr(), s + done, static_cast<size_t>(room));
      pbump(static_cast<int>(room));
      done += room;
    }
    return done;
  }
  pos_type seekoff(off_type off, std::ios_base::seekdir dir, std::ios_base::openmode) override {
    if (!drain()) return pos_type(off_type(-1));
    const int whence = dir == std::ios_base::beg ? SEEK_SET
                       : dir == std::ios_base::cur ? SEEK_CUR
                                                   : SEEK_END;
    const off_t at = ::lseek(fd_, static_cast<off_t>(off), whence);
    if (at < 0) {
      error_ = errno;
      return pos_type(off_type(-1));
    }
    return pos_type(static_cast<off_type>(at));
  }
  pos_type seekpos(pos_type pos, std::ios_base::openmode which) override {
    return seekoff(off_type(pos), std::ios_base::beg, which);
  }

 private:
  int fd_;
  int error_ = 0;
  std::vector<char> data_;
};

std::string temporaryPrefixFor(const std::string& path) {
  const std::filesystem::path target(path);
  return (target.parent_path() /
          fmt::format(".{}.clay-{}-", temporaryStem(target.filename().string()), ::getpid()))
      .string();
}

namespace {

// The system's own links to devices and descriptors (/dev/stdout, /dev/fd/N,
// /proc/self/fd/N): named on purpose, in directories no user can plant a link in.
bool systemLink(const std::string& path) {
  return path.rfind("/dev/", 0) == 0 || path.rfind("/proc/", 0) == 0;
}

}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  if (path_ == "-") {
    fd_ = STDOUT_FILENO;
    ownsFd_ = false;
  } else if (struct stat st; ::lstat(path_.c_str(), &st) == 0 && !S_ISREG(st.st_mode) &&
                             (!S_ISLNK(st.st_mode) || systemLink(path_))) {
    // A device or FIFO at the name itself (only root makes device nodes), or a system link:
    // written in place. A link found anywhere else is replaced below like any file, never
    // followed, so a link planted at an output name cannot send the bytes elsewhere.
    openInPlace();
  } else {
    reportStaleTemporaries(path_);  // of this target, left by a killed run
    std::string name = temporaryPrefixFor(path_) + "XXXXXX";
    fd_ = ::mkostemp(name.data(), O_CLOEXEC);
    if (fd_ < 0) throw IoError(fmt::format("cannot write {}: {}", path_, reason(errno)));
    // Held while writing: a later run takes an unlocked temporary for a killed writer's.
    ::flock(fd_, LOCK_EX | LOCK_NB);
    temp_ = std::move(name);
    slot_ = registerTemporary(temp_);
    if (::fchmod(fd_, creationMode()) != 0) fail("cannot set its permissions", errno);
  }
  buffer_ = std::make_unique<Buffer>(fd_);
  stream_ = std::make_unique<std::ostream>(buffer_.get());
}

void AtomicFile::openInPlace() {
  struct stat st;
  const bool known = ::stat(path_.c_str(), &st) == 0;
  if (known && S_ISDIR(st.st_mode)) {
    throw IoError(fmt::format("cannot write {}: it is a directory", path_));
  }
  // Non-blocking, so that a FIFO nobody reads is an error (ENXIO) instead of a hang; the
  // writes themselves then block as usual.
  fd_ = ::open(path_.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0 && errno == ENXIO && known && S_ISFIFO(st.st_mode)) {
    throw IoError(fmt::format("cannot write {}: a FIFO that no process is reading", path_));
  }
  if (fd_ < 0) throw IoError(fmt::format("cannot write {}: {}", path_, reason(errno)));
  const int flags = ::fcntl(fd_, F_GETFL);
  if (flags >= 0) ::fcntl(fd_, F_SETFL, flags & ~O_NONBLOCK);
}

AtomicFile::~AtomicFile() {
  if (!committed_) discard();
}

void AtomicFile::discard() noexcept {
  if (fd_ >= 0 && ownsFd_) ::close(fd_);
  fd_ = -1;
  if (!temp_.empty()) {
    ::unlink(temp_.c_str());
    unregisterTemporary(slot_);
    temp_.clear();
  }
}

void AtomicFile::fail(const std::string& what, int error) {
  discard();
  throw IoError(fmt::format("cannot write {}: {}{}", path_, what.empty() ? "" : what + ": ",
                            reason(error)));
}

void AtomicFile::write(std::string_view bytes) {
  CLAY_CHECK(!committed_ && fd_ >= 0);
  stream_->write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (buffer_->error() != 0) fail("", buffer_->error());
}

std::ostream& AtomicFile::stream() {
  CLAY_CHECK(!committed_ && fd_ >= 0);
  return *stream_;
}

std::uintmax_t AtomicFile::commit() {
  CLAY_CHECK(!committed_ && fd_ >= 0);
  if (!buffer_->drain() || stream_->bad()) fail("", buffer_->error() ? buffer_->error() : EIO);
  struct stat st;
  if (::fstat(fd_, &st) != 0) fail("", errno);
  // Devices and pipes cannot be synced (EINVAL): only a regular file's data must reach disk.
  if (::fsync(fd_) != 0 && (!temp_.empty() || (errno != EINVAL && errno != EROFS))) {
    fail("", errno);
  }
  if (ownsFd_ && ::close(fd_) != 0) {
    fd_ = -1;
    fail("", errno);
  }
  fd_ = -1;
  if (!temp_.empty()) {
    if (::rename(temp_.c_str(), path_.c_str()) != 0) fail("", errno);
    unregisterTemporary(slot_);
    temp_.clear();
    // The rename itself reaches disk with the directory.
    const auto dir = std::filesystem::path(path_).parent_path();
    const int dfd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd >= 0) {
      ::fsync(dfd);
      ::close(dfd);
    }
  }
  committed_ = true;
  return static_cast<std::uintmax_t>(st.st_size);
}

std::uintmax_t writeFileAtomically(const std::string& path, std::string_view bytes) {
  AtomicFile file(path);
  file.write(bytes);
  return file.commit();
}

void removeTemporariesNow() noexcept {
  for (Slot& s : gSlots) {
    if (s.state.load(std::memory_order_acquire) == kReady) ::unlink(s.path);
  }
}

}  // namespace clay::io
