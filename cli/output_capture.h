// SPDX-License-Identifier: Apache-2.0
// What a run writes on std::cout (`clay info`, `clay field`, --help), sent to a stream of
// the caller's for the duration of one run on one thread (cli/run.h: RunHooks::out), so a
// host such as the Python module gets the data back as text. Other threads keep writing to
// the real stdout; the commands themselves just write to std::cout.
#pragma once

#include <ostream>

namespace clay::cli {

class ScopedCoutCapture {
 public:
  /// From now until destruction, this thread's std::cout output goes to `target` (nothing
  /// changes when it is null).
  explicit ScopedCoutCapture(std::ostream* target);
  ~ScopedCoutCapture();
  ScopedCoutCapture(const ScopedCoutCapture&) = delete;
  ScopedCoutCapture& operator=(const ScopedCoutCapture&) = delete;

 private:
  std::ostream* previous_;
  bool active_;
};

}  // namespace clay::cli
