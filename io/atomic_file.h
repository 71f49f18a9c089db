// SPDX-License-Identifier: Apache-2.0
// Every file Clay writes is written whole or not at all: the bytes go to a temporary beside
// the target, which is flushed to disk (fsync) and only then renamed over it, so a reader,
// a crash, a full disk or an interrupt leaves the previous file or nothing — never a
// truncated file under the final name.
//
// The temporary `.NAME.clay-PID-XXXXXX` is created with O_CREAT|O_EXCL|O_NOFOLLOW and a
// random suffix (mkstemp), so another user cannot plant a symlink there. A symlink found at
// the target's name is replaced like a file, never followed: another user's
// `d.0001.vdb -> /dev/sda` gets a frame file, not the disk. Only a device or FIFO at the
// name itself (/dev/null; a FIFO no one reads is an error, not a hang), the system's own
// links (/dev/stdout, /proc/self/fd/N) and "-" for stdout are written in place.
#pragma once

#include <cstdint>
#include <memory>
#include <ostream>
#include <string>
#include <string_view>

namespace clay::io {

class AtomicFile {
 public:
  /// Opens the temporary for `path` (or `path` itself when it is a device or FIFO, or a
  /// link under /dev or /proc; "-" is stdout), locked while it is written, and registers it for removal on interrupt
  /// (removeTemporariesNow). Stale temporaries of `path` left by killed runs are removed
  /// first (io/stale_temporaries.h). Throws IoError naming `path` with the OS's reason.
  explicit AtomicFile(std::string path);
  /// Removes the temporary unless commit() succeeded.
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// The target's path, as given.
  const std::string& path() const { return path_; }
  /// Appends bytes. Throws IoError (e.g. "No space left on device") on a short write.
  void write(std::string_view bytes);
  /// A seekable, buffered stream over the file, for writers that take a std::ostream
  /// (OpenVDB). A failed write sets the stream's badbit and is reported by commit().
  std::ostream& stream();
  /// Flushes, fsyncs and closes the file, then renames it over the target (and fsyncs the
  /// directory). Returns the file's size in bytes. Throws IoError, leaving the target as it
  /// was, if any write failed. Precondition: called once.
  std::uintmax_t commit();

 private:
  class Buffer;
  void openInPlace();
  void fail(const std::string& what, int error);
  void discard() noexcept;

  std::string path_;
  std::string temp_;  // empty when writing the target directly
  int fd_ = -1;
  int slot_ = -1;  // in the interrupt table, -1 for none
  bool ownsFd_ = true;
  bool committed_ = false;
  std::unique_ptr<Buffer> buffer_;
  std::unique_ptr<std::ostream> stream_;
};

/// Writes `bytes` to `path` through an AtomicFile; returns the size written.
std::uintmax_t writeFileAtomically(const std::string& path, std::string_view bytes);

/// Unlinks every temporary an AtomicFile has open. Async-signal-safe (reads a fixed table
/// and calls unlink only): for the command line's SIGINT/SIGTERM/SIGHUP handler.
void removeTemporariesNow() noexcept;

/// The prefix of the temporaries this process makes for `path` (".NAME.clay-PID-"), for
/// tests and for finding stale ones.
std::string temporaryPrefixFor(const std::string& path);

}  // namespace clay::io
