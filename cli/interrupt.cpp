#include "cli/interrupt.h"

#include <unistd.h>

#include <csignal>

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
  std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);
  std::signal(SIGHUP, onInterrupt);
}

}  // namespace clay::cli
