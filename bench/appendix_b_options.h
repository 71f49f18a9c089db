// SPDX-License-Identifier: Apache-2.0
// The command line of clay_appendix_b_bench (its header comment explains each option).
#pragma once

#include <cstdio>
#include <limits>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "bench/appendix_b_support.h"

namespace {

int usage(const char* argv0, int status) {
  std::fprintf(status ? stderr : stdout,
               "usage: %s [--quick] [--mode blob|abc|both] [--tables static,animation]\n"
               "          [--repeat N] [--frames N] [--budget SECONDS] [--max-gb GB]\n"
               "          [--count N] [--radius R] [--moved M]   (run only those)\n"
               "          [--no-naive]   (sparse methods only, for profiling)\n"
               "       %s --write-scene DIR [--count N] [--radius R] [--moved M] [--frames N]\n"
               "          (the blob animation of one configuration as DIR/scene.model and\n"
               "          DIR/scene.motion.jsonl; default 128 primitives, R 25, 100 moved)\n",
               argv0, argv0);
  return status;
}

/// Fills `opt` from the command line (CLI11). Returns the exit status when the program
/// should stop here (--help: 0, a usage error: 2), else nullopt.
std::optional<int> parseOptions(int argc, char** argv, Options& opt) {
  opt.command = "clay_appendix_b_bench";
  for (int i = 1; i < argc; ++i) {
    opt.command += " ";
    opt.command += argv[i];
  }
  CLI::App app;
  app.set_help_flag();  // usage() is the help, printed below
  bool help = false, noNaive = false;
  std::string mode = "both", tables = "static,animation";
  app.add_flag("-h,--help", help);
  app.add_flag("--quick", opt.quick);
  app.add_flag("--no-naive", noNaive);
  app.add_option("--mode", mode)->check(CLI::IsMember({"blob", "abc", "both"}));
  app.add_option("--tables", tables);
  app.add_option("--repeat", opt.repeat)->check(CLI::Range(1, std::numeric_limits<int>::max()));
  app.add_option("--frames", opt.frames)->check(CLI::Range(1, std::numeric_limits<int>::max()));
  app.add_option("--budget", opt.budget);
  app.add_option("--count", opt.onlyCount);
  app.add_option("--radius", opt.onlyRadius);
  app.add_option("--moved", opt.onlyMoved);
  app.add_option("--write-scene", opt.writeScene);
  app.add_option("--max-gb", opt.maxGb);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "clay_appendix_b_bench: %s\n", e.what());
    return usage(argv[0], 2);
  }
  if (help) return usage(argv[0], 0);
  opt.naive = !noNaive;
  opt.blob = mode != "abc";
  opt.abc = mode != "blob";
  opt.staticTables = tables.find("static") != std::string::npos;
  opt.animationTables = tables.find("animation") != std::string::npos;
  if (!opt.staticTables && !opt.animationTables) return usage(argv[0], 2);
  return std::nullopt;
}

}  // namespace
