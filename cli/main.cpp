// `clay`: the command line of the Clay pipeline. Data goes to stdout; diagnostics to
// stderr; the exit status says what happened (cli/exit_codes.h).
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <iostream>
#include <new>

#include "cli/cli_support.h"
#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "core/check.h"
#include "core/error.h"
#include "io/stale_temporaries.h"
#include "render/libraries.h"
#include "tet/libraries.h"
#include "vdb/libraries.h"
#include "viewer/libraries.h"

namespace {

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

// What the atomic writer finds of killed runs, said where diagnostics go.
void reportStaleTemporary(const clay::io::StaleTemporary& t) {
  if (t.removed) {
    std::cerr << "clay: removed " << clay::cli::printable(t.path) << ", left by process " << t.pid
              << " (killed while writing)\n";
  } else {
    std::cerr << "clay: warning: left " << clay::cli::printable(t.path) << ": process " << t.pid
              << " still runs; remove the file if it is no clay writing it\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace clay::cli;
  clay::io::setStaleTemporaryReporter(reportStaleTemporary);
  CLI::App app{
      "clay: skeleton-based implicit surfaces with the ABC model of Opalach (1996): "
      "appearance graph, blending properties, coherence.",
      "clay"};
  app.set_version_flag("--version", versionText, "Print clay's version and its libraries'");
  app.require_subcommand(1);
  app.footer(kExitStatusHelp);
  CommandRun run;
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
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitUsage;
  }
  try {
    return run ? run() : kExitUsage;
  } catch (const UsageError& e) {
    // A bad option value found while working: named by its subcommand, like CLI11's own.
    const auto chosen = app.get_subcommands();
    std::cerr << "clay" << (chosen.empty() ? "" : " " + chosen.front()->get_name()) << ": "
              << e.what() << "\n";
    return kExitUsage;
  } catch (const clay::ScriptError& e) {
    std::cerr << e.what() << "\n";
    return kExitInputError;
  } catch (const clay::LimitError& e) {
    std::cerr << "clay: " << e.what() << "\n";
    return kExitResourceLimit;
  } catch (const clay::IoError& e) {
    std::cerr << "clay: " << e.what() << "\n";
    return kExitIoError;
  } catch (const clay::Error& e) {
    std::cerr << "clay: " << e.what() << "\n";
    return kExitInputError;
  } catch (const clay::InternalError& e) {
    // A broken precondition: a bug in clay, whatever the input.
    std::cerr << "clay: internal error: " << e.what() << "\n";
    return kExitInternal;
  } catch (const std::bad_alloc&) {
    std::cerr << "clay: out of memory\n";
    return kExitResourceLimit;
  } catch (const std::exception& e) {
    std::cerr << "clay: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
}
