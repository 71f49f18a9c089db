// SPDX-License-Identifier: Apache-2.0
#include "cli/interrupt.h"

#include <unistd.h>

#include <csignal>

#include "cli/run.h"
#include "io/atomic_file.h"

namespace clay::cli {
namespace {

// A signal handler may only call async-signal-safe functions: unlink (inside
// removeTemporariesNow) and _exit.
extern "C" void onInterrupt(int sig) {
  io::removeTemporariesNow();
  ::_exit(128 + sig);
}

}  // namespace

void installInterruptHandlers() {
  // A host process (the Python module) keeps its own handlers.
  if (!currentRunHooks().interruptHandlers) return;
  std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);
  std::signal(SIGHUP, onInterrupt);
}

}  // namespace clay::cli
