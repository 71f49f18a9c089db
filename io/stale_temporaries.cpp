// SPDX-License-Identifier: Apache-2.0
#include "io/stale_temporaries.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <csignal>
#include <filesystem>
#include <map>
#include <mutex>

namespace clay::io {
namespace {

namespace fs = std::filesystem;

constexpr const char* kMarker = ".clay-";
constexpr std::size_t kSuffixLength = 6;  // mkstemp's XXXXXX

std::mutex gMutex;
// Per directory, the names in it that look like clay temporaries and were not looked at yet.
std::map<std::string, std::vector<std::string>> gListings;
StaleTemporaryReporter gReporter = nullptr;

// The PID in `.NAME.clay-PID-XXXXXX` when `entry` is a temporary of `name`, else 0.
int pidOf(const std::string& entry, const std::string& name) {
  const std::string prefix = "." + temporaryStem(name) + kMarker;
  if (entry.size() <= prefix.size() + kSuffixLength + 1 || entry.compare(0, prefix.size(), prefix)) {
    return 0;
  }
  const std::size_t dash = entry.size() - kSuffixLength - 1;
  if (entry[dash] != '-' || dash == prefix.size()) return 0;
  long pid = 0;
  for (std::size_t i = prefix.size(); i < dash; ++i) {
    if (!std::isdigit(static_cast<unsigned char>(entry[i])) || pid > 1 << 22) return 0;
    pid = pid * 10 + (entry[i] - '0');
  }
  for (std::size_t i = dash + 1; i < entry.size(); ++i) {
    if (!std::isalnum(static_cast<unsigned char>(entry[i]))) return 0;
  }
  return static_cast<int>(pid);
}

bool running(int pid) {
  return pid == ::getpid() || ::kill(pid, 0) == 0 || errno == EPERM;
}

// The names of `dir` that look like clay temporaries, listed on the first call for it.
std::vector<std::string>& listing(const std::string& dir) {
  auto [it, added] = gListings.try_emplace(dir);
  if (added) {
    std::error_code ec;
    for (fs::directory_iterator e(dir.empty() ? "." : dir, ec), end; !ec && e != end;
         e.increment(ec)) {
      const std::string n = e->path().filename().string();
      if (n.size() > 1 && n[0] == '.' && n.find(kMarker) != std::string::npos) {
        it->second.push_back(n);
      }
    }
  }
  return it->second;
}

// Looks at one candidate: adds it to `out` unless it is not ours or someone holds it.
void examine(const std::string& path, int pid, std::vector<StaleTemporary>& out) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return;
  struct stat st;
  const bool mine = ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_uid == ::geteuid();
  // A writer holds its temporary locked; holding the lock ourselves, no one else can be.
  if (mine && ::flock(fd, LOCK_EX | LOCK_NB) == 0) {
    StaleTemporary t{path, pid, false};
    if (!running(pid)) t.removed = ::unlink(path.c_str()) == 0;
    out.push_back(t);
  }
  ::close(fd);
}

}  // namespace

std::string temporaryStem(const std::string& name) {
  // "." + stem + ".clay-" + a PID of up to 7 digits + "-" + mkstemp's 6 characters.
  constexpr std::size_t kNameMax = 255, kExtra = 1 + 6 + 7 + 1 + kSuffixLength;
  return name.size() + kExtra <= kNameMax ? name : name.substr(0, kNameMax - kExtra);
}

std::vector<StaleTemporary> removeStaleTemporaries(const std::string& target) {
  std::vector<StaleTemporary> out;
  const fs::path t(target);
  const std::string dir = t.parent_path().string(), name = t.filename().string();
  if (name.empty()) return out;
  std::lock_guard<std::mutex> lock(gMutex);
  std::vector<std::string>& names = listing(dir);
  for (auto it = names.begin(); it != names.end();) {
    const int pid = pidOf(*it, name);
    if (pid <= 0) {
      ++it;
      continue;
    }
    examine((t.parent_path() / *it).string(), pid, out);
    it = names.erase(it);
  }
  return out;
}

void setStaleTemporaryReporter(StaleTemporaryReporter report) {
  std::lock_guard<std::mutex> lock(gMutex);
  gReporter = report;
}

void reportStaleTemporaries(const std::string& target) {
  StaleTemporaryReporter report;
  {
    std::lock_guard<std::mutex> lock(gMutex);
    report = gReporter;
  }
  for (const StaleTemporary& t : removeStaleTemporaries(target)) {
    if (report) report(t);
  }
}

}  // namespace clay::io
