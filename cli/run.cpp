// SPDX-License-Identifier: Apache-2.0
#include "cli/run.h"

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <iostream>
#include <new>
#include <sstream>

#include "cli/cli_support.h"
#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "cli/external_command.h"
#include "cli/output_capture.h"
#include "core/check.h"
#include "core/error.h"
#include "io/stale_temporaries.h"
#include "render/libraries.h"
#include "tet/libraries.h"
#include "vdb/libraries.h"
#include "viewer/libraries.h"

namespace clay::cli {
namespace {

thread_local const RunHooks* tCurrentHooks = nullptr;

// Makes `hooks` the current run's for this thread, restoring the previous ones after.
class ScopedHooks {
 public:
  explicit ScopedHooks(const RunHooks& hooks) : previous_(tCurrentHooks) { tCurrentHooks = &hooks; }
  ~ScopedHooks() { tCurrentHooks = previous_; }
  ScopedHooks(const ScopedHooks&) = delete;
  ScopedHooks& operator=(const ScopedHooks&) = delete;

 private:
  const RunHooks* previous_;
};

std::string versionText() {
  std::string out = fmt::format("clay {}", CLAY_VERSION);
  auto add = [&](const auto& libs) {
    for (const auto& [name, version] : libs) out += fmt::format("\n  {} {}", name, version);
  };
  add(clay::vdb::libraryVersions());
  add(clay::render::libraryVersions());
  add(clay::tet::libraryVersions());
  add(clay::viewer::libraryVersions());
  return out;
}

constexpr const char* kExternalHelp =
    "External subcommands: `clay NAME ...` runs clay-NAME when NAME is none of the above,\n"
    "found beside clay, in the repository's .venv/bin or on PATH. Clay's own:\n"
    "  usd PATTERN -o STAGE.usda   a USD stage of baked frames (docs/pipeline.md)\n"
    "  farm bake|map ...           frames in chunks on a Dask cluster (docs/farm.md)\n"
    "  plot CSV -o PLOT.png        the plot of clay volume's CSV (matplotlib; clay volume\n"
    "                              --plot runs it)";

void report(const RunHooks& hooks, RunError error) {
  if (hooks.error) {
    hooks.error(error);
  } else {
    std::cerr << error.text << "\n";
  }
}

// What the atomic writer finds of killed runs, said where diagnostics go (a host's lines).
void reportStaleTemporary(const io::StaleTemporary& t) {
  const std::string text =
      t.removed ? fmt::format("clay: removed {}, left by process {} (killed while writing)",
                              printable(t.path), t.pid)
                : fmt::format(
                      "clay: warning: left {}: process {} still runs; remove the file if "
                      "it is no clay writing it",
                      printable(t.path), t.pid);
  const RunHooks& hooks = currentRunHooks();
  if (hooks.lines) {
    hooks.lines(ProgressLine{text, 0, 0, false});
  } else {
    std::cerr << text << "\n";
  }
}

const std::function<bool(const CLI::App*)> kAll;  // no filter: every subcommand

// The subcommand named first in `args`, when it is not one of clay's own: an external one.
bool isExternal(const CLI::App& app, const std::vector<std::string>& args) {
  if (args.empty() || args.front().empty() || args.front()[0] == '-') return false;
  for (const CLI::App* sub : app.get_subcommands(kAll)) {
    if (sub->check_name(args.front())) return false;
  }
  return true;
}

std::vector<std::string> subcommandNames(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands(kAll)) names.push_back(sub->get_name());
  return names;
}

}  // namespace

void addClayCommands(CLI::App& app, CommandRun& run) {
  app.set_version_flag("--version", versionText, "Print clay's version and its libraries'");
  app.require_subcommand(1);
  app.footer(std::string(kExternalHelp) + "\n\n" + kExitStatusHelp);
  addInfoCommand(app, run);
  addFieldCommand(app, run);
  addBakeCommand(app, run);
  addAnimateCommand(app, run);
  addMeshCommand(app, run);
  addRenderCommand(app, run);
  addSliceCommand(app, run);
  addViewCommand(app, run);
  addTetCommand(app, run);
  addVolumeCommand(app, run);
}

const RunHooks& currentRunHooks() {
  static const RunHooks kDefaults;
  return tCurrentHooks ? *tCurrentHooks : kDefaults;
}

RunError describeError(const std::exception_ptr& error, const std::string& subcommand) {
  RunError r;
  r.cause = error;
  auto set = [&](int code, const std::string& prefix, const std::string& message) {
    r.exitCode = code;
    r.message = message;
    r.text = prefix + message;
  };
  try {
    std::rethrow_exception(error);
  } catch (const UsageError& e) {
    // A bad option value found while working: named by its subcommand, like CLI11's own.
    set(kExitUsage, subcommand.empty() ? "clay: " : "clay " + subcommand + ": ", e.what());
  } catch (const ScriptError& e) {
    set(kExitInputError, "", e.message());
    r.text = e.what();
  } catch (const RefusedError& e) {
    set(kExitResourceLimit, "clay: ", e.what());
  } catch (const IoError& e) {
    set(kExitIoError, "clay: ", e.what());
  } catch (const Error& e) {
    set(kExitInputError, "clay: ", e.what());
  } catch (const InternalError& e) {
    // A broken precondition: a bug in clay, whatever the input.
    set(kExitInternal, "clay: internal error: ", e.what());
  } catch (const std::bad_alloc&) {
    set(kExitResourceLimit, "clay: ", "out of memory");
  } catch (const std::exception& e) {
    set(kExitInternal, "clay: internal error: ", e.what());
  } catch (...) {
    set(kExitInternal, "clay: internal error: ", "unknown exception");
  }
  return r;
}

int runClay(const std::vector<std::string>& args, const RunHooks& hooks) {
  ScopedHooks scope(hooks);
  ScopedCoutCapture capture(hooks.out);
  io::setStaleTemporaryReporter(reportStaleTemporary);
  CLI::App app{
      "clay: skeleton-based implicit surfaces with the ABC model of Opalach (1996): "
      "appearance graph, blending properties, coherence.",
      "clay"};
  CommandRun run;
  addClayCommands(app, run);
  std::string subcommand;
  try {
    if (isExternal(app, args)) {
      subcommand = args.front();
      const int status = runExternalCommand(
          subcommand, std::vector<std::string>(args.begin() + 1, args.end()), subcommandNames(app));
      // Only a host gets here (the command line execs): the child said why on its stderr.
      if (status != kExitOk && hooks.error) {
        const std::string why = fmt::format("clay-{} exited with status {}", subcommand, status);
        hooks.error(RunError{status, "clay " + subcommand + ": " + why, why, nullptr});
      }
      return status;
    }
    // CLI11 takes the arguments last first.
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    try {
      app.parse(reversed);
    } catch (const CLI::ParseError& e) {
      std::ostringstream err;
      const int code = app.exit(e, hooks.out ? *hooks.out : std::cout, err);
      if (code == 0) return kExitOk;  // --help, --version
      std::string text = err.str();
      while (!text.empty() && text.back() == '\n') text.pop_back();
      report(hooks, RunError{kExitUsage, text, text, nullptr});
      return kExitUsage;
    }
    const auto chosen = app.get_subcommands();
    if (!chosen.empty()) subcommand = chosen.front()->get_name();
    return run ? run() : kExitUsage;
  } catch (...) {
    RunError error = describeError(std::current_exception(), subcommand);
    const int code = error.exitCode;
    report(hooks, std::move(error));
    return code;
  }
}

}  // namespace clay::cli
