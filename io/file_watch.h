// SPDX-License-Identifier: Apache-2.0
// Files watched for changes, for the live authoring loop (`clay view --watch`): inotify on
// each file's directory rather than on the file, so that editors which save by writing a
// new file and renaming it over the old one (vim, emacs, most IDEs) are seen as well as
// those that write in place, and a file deleted and made again is still watched. Bursts of
// events (a save is often several writes, or a write then a rename) are debounced: a file
// is reported once nothing has happened to it for the debounce interval.
#pragma once

#include <chrono>
#include <map>
#include <string>
#include <vector>

namespace clay::io {

class FileWatch {
 public:
  /// Watches `paths` (files; they need not exist, their directories must). Throws IoError
  /// naming the directory when it cannot be watched (missing, unreadable, inotify limits).
  explicit FileWatch(const std::vector<std::string>& paths,
                     std::chrono::milliseconds debounce = std::chrono::milliseconds(40));
  ~FileWatch();
  FileWatch(const FileWatch&) = delete;
  FileWatch& operator=(const FileWatch&) = delete;

  /// The watched paths (as given) that were written, replaced, created, deleted or touched
  /// and have then been quiet for the debounce interval, each once; empty when there are
  /// none by `timeout` (0: do not wait). Throws IoError if inotify fails.
  std::vector<std::string> poll(std::chrono::milliseconds timeout = std::chrono::milliseconds(0));

 private:
  using Clock = std::chrono::steady_clock;
  void drain();  // reads every queued event into pending_

  int fd_ = -1;
  std::chrono::milliseconds debounce_;
  std::map<int, std::string> dirs_;                   // watch descriptor -> directory
  std::map<std::string, std::string> watched_;        // directory/name -> path as given
  std::map<std::string, Clock::time_point> pending_;  // path as given -> its last event
};

}  // namespace clay::io
