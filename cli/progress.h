// SPDX-License-Identifier: Apache-2.0
// Progress of long work on stderr: a redrawn bar on a terminal, plain lines otherwise (so
// that logs of farm jobs stay readable). A host running clay in-process (cli/run.h) gets the
// lines through RunHooks::lines instead, and no bar.
#pragma once

#include <chrono>
#include <string>

namespace clay::cli {

/// Writes a diagnostic line outside any progress (a warning) on stderr, or to the run's
/// line hook.
void diagnostic(const std::string& line);

class Progress {
 public:
  /// `total` steps of `what` ("frames"). `quiet` suppresses the per-step lines, not errors.
  Progress(std::string what, int total, bool quiet);
  ~Progress();

  /// Reports step `done` (1-based) finished, with a line of statistics about it.
  void step(int done, const std::string& line);
  /// Prints a line (a warning, the summary) without breaking the bar.
  void message(const std::string& line);
  /// Seconds since construction.
  double elapsed() const;

 private:
  void emit(const std::string& line, bool step);
  void clearBar();
  void drawBar();

  std::string what_;
  int total_;
  int done_ = 0;
  bool quiet_;
  bool terminal_;
  bool barShown_ = false;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace clay::cli
