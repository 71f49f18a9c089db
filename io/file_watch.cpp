// SPDX-License-Identifier: Apache-2.0
#include "io/file_watch.h"

#include <fmt/format.h>
#include <poll.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "core/error.h"

namespace clay::io {
namespace {

namespace fs = std::filesystem;

// Everything a save can be: written in place (modify, close), renamed over, made anew,
// deleted, moved away, touched.
constexpr std::uint32_t kEvents =
    IN_MODIFY | IN_CLOSE_WRITE | IN_MOVED_TO | IN_MOVED_FROM | IN_CREATE | IN_DELETE | IN_ATTRIB;

// The directory (resolved, so that two spellings of one agree) and the file's name.
std::pair<std::string, std::string> splitPath(const std::string& path) {
  const fs::path p = fs::absolute(fs::path(path));
  std::error_code ec;
  const fs::path dir = fs::canonical(p.parent_path(), ec);
  if (ec) throw IoError(fmt::format("{}: cannot watch its directory: {}", path, ec.message()));
  return {dir.string(), p.filename().string()};
}

}  // namespace

FileWatch::FileWatch(const std::vector<std::string>& paths, std::chrono::milliseconds debounce)
    : debounce_(debounce) {
  fd_ = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  if (fd_ < 0) throw IoError(fmt::format("cannot watch files: {}", std::strerror(errno)));
  std::map<std::string, int> byDir;
  for (const std::string& path : paths) {
    const auto [dir, name] = splitPath(path);
    if (!byDir.count(dir)) {
      const int wd = inotify_add_watch(fd_, dir.c_str(), kEvents);
      if (wd < 0) {
        const int err = errno;
        ::close(fd_);
        throw IoError(fmt::format("{}: cannot watch: {}", dir, std::strerror(err)));
      }
      byDir[dir] = wd;
      dirs_[wd] = dir;
    }
    watched_[dir + "/" + name] = path;
  }
}

FileWatch::~FileWatch() {
  if (fd_ >= 0) ::close(fd_);
}

void FileWatch::drain() {
  alignas(inotify_event) char buffer[16384];
  for (;;) {
    const ssize_t n = ::read(fd_, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno == EAGAIN) return;
    if (n <= 0) throw IoError(fmt::format("watching files: {}", std::strerror(errno)));
    const auto now = Clock::now();
    for (ssize_t at = 0; at < n;) {
      const auto* e = reinterpret_cast<const inotify_event*>(buffer + at);
      at += ssize_t(sizeof(inotify_event) + e->len);
      const auto dir = dirs_.find(e->wd);
      if (dir == dirs_.end() || e->len == 0) continue;
      const auto file = watched_.find(dir->second + "/" + e->name);
      if (file != watched_.end()) pending_[file->second] = now;
    }
  }
}

std::vector<std::string> FileWatch::poll(std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    drain();
    const auto now = Clock::now();
    std::vector<std::string> ready;
    auto wake = deadline;
    for (auto it = pending_.begin(); it != pending_.end();) {
      if (it->second + debounce_ <= now) {
        ready.push_back(it->first);
        it = pending_.erase(it);
      } else {
        wake = std::min(wake, it->second + debounce_);
        ++it;
      }
    }
    if (!ready.empty() || now >= deadline) return ready;
    const auto wait = std::chrono::ceil<std::chrono::milliseconds>(wake - now);
    pollfd p{fd_, POLLIN, 0};
    ::poll(&p, 1, int(std::max<std::int64_t>(1, wait.count())));
  }
}

}  // namespace clay::io
