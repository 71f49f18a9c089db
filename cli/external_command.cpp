// SPDX-License-Identifier: Apache-2.0
#include "cli/external_command.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "cli/cli_support.h"
#include "cli/run.h"
#include "core/error.h"
#include "core/suggest.h"

extern char** environ;

namespace clay::cli {
namespace fs = std::filesystem;
namespace {

std::vector<std::string> pathDirectories() {
  std::vector<std::string> dirs;
  const char* path = std::getenv("PATH");
  std::stringstream in(path ? path : "");
  for (std::string dir; std::getline(in, dir, ':');) dirs.push_back(dir.empty() ? "." : dir);
  return dirs;
}

std::vector<std::string> searchDirectories() {
  std::vector<std::string> dirs;
  for (std::string& place : externalSearchPlaces()) {
    if (place != "PATH") {
      dirs.push_back(std::move(place));
    } else {
      for (std::string& d : pathDirectories()) dirs.push_back(std::move(d));
    }
  }
  return dirs;
}

bool isExecutableFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

std::vector<char*> argvOf(std::vector<std::string>& words) {
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  return argv;
}

// Sends complete lines of `pending` (plus the rest when `flush`) to the run's line hook.
void forwardLines(std::string& pending, bool flush) {
  const RunHooks& hooks = currentRunHooks();
  size_t start = 0;
  for (size_t nl; (nl = pending.find('\n', start)) != std::string::npos; start = nl + 1) {
    hooks.lines(ProgressLine{pending.substr(start, nl - start), 0, 0, false});
  }
  pending.erase(0, start);
  if (flush && !pending.empty()) {
    hooks.lines(ProgressLine{pending, 0, 0, false});
    pending.clear();
  }
}

// Copies the child's stdout to this run's data stream and its stderr to the line hook
// until both close.
void relayOutput(int outFd, int errFd) {
  const RunHooks& hooks = currentRunHooks();
  std::ostream& out = hooks.out ? *hooks.out : std::cout;
  pollfd fds[2] = {{outFd, POLLIN, 0}, {errFd, POLLIN, 0}};
  std::string pending;
  char buffer[4096];
  int open = 2;
  while (open > 0) {
    if (::poll(fds, 2, -1) < 0 && errno != EINTR) break;
    for (pollfd& p : fds) {
      if (p.fd < 0 || !(p.revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const ssize_t n = ::read(p.fd, buffer, sizeof buffer);
      if (n <= 0) {
        p.fd = -1;
        --open;
      } else if (p.fd == outFd) {
        out.write(buffer, n);
      } else {
        pending.append(buffer, static_cast<size_t>(n));
        forwardLines(pending, false);
      }
    }
  }
  out.flush();
  forwardLines(pending, true);
}

int waitFor(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Runs the program as a child process, relaying its output; see runExternalCommand.
int runChild(std::vector<std::string> words) {
  const bool relay = static_cast<bool>(currentRunHooks().lines);
  int outPipe[2] = {-1, -1}, errPipe[2] = {-1, -1};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (relay) {
    if (::pipe2(outPipe, O_CLOEXEC) != 0 || ::pipe2(errPipe, O_CLOEXEC) != 0) {
      throw IoError(fmt::format("cannot run {}: {}", words[0], std::strerror(errno)));
    }
    posix_spawn_file_actions_adddup2(&actions, outPipe[1], STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&actions, errPipe[1], STDERR_FILENO);
  }
  std::cout.flush();
  pid_t pid = 0;
  std::vector<char*> argv = argvOf(words);
  const int err = ::posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (relay) {
    ::close(outPipe[1]);
    ::close(errPipe[1]);
  }
  if (err != 0) {
    if (relay) {
      ::close(outPipe[0]);
      ::close(errPipe[0]);
    }
    throw IoError(fmt::format("cannot run {}: {}", words[0], std::strerror(err)));
  }
  if (!relay) return waitFor(pid);
  try {
    relayOutput(outPipe[0], errPipe[0]);
  } catch (...) {
    // The hook stopped the work (an interrupt in the host): stop the child too.
    ::kill(pid, SIGTERM);
    ::close(outPipe[0]);
    ::close(errPipe[0]);
    waitFor(pid);
    throw;
  }
  ::close(outPipe[0]);
  ::close(errPipe[0]);
  return waitFor(pid);
}

// Tells the tool which clay ran it (CLAY_BINARY), so a tool that runs clay commands itself,
// such as clay-farm, runs this very binary rather than whichever is on PATH.
void exportClayBinary() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) ::setenv("CLAY_BINARY", exe.c_str(), 1);
}

}  // namespace

std::vector<std::string> externalSearchPlaces() {
  std::vector<std::string> places = currentRunHooks().externalDirs;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  // Beside the binary (an install's bin/, or the build's cli/ where
  // scripts/install-python-module.sh links the venv's tools), then PATH: never a path
  // compiled in, which anyone could recreate where a build was configured.
  if (!ec) places.push_back(exe.parent_path().string());
  places.emplace_back("PATH");
  return places;
}

std::string findExternalCommand(const std::string& name) {
  if (name.find('/') != std::string::npos) return "";
  for (const std::string& dir : searchDirectories()) {
    const fs::path candidate = fs::path(dir) / ("clay-" + name);
    if (isExecutableFile(candidate)) return candidate.string();
  }
  return "";
}

int runExternalCommand(const std::string& name, const std::vector<std::string>& args,
                       const std::vector<std::string>& builtins, bool mayExec) {
  const std::string program = findExternalCommand(name);
  if (program.empty()) {
    std::string places;
    const auto where = externalSearchPlaces();
    for (size_t i = 0; i < where.size(); ++i) {
      places += (i == 0                  ? ""
                 : i + 1 == where.size() ? " or "
                                         : ", ") +
                (where[i] == "PATH" ? std::string("on PATH") : where[i]);
    }
    // Clay's own Python tools: where they come from.
    const char* what = name == "usd"    ? "Clay's Python tool for USD stages (usd-core)"
                       : name == "plot" ? "Clay's Python tool for plots (matplotlib)"
                                        : nullptr;
    if (what) {
      throw UsageError(fmt::format(
          "clay-{}, {}, was not found in {}: `pip install` of the clay package puts it on its "
          "environment's PATH; in a build tree, scripts/build.sh (or "
          "scripts/install-python-module.sh) links it beside clay",
          name, what, places));
    }
    throw UsageError(fmt::format("'{}' is not a clay command{} (no external command clay-{} in {})",
                                 abbreviate(name), didYouMean(name, builtins), abbreviate(name),
                                 places));
  }
  std::vector<std::string> words{program};
  words.insert(words.end(), args.begin(), args.end());
  exportClayBinary();
  if (!(mayExec && currentRunHooks().execExternal)) return runChild(std::move(words));
  std::cout.flush();
  std::vector<char*> argv = argvOf(words);
  ::execv(argv[0], argv.data());
  throw IoError(fmt::format("cannot run {}: {}", program, std::strerror(errno)));
}

}  // namespace clay::cli
