// SPDX-License-Identifier: Apache-2.0
#include "cli/watch_loop.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <chrono>
#include <exception>

#include "cli/progress.h"
#include "cli/run.h"
#include "core/error.h"
#include "io/file_watch.h"
#include "pipeline/live_session.h"

namespace clay::cli {

void addWatchOptions(CLI::App* cmd, WatchOptions& options, const std::string& what) {
  cmd->add_flag("--watch", options.enabled,
                "Live authoring: make " + what +
                    " again whenever the model or animation script is saved (in place or by "
                    "rename), until interrupted; a save that does not read prints its error "
                    "and keeps the last picture");
  cmd->add_option("--exit-after-updates", options.exitAfterUpdates,
                  "With --watch: stop after this many saves, for scripted runs")
      ->check(CLI::NonNegativeNumber);
}

int rerunOnSave(const WatchOptions& options, const std::vector<std::string>& scripts,
                const std::string& subcommand, const std::function<int()>& body) {
  // Watched before the first run, so that a save during it is not missed.
  io::FileWatch files(scripts);
  int status = body();
  diagnostic(fmt::format("clay {}: watching {}", subcommand, fmt::join(scripts, ", ")));
  for (int saves = 0; options.exitAfterUpdates == 0 || saves < options.exitAfterUpdates;) {
    if (files.poll(std::chrono::milliseconds(500)).empty()) continue;
    ++saves;
    try {
      status = body();
      diagnostic("clay " + subcommand + ": updated after save " + std::to_string(saves));
    } catch (const Error&) {
      diagnostic(describeError(std::current_exception(), subcommand).text);
      diagnostic("clay " + subcommand + ": error shown after save " + std::to_string(saves) +
                 "; the last picture stays");
      status = 0;
    }
  }
  return status;
}

std::function<int()> watchable(const WatchOptions& options,
                               const pipeline::FrameInputOptions& input,
                               const std::string& subcommand, std::function<int()> body) {
  return [&options, &input, subcommand, body = std::move(body)] {
    if (!options.enabled) return body();
    return rerunOnSave(options, pipeline::scriptPaths(input), subcommand, body);
  };
}

}  // namespace clay::cli
