#include "cli/interrupt.h"

#include <unistd.h>

#include <csignal>
#include <cstdio>

namespace clay::cli {
namespace {

// A signal handler may only call async-signal-safe functions: unlink and _exit.
char gTemporary[4096] = {0};

extern "C" void onInterrupt(int sig) {
  if (gTemporary[0]) ::unlink(gTemporary);
  ::_exit(128 + sig);
}

}  // namespace

void installInterruptHandlers() {
  std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);
  std::signal(SIGHUP, onInterrupt);
}

void guardTemporary(const std::string& path) {
  std::snprintf(gTemporary, sizeof gTemporary, "%s", path.c_str());
}

}  // namespace clay::cli
