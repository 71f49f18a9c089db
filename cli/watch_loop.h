// SPDX-License-Identifier: Apache-2.0
// `--watch` on the commands that make a picture file (`clay slice`, `clay render`): the
// command runs again each time the model or animation script is saved, so an image viewer
// that reloads the file shows the edit. A save that does not read prints its error as a run
// would and leaves the last picture (outputs are written whole or not at all).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "pipeline/frame_inputs.h"

namespace clay::cli {

struct WatchOptions {
  bool enabled = false;
  int exitAfterUpdates = 0;  ///< Stop after this many saves; 0: run until interrupted.
};

/// Adds --watch (`what` says what it remakes) and --exit-after-updates to `cmd`.
void addWatchOptions(CLI::App* cmd, WatchOptions& options, const std::string& what);

/// Runs `body` (a command's work, returning its exit status), then again after each save
/// of `scripts` (pipeline::scriptPaths) until interrupted or options.exitAfterUpdates saves. The
/// first run's errors end the command as usual; later ones are printed (`subcommand` names usage
/// errors) and the watch goes on. Returns the last run's exit status (0 after an error printed).
int rerunOnSave(const WatchOptions& options, const std::vector<std::string>& scripts,
                const std::string& subcommand, const std::function<int()>& body);

/// A command's run: `body`, or with --watch `body` rerun on each save of `input`'s scripts
/// (a UsageError for .vdb inputs). `options` and `input` are read when the run starts.
std::function<int()> watchable(const WatchOptions& options,
                               const pipeline::FrameInputOptions& input,
                               const std::string& subcommand, std::function<int()> body);

}  // namespace clay::cli
