// The command line of clay_appendix_b_bench (its header comment explains each option).
#pragma once

#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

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

/// Fills `opt` from the command line. Returns the exit status when the program should stop
/// here (--help: 0, a usage error: 2), else nullopt.
std::optional<int> parseOptions(int argc, char** argv, Options& opt) {
  opt.command = "clay_appendix_b_bench";
  for (int i = 1; i < argc; ++i) {
    opt.command += " ";
    opt.command += argv[i];
  }
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    auto value = [&](std::string_view name) -> std::optional<std::string> {
      if (a == name) {
        if (i + 1 >= argc) return std::nullopt;
        return std::string(argv[++i]);
      }
      return std::nullopt;
    };
    try {
      if (a == "--quick") {
        opt.quick = true;
      } else if (a == "--no-naive") {
        opt.naive = false;
      } else if (a == "--help" || a == "-h") {
        return usage(argv[0], 0);
      } else if (a == "--mode") {
        const auto v = value("--mode");
        if (!v) return usage(argv[0], 2);
        opt.blob = *v == "blob" || *v == "both";
        opt.abc = *v == "abc" || *v == "both";
        if (!opt.blob && !opt.abc) return usage(argv[0], 2);
      } else if (a == "--tables") {
        const auto v = value("--tables");
        if (!v) return usage(argv[0], 2);
        opt.staticTables = v->find("static") != std::string::npos;
        opt.animationTables = v->find("animation") != std::string::npos;
        if (!opt.staticTables && !opt.animationTables) return usage(argv[0], 2);
      } else if (a == "--repeat") {
        const auto v = value("--repeat");
        if (!v) return usage(argv[0], 2);
        opt.repeat = std::stoi(*v);
        if (opt.repeat < 1) return usage(argv[0], 2);
      } else if (a == "--frames") {
        const auto v = value("--frames");
        if (!v) return usage(argv[0], 2);
        opt.frames = std::stoi(*v);
        if (opt.frames < 1) return usage(argv[0], 2);
      } else if (a == "--budget") {
        const auto v = value("--budget");
        if (!v) return usage(argv[0], 2);
        opt.budget = std::stod(*v);
      } else if (a == "--count") {
        const auto v = value("--count");
        if (!v) return usage(argv[0], 2);
        opt.onlyCount = std::stoi(*v);
      } else if (a == "--radius") {
        const auto v = value("--radius");
        if (!v) return usage(argv[0], 2);
        opt.onlyRadius = std::stod(*v);
      } else if (a == "--moved") {
        const auto v = value("--moved");
        if (!v) return usage(argv[0], 2);
        opt.onlyMoved = std::stoi(*v);
      } else if (a == "--write-scene") {
        const auto v = value("--write-scene");
        if (!v) return usage(argv[0], 2);
        opt.writeScene = *v;
      } else if (a == "--max-gb") {
        const auto v = value("--max-gb");
        if (!v) return usage(argv[0], 2);
        opt.maxGb = std::stod(*v);
      } else {
        std::fprintf(stderr, "clay_appendix_b_bench: unknown option %s\n", argv[i]);
        return usage(argv[0], 2);
      }
    } catch (const std::exception&) {
      std::fprintf(stderr, "clay_appendix_b_bench: bad value for %s\n", argv[i]);
      return 2;
    }
  }

  return std::nullopt;
}

}  // namespace
