// SPDX-License-Identifier: Apache-2.0
// The clay command line in-process (cli::runClay): `clay._core.run(args, lines)` runs any
// subcommand with the CLI's own code, its progress lines going to a Python callable and its
// data (stdout) coming back as text; `commands()` lists every option so that python/clay/
// commands.py can offer each subcommand as a Python function. Also io::FramePattern.
#include <nanobind/stl/function.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <optional>
#include <sstream>

#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "cli/run.h"
#include "io/frame_pattern.h"
#include "python/bindings.h"

using namespace nanobind::literals;

namespace clay::python {
namespace {

std::string runCommand(const std::vector<std::string>& args, nb::object lines,
                       const std::vector<std::string>& externalDirs) {
  std::ostringstream out;
  std::optional<cli::RunError> failure;
  cli::RunHooks hooks;
  hooks.out = &out;
  hooks.interruptHandlers = false;
  hooks.execExternal = false;
  hooks.externalDirs = externalDirs;
  hooks.error = [&](const cli::RunError& e) { failure = e; };
  if (!lines.is_none()) {
    hooks.lines = [&lines](const cli::ProgressLine& line) {
      nb::gil_scoped_acquire gil;
      lines(line);
      // Ctrl-C in Python only sets a flag while C++ runs: act on it at each line, so the
      // work stops (its unfinished output removed) with a KeyboardInterrupt.
      if (PyErr_CheckSignals() != 0) throw nb::python_error();
    };
  }
  int status = 0;
  {
    nb::gil_scoped_release nogil;
    status = cli::runClay(args, hooks);
  }
  if (status == cli::kExitOk) return out.str();
  if (failure && failure->cause) {
    try {
      std::rethrow_exception(failure->cause);
    } catch (nb::python_error&) {
      throw;  // the callback's own exception (KeyboardInterrupt, ...)
    } catch (...) {
    }
  }
  if (!failure) failure = cli::RunError{status, "clay exited with status " + std::to_string(status),
                                        "exited with status " + std::to_string(status), nullptr};
  setPythonError(*failure);
  throw nb::python_error();
}

nb::dict optionSpec(const CLI::Option* o) {
  nb::dict d;
  d["name"] = o->get_name();
  d["positional"] = o->get_positional() && !o->nonpositional();
  d["long"] = o->get_lnames();
  d["short"] = o->get_snames();
  d["flag"] = o->get_expected_max() == 0;  // add_flag: expected(0)
  d["multiple"] = o->get_expected_max() > 1;
  d["required"] = o->get_required();
  d["type_name"] = o->get_type_name();
  d["default"] = o->get_default_str();
  d["description"] = o->get_description();
  return d;
}

nb::list commandSpecs() {
  CLI::App app;
  cli::CommandRun run;
  cli::addClayCommands(app, run);
  nb::list commands;
  const std::function<bool(const CLI::App*)> all;
  for (const CLI::App* sub : std::as_const(app).get_subcommands(all)) {
    nb::list options;
    for (const CLI::Option* o : sub->get_options()) {
      if (o == sub->get_help_ptr() || o == sub->get_help_all_ptr()) continue;
      options.append(optionSpec(o));
    }
    nb::dict c;
    c["name"] = sub->get_name();
    c["description"] = sub->get_description();
    c["options"] = options;
    commands.append(c);
  }
  return commands;
}

void bindProgressLine(nb::module_& m) {
  nb::class_<cli::ProgressLine>(m, "ProgressLine",
                                "A progress or diagnostic line of a command, as the CLI writes "
                                "it on stderr.")
      .def_ro("text", &cli::ProgressLine::text, "The line, without its newline.")
      .def_ro("done", &cli::ProgressLine::done, "Steps (frames) finished when it was written.")
      .def_ro("total", &cli::ProgressLine::total,
              "Steps in all; 0 for a line outside any progress.")
      .def_ro("step", &cli::ProgressLine::step,
              "True for a per-frame line, False for a warning or summary.")
      .def("__repr__", [](const cli::ProgressLine& l) { return "<clay.ProgressLine '" + l.text + "'>"; });
}

void bindFramePattern(nb::module_& m) {
  nb::class_<io::FramePattern>(m, "FramePattern",
                               "File names of a frame sequence, as clay names them: "
                               "dancer.####.vdb (padded to the number of #), dancer.#.vdb, "
                               "dancer.%04d.vdb.")
      .def(nb::init<const std::string&, bool, const std::vector<std::string>&>(), "pattern"_a,
           "single_frame"_a = false, "extensions"_a = std::vector<std::string>{".vdb"},
           "Raises clay.InputError for a pattern without one frame token right before its "
           "extension (unless single_frame, where a plain name is one file).")
      .def("path", &io::FramePattern::path, "frame"_a, "The file name of `frame`.")
      .def("existing_frames", &io::FramePattern::existingFrames,
           "The frames whose files exist, ascending (a scan of the pattern's directory).")
      .def_prop_ro("has_frame_token", &io::FramePattern::hasFrameToken)
      .def_prop_ro("pattern", &io::FramePattern::pattern);
}

}  // namespace

void bindRun(nb::module_& m) {
  bindProgressLine(m);
  bindFramePattern(m);
  m.def("run", &runCommand, "args"_a, "lines"_a = nb::none(),
        "external_dirs"_a = std::vector<std::string>{},
        nb::sig("def run(args: collections.abc.Sequence[str], "
                "lines: collections.abc.Callable[[ProgressLine], None] | None = None, "
                "external_dirs: collections.abc.Sequence[str] = []) -> str"),
        "Runs `clay ARGS...` in this process with the CLI's own code and returns what it "
        "writes on stdout. `lines` receives each progress and diagnostic line (stderr when "
        "None); an exception it raises, or Ctrl-C, stops the work. An external subcommand "
        "(clay-NAME) runs as a child process, looked for first in `external_dirs`. Raises "
        "the clay.Error subclass for the CLI's exit status, with its message.");
  m.def("commands", &commandSpecs, nb::sig("def commands() -> list[dict[str, typing.Any]]"),
        "Every subcommand of the CLI with its options (name, positional, long, short, flag, "
        "multiple, required, type_name, default, description).");
}

}  // namespace clay::python
