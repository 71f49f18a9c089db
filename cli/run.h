// SPDX-License-Identifier: Apache-2.0
// One run of the `clay` command line: what `clay ARGS...` does, callable in-process so that
// the Python module runs the CLI's own commands (same options, checks, messages and
// outputs) rather than a second implementation. main() is runClay with no hooks.
#pragma once

#include <exception>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace clay::cli {

/// A progress or diagnostic line, as the command line prints it on stderr.
struct ProgressLine {
  std::string text;   ///< The line, without its newline.
  int done = 0;       ///< Steps (frames) finished when it was written.
  int total = 0;      ///< Steps in all; 0 for a line outside any progress (a warning).
  bool step = false;  ///< A per-step line (--quiet drops those), else a message or summary.
};

/// How a run ended when it failed: the exit status and what the command line prints.
struct RunError {
  int exitCode = 0;
  /// The complete message the command line writes on stderr, without the final newline:
  /// `clay bake: --voxel -1: ...`, `clay: cannot read ...`, or a script diagnostic
  /// `file:line:column: message` with the line and a caret.
  std::string text;
  /// The message alone (no `clay:` prefix, location or source excerpt).
  std::string message;
  /// The exception that ended the run (null for a command-line parse error).
  std::exception_ptr cause;
};

/// What a host process (the Python module) changes about a run. The defaults are the
/// command line's own behaviour.
struct RunHooks {
  /// Receives each progress and diagnostic line instead of stderr (no bar is drawn then).
  /// It may throw to stop the work (the run then fails with that exception as the cause).
  std::function<void(const ProgressLine&)> lines;
  /// Receives what the run writes on std::cout (`clay info`, `clay field`, --help), when not
  /// null. Files named "-" are still written to file descriptor 1.
  std::ostream* out = nullptr;
  /// Receives the error that ended a failed run instead of stderr.
  std::function<void(const RunError&)> error;
  /// Installs the SIGINT/SIGTERM/SIGHUP handlers that remove partial outputs and exit (the
  /// command line). A host keeps its own handlers; outputs are still whole or absent,
  /// because an unfinished io::AtomicFile removes its temporary when unwound.
  bool interruptHandlers = true;
  /// An external subcommand `clay-NAME` replaces the process (exec, the command line) or
  /// runs as a child process whose exit status the run returns, its stderr lines going to
  /// `lines` (a host).
  bool execExternal = true;
  /// Directories searched first for `clay-NAME` (a host's own bin directory).
  std::vector<std::string> externalDirs;
};

/// Runs `clay args...` (`args` without the program name) and returns its exit status
/// (cli/exit_codes.h). Never throws: every error becomes an exit status and a message,
/// printed or given to hooks.error. An unknown subcommand NAME runs `clay-NAME` when one is
/// found (cli/external_command.h). Runs in the calling thread; hooks apply to this run only.
int runClay(const std::vector<std::string>& args, const RunHooks& hooks = {});

/// The hooks of the run in progress on this thread (the defaults outside any run).
const RunHooks& currentRunHooks();

/// The exit status and message the command line gives an exception from Clay's libraries or
/// commands, `subcommand` naming usage errors ("" for none). The one mapping of errors to
/// exit statuses, shared by runClay and the Python module's exceptions.
RunError describeError(const std::exception_ptr& error, const std::string& subcommand);

}  // namespace clay::cli
