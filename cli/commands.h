// SPDX-License-Identifier: Apache-2.0
// `clay` subcommands. Each add*Command registers its options on `app` and, when the
// subcommand is chosen, sets `run` to the work to do once parsing has finished.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace clay::cli {

using CommandRun = std::function<int()>;

/// Registers every subcommand, the --version flag and the help footer on `app`: the whole
/// `clay` command line (cli/run.h runs it; the Python module also lists its options).
void addClayCommands(CLI::App& app, CommandRun& run);

void addInfoCommand(CLI::App& app, CommandRun& run);
void addFieldCommand(CLI::App& app, CommandRun& run);
void addBakeCommand(CLI::App& app, CommandRun& run);
void addAnimateCommand(CLI::App& app, CommandRun& run);
void addMeshCommand(CLI::App& app, CommandRun& run);
void addRenderCommand(CLI::App& app, CommandRun& run);
void addTetCommand(CLI::App& app, CommandRun& run);
void addVolumeCommand(CLI::App& app, CommandRun& run);
void addSliceCommand(CLI::App& app, CommandRun& run);
void addViewCommand(CLI::App& app, CommandRun& run);

}  // namespace clay::cli
