// SPDX-License-Identifier: Apache-2.0
#include "cli/progress.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>

#include "cli/run.h"
#include "core/stopwatch.h"

namespace clay::cli {

void diagnostic(const std::string& line) {
  if (const auto& hook = currentRunHooks().lines) {
    hook(ProgressLine{line, 0, 0, false});
    return;
  }
  fmt::print(stderr, "{}\n", line);
  std::fflush(stderr);
}

Progress::Progress(std::string what, int total, bool quiet)
    : what_(std::move(what)),
      total_(total),
      quiet_(quiet),
      terminal_(!currentRunHooks().lines && ::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()) {
  if (terminal_ && !quiet_) drawBar();
}

Progress::~Progress() {
  clearBar();
}

double Progress::elapsed() const {
  return secondsSince(start_);
}

void Progress::clearBar() {
  if (!barShown_) return;
  std::fputs("\r\033[K", stderr);
  barShown_ = false;
}

void Progress::drawBar() {
  constexpr int kWidth = 30;
  const int filled = total_ > 0 ? kWidth * done_ / total_ : kWidth;
  const double t = elapsed();
  const std::string eta = done_ > 0 && done_ < total_
                              ? fmt::format(", {:.0f} s left", t / done_ * (total_ - done_))
                              : "";
  fmt::print(stderr, "\r[{}{}] {}/{} {} ({:.1f} s{})", std::string(size_t(filled), '#'),
             std::string(size_t(kWidth - filled), '.'), done_, total_, what_, t, eta);
  std::fflush(stderr);
  barShown_ = true;
}

void Progress::step(int done, const std::string& line) {
  done_ = done;
  if (!quiet_) emit(line, true);
  if (terminal_ && !quiet_ && done_ < total_) drawBar();
}

void Progress::message(const std::string& line) {
  emit(line, false);
}

void Progress::emit(const std::string& line, bool step) {
  if (const auto& hook = currentRunHooks().lines) {
    hook(ProgressLine{line, done_, total_, step});
    return;
  }
  clearBar();
  fmt::print(stderr, "{}\n", line);
  std::fflush(stderr);
}

}  // namespace clay::cli
