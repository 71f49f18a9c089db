// SPDX-License-Identifier: Apache-2.0
// Temporaries of writers that were killed. An interrupt (SIGINT, SIGTERM, SIGHUP) removes
// the atomic writer's temporaries, but SIGKILL, a crash or a power cut leaves a hidden
// `.NAME.clay-PID-XXXXXX` beside NAME. A later run writing NAME removes it, once it is sure
// no one is writing it: AtomicFile holds a lock on its temporary while it writes.
#pragma once

#include <string>
#include <vector>

namespace clay::io {

/// The part of a target's file name its temporaries carry: `name` itself, or its first
/// bytes when the temporary `.NAME.clay-PID-XXXXXX` would pass the file system's 255-byte
/// limit on names (a target name of up to 255 bytes can always be written).
std::string temporaryStem(const std::string& name);

struct StaleTemporary {
  std::string path;
  int pid = 0;           ///< The process that made it.
  bool removed = false;  ///< Else left in place (its process may still run).
};

/// Finds the temporaries of `target` (regular files `.NAME.clay-PID-XXXXXX` in its
/// directory owned by this user) that no process holds locked, and removes those whose
/// process no longer runs on this host; those whose PID runs (a reused PID, or an older clay
/// that took no lock) are only listed. Each directory is listed once per process and each
/// temporary looked at once, so a sequence of N frames costs one listing. Never throws.
std::vector<StaleTemporary> removeStaleTemporaries(const std::string& target);

/// Where AtomicFile reports what removeStaleTemporaries finds for each target it writes
/// (default: nowhere). The command line prints it on stderr.
using StaleTemporaryReporter = void (*)(const StaleTemporary&);
void setStaleTemporaryReporter(StaleTemporaryReporter report);

/// Reports the stale temporaries of `target` (removing them) to the reporter set.
void reportStaleTemporaries(const std::string& target);

}  // namespace clay::io
