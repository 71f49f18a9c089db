// SPDX-License-Identifier: Apache-2.0
// External subcommands, as git has them: `clay NAME ARGS...` for a NAME that is none of
// clay's own runs the program `clay-NAME ARGS...`. That is how tools in other languages
// join the command line; Clay's own are `clay-usd` (python/clay/stage/), `clay-farm`
// (python/clay/farm/) and `clay-plot` (python/clay/plot/).
#pragma once

#include <string>
#include <vector>

namespace clay::cli {

/// Where `clay-NAME` is looked for, in order: the run's RunHooks::externalDirs, the
/// directory of the running clay binary, then each directory of PATH (given as "PATH"
/// here). No path compiled into the binary: an installed clay is relocatable, and no one
/// can plant a tool where the build was configured.
std::vector<std::string> externalSearchPlaces();

/// The path of the executable `clay-NAME` in externalSearchPlaces(), or "" if there is none.
std::string findExternalCommand(const std::string& name);

/// Runs `clay-NAME args...`. On the command line (RunHooks::execExternal, when `mayExec`)
/// the program replaces this process and the call returns only by throwing; otherwise it
/// runs as a child process, its stdout going where this run's data goes and its stderr
/// lines to the run's progress hook (or stderr), and its exit status is returned (128 +
/// signal if it was killed). The tool's environment has CLAY_BINARY, the path of this clay
/// binary. Throws UsageError when no `clay-NAME` is found, naming the
/// places searched and, when NAME is a typo of one of `builtins`, the nearest; IoError when
/// it cannot be started.
int runExternalCommand(const std::string& name, const std::vector<std::string>& args,
                       const std::vector<std::string>& builtins, bool mayExec = true);

}  // namespace clay::cli
