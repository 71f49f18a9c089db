// SPDX-License-Identifier: Apache-2.0
// Animation benchmark: frames per second of the animation engine (what `clay animate`
// spends its time on) on the thesis's flesh examples, Stickleg with its coat of about 200
// flesh primitives (Figs 4.14, 4.17) and the Dancer with hair strands (Fig 4.19a), with
// physical and geometric flesh, and the cost of writing the motion cache lines.
//
//   build/bench/clay_animate_bench [--repeat N] [--quick]
//
// A plain program timed with std::chrono; each case runs N times (default 3) and the best
// run is reported. docs/benchmarks/animate.md records the figures.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "anim/anim_parser.h"
#include "anim/animation.h"
#include "anim/motion_cache_writer.h"
#include "core/scene_builder.h"

namespace {

struct Case {
  const char* name;
  const char* model;
  const char* anim;
  std::vector<std::string> overrides;
};

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 3;
  bool quick = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc) {
      repeat = std::max(1, std::atoi(argv[++i]));
    } else if (!std::strcmp(argv[i], "--quick")) {
      quick = true;
    } else {
      std::fprintf(stderr, "usage: clay_animate_bench [--repeat N] [--quick]\n");
      return 2;
    }
  }
  if (quick) repeat = 1;
  const std::string dir = std::string(CLAY_SOURCE_DIR) + "/examples/";
  const std::vector<Case> cases = {
      {"Stickleg jump, physical coat", "stickleg.model", "stickleg-jump.anim", {}},
      {"Stickleg jump, geometric coat",
       "stickleg.model",
       "stickleg-jump.anim",
       {"flesh motion geometric"}},
      {"Stickleg samba, physical coat", "stickleg.model", "stickleg-samba.anim", {}},
      {"Dancer jump with hair", "dancer.model", "dancer-jump-hair.anim", {}},
      {"Dancer jump, no flesh", "dancer.model", "dancer-jump.anim", {}},
      {"Tripod (coherence only)", "tripod.model", "tripod.anim", {}},
  };
  try {
    fmt::print("{:<32} {:>7} {:>6} {:>10} {:>10} {:>10} {:>9}\n", "case", "prims", "flesh",
               "setup ms", "frames/s", "ms/frame", "MB cache");
    for (const Case& c : cases) {
      const clay::Scene model = clay::loadScene(dir + c.model);
      std::vector<clay::SourceText> overrides;
      for (const auto& o : c.overrides) overrides.emplace_back("--set", o);
      double bestSetup = 1e30, bestRun = 1e30;
      size_t bytes = 0, prims = 0;
      int frames = 0, flesh = 0;
      for (int r = 0; r < repeat; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        clay::anim::AnimScript script = clay::anim::loadAnimation(dir + c.anim, model, overrides);
        clay::anim::AnimationSource source(model, std::move(script));
        bestSetup = std::min(bestSetup, seconds(t0));
        const auto t1 = std::chrono::steady_clock::now();
        bytes = clay::anim::motionCacheHeader(c.model, source.iso(), source.connections()).size();
        const clay::anim::FrameRange range =
            quick ? clay::anim::FrameRange{source.frames().first,
                                     std::min(source.frames().last, source.frames().first + 3)}
                  : source.frames();
        for (int f = range.first; f <= range.last; ++f) {
          const clay::Scene scene = source.sceneAt(f);
          bytes += clay::anim::motionCacheFrame(f, scene, source.lastReport().changed).size() + 1;
          prims = scene.primitives.size();
        }
        bestRun = std::min(bestRun, seconds(t1));
        frames = range.count();
        flesh = source.fleshCount();
      }
      fmt::print("{:<32} {:>7} {:>6} {:>10.1f} {:>10.1f} {:>10.2f} {:>9.2f}\n", c.name, prims,
                 flesh, bestSetup * 1e3, frames / bestRun, bestRun / frames * 1e3,
                 static_cast<double>(bytes) / 1e6);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "clay_animate_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
