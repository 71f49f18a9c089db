// SPDX-License-Identifier: Apache-2.0
// The lattice estimator of anim/volume_estimate.h against the voxel volumes of `clay
// volume` (tet/object_volumes.cpp: voxels with density > iso that an object's components
// win), frame by frame, and its cost against the animation's (docs/benchmarks/volume.md).
//
//   build/bench/clay_volume_bench [--quick] [--reference-voxel H] [--spacings a,b,...]
//                                 [--max-change F] [--set 'STATEMENT']... MODEL ANIM
//
// Prints, per frame and object, the reference volume, each estimate and its relative
// error, and the relative change from the first frame of both (what `preserve volume`
// must keep within its tolerance); then the time per frame of the animation and of each
// estimate. Without arguments it runs the samba of Stickleg (Fig 4.17). With
// --max-change, exits 1 when a reference volume changes by more than F (a fraction) from
// the first frame: the full form of the keeper's test (tests/anim/volume_keeper_test.cpp),
// e.g. --set 'preserve volume' --reference-voxel 0.05 --max-change 0.01.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "anim/anim_parser.h"
#include "anim/animation.h"
#include "anim/volume_estimate.h"
#include "core/scene_builder.h"
#include "core/source.h"
#include "vdb/voxel_volumes.h"

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

std::vector<double> parseList(const std::string& s) {
  std::vector<double> out;
  size_t at = 0;
  while (at <= s.size()) {
    const size_t comma = s.find(',', at);
    out.push_back(std::stod(s.substr(at, comma - at)));
    if (comma == std::string::npos) break;
    at = comma + 1;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) try {
  bool quick = false;
  double refVoxel = 0.1, maxChange = -1;
  std::vector<double> spacings;
  std::vector<std::string> sets, files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") {
      quick = true;
    } else if (a == "--reference-voxel" && i + 1 < argc) {
      refVoxel = std::stod(argv[++i]);
    } else if (a == "--max-change" && i + 1 < argc) {
      maxChange = std::stod(argv[++i]);
    } else if (a == "--spacings" && i + 1 < argc) {
      spacings = parseList(argv[++i]);
    } else if (a == "--set" && i + 1 < argc) {
      sets.push_back(argv[++i]);
    } else {
      files.push_back(a);
    }
  }
  if (files.empty()) {
    files = {std::string(CLAY_SOURCE_DIR) + "/examples/stickleg.model",
             std::string(CLAY_SOURCE_DIR) + "/examples/stickleg-samba.anim"};
  }
  if (files.size() != 2) throw std::runtime_error("expected MODEL ANIM");
  const clay::Scene model = clay::loadScene(files[0]);
  std::vector<clay::SourceText> overrides;
  for (const std::string& s : sets) overrides.emplace_back("--set", s);
  clay::anim::AnimationSource source(model, clay::anim::loadAnimation(files[1], model, overrides));
  const clay::anim::FrameRange range = source.frames();
  const int last = quick ? std::min(range.last, range.first + 2) : range.last;
  if (quick) refVoxel = std::max(refVoxel, 0.3);
  std::vector<clay::Scene> frames;
  const auto a0 = Clock::now();
  for (int f = range.first; f <= last; ++f) frames.push_back(source.sceneAt(f));
  const double animate = seconds(a0, Clock::now()) / double(frames.size());
  const double automatic = clay::anim::volumeSpacing(frames.front());
  if (spacings.empty()) spacings = {automatic};
  std::vector<double> estimateTime(spacings.size(), 0.0);
  std::vector<std::vector<double>> firstEstimate(spacings.size());
  std::vector<double> firstReference;
  double largest = 0;  // the largest reference change from the first frame
  std::printf("frame object reference");
  for (double h : spacings) std::printf(" est(h=%g) error change(ref,est)", h);
  std::printf("\n");
  for (size_t k = 0; k < frames.size(); ++k) {
    const std::vector<double> ref = clay::vdb::objectVoxelVolumes(frames[k], refVoxel);
    if (k == 0) firstReference = ref;
    std::vector<std::vector<double>> est;
    for (size_t s = 0; s < spacings.size(); ++s) {
      const auto t0 = Clock::now();
      est.push_back(clay::anim::estimateVolumes(frames[k], spacings[s]).objects);
      estimateTime[s] += seconds(t0, Clock::now());
      if (k == 0) firstEstimate[s] = est.back();
    }
    for (size_t o = 0; o < ref.size(); ++o) {
      largest = std::max(largest, std::abs(ref[o] / firstReference[o] - 1));
      std::printf("%d %s %.5g", range.first + int(k), frames[k].objects[o].name.c_str(), ref[o]);
      for (size_t s = 0; s < spacings.size(); ++s) {
        std::printf(" %.5g %+.3f%% %+.3f%%,%+.3f%%", est[s][o], 100 * (est[s][o] / ref[o] - 1),
                    100 * (ref[o] / firstReference[o] - 1),
                    100 * (est[s][o] / firstEstimate[s][o] - 1));
      }
      std::printf("\n");
    }
  }
  std::printf("animation: %.4f s a frame; automatic spacing %g\n", animate, automatic);
  for (size_t s = 0; s < spacings.size(); ++s) {
    std::printf("estimate at h = %g: %.4f s a frame\n", spacings[s],
                estimateTime[s] / double(frames.size()));
  }
  std::printf("largest reference change from the first frame: %.3f%%\n", 100 * largest);
  if (maxChange >= 0 && largest > maxChange) {
    std::fprintf(stderr, "clay_volume_bench: a volume changed by %.3f%% > %.3f%%\n", 100 * largest,
                 100 * maxChange);
    return 1;
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "clay_volume_bench: %s\n", e.what());
  return 1;
}
