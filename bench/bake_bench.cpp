// SPDX-License-Identifier: Apache-2.0
// What a bake costs, frame by frame, the way `clay bake` spends it: each frame's motion from
// its neighbours, the sampler (sums, combine, union band) and the .vdb file written with
// Blosc while the next frame is sampled (the `write` column is the wait for it, the part
// the sampling did not hide). Ratios are measured in one run (docs/benchmarks/bake.md).
//
//   appendix-b   the thesis's Appendix B animation (128 primitives of radius 20 placed at
//                random, 10 of them moved a frame, voxel 1, 10 frames) in blob mode (one
//                component) and abc mode (every primitive its own object): the default
//                update against --full, every default grid; then `density` alone against
//                `surface` alone.
//   all-move     the same scenes with every primitive moving every frame: the default
//                update (which then resamples, being cheaper) against --full.
//   dancer       the Dancer's jump with hair (examples/dancer.model, dancer-jump-hair.anim,
//                71 + 80 primitives, all moving) at voxel 0.1: seconds a frame and peak memory.
//   contribution ns per primitive contribution of the sums stage, single thread, against the
//                naive dense loop's ns per evaluation.
//
//   clay_bake_bench [--quick] [--only appendix-b,all-move,dancer,contribution] [--repeat N]
#include <sys/resource.h>
#include <tbb/global_control.h>

#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include "anim/anim_parser.h"
#include "anim/animation.h"
#include "bench/appendix_b_support.h"
#include "core/scene_builder.h"
#include "core/scene_motion.h"
#include "frames/frame_write_queue.h"
#include "vdb/leaf_influence.h"
#include "vdb/leaf_rows.h"
#include "vdb/voxel_combine.h"

namespace {

namespace fs = std::filesystem;
using clay::vdb::GridSet;
using clay::vdb::UpdatePolicy;

struct BakeOptions {
  bool quick = false;
  int repeat = 3;
  std::string only;
  bool runs(const char* name) const { return only.empty() || only.find(name) != std::string::npos; }
};

// `clay bake`'s default grids: every one but the raw field (pipeline/grid_selection.h).
GridSet bakeDefaults() {
  GridSet g;
  g.field = false;
  return g;
}

struct FrameCost {
  double sums = 0, combine = 0, band = 0, motion = 0, write = 0, total = 0;  // ms a frame
  int resampled = 0;
  std::uint64_t contributions = 0;
  std::uint64_t combined = 0;  // voxels combined (stage 2), all frames after the first
};

// Bakes `scenes` as `clay bake` does (motion from the neighbours, sample, write) into a
// scratch directory; per-frame costs averaged over the frames after the first.
FrameCost bake(const std::vector<Scene>& scenes, double voxel, GridSet grids, UpdatePolicy policy,
               const fs::path& dir) {
  clay::vdb::SamplerOptions so(voxel);
  so.grids = grids;
  so.policy = policy;
  FrameSampler sampler(so);
  FrameCost cost;
  const int n = static_cast<int>(scenes.size());
  // As clay bake does: frame N is written while frame N+1 is sampled. `write` is the wait
  // for the frame before, the part of writing that sampling did not hide.
  clay::frames::FrameWriteQueue queue;
  Clock::time_point start;
  for (int f = 0; f < n; ++f) {
    const auto t0 = Clock::now();
    if (f == 1) start = t0;  // the first frame is a full sample whatever the policy
    const clay::SceneMotion motion =
        clay::estimateMotion(f > 0 ? &scenes[size_t(f - 1)] : nullptr, scenes[size_t(f)],
                             f + 1 < n ? &scenes[size_t(f + 1)] : nullptr, 24.0);
    const double motionMs = msSince(t0);
    const SampleStats st = sampler.update(scenes[size_t(f)], &motion);
    const auto t1 = Clock::now();
    clay::frames::Frame out = sampler.frame();
    out.meta.fileNumber = f;
    queue.push((dir / ("f." + std::to_string(f) + ".vdb")).string(), std::move(out), {}, {});
    const double writeMs = msSince(t1);
    if (f == 0) continue;
    cost.motion += motionMs;
    cost.sums += 1e3 * st.sumsSeconds;
    cost.combine += 1e3 * st.combineSeconds;
    cost.band += 1e3 * st.bandSeconds;
    cost.write += writeMs;
    cost.resampled += st.full;
    cost.contributions += st.evaluations;
    cost.combined += st.combinedVoxels;
  }
  const auto t2 = Clock::now();
  queue.drain();
  cost.write += msSince(t2);
  cost.total = msSince(start);
  const double frames = n - 1;
  for (double* v :
       {&cost.motion, &cost.sums, &cost.combine, &cost.band, &cost.write, &cost.total}) {
    *v /= frames;
  }
  return cost;
}

// The best of `repeat` runs by total time (the machine is shared: the fastest run is the one
// least disturbed).
FrameCost bestOf(int repeat, const std::vector<Scene>& scenes, double voxel, GridSet grids,
                 UpdatePolicy policy, const fs::path& dir) {
  std::optional<FrameCost> best;
  for (int r = 0; r < repeat; ++r) {
    const FrameCost c = bake(scenes, voxel, grids, policy, dir);
    if (!best || c.total < best->total) best = c;
  }
  return *best;
}

void printRow(const char* what, const FrameCost& c) {
  std::printf("| %s | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %d |\n", what, c.total, c.sums,
              c.combine, c.band, c.write, c.motion, c.resampled);
}

void printHeader() {
  std::printf("| run | ms a frame | sums | combine | band | write | motion | resampled frames |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|\n");
}

std::vector<Scene> appendixScenes(Mode mode, int moved, int frames) {
  const auto centres = randomCentres(128, kSceneSeed + 128);
  const auto positions = animate(centres, moved, frames, kMoveSeed);
  std::vector<Scene> scenes;
  Scene s = makeScene(centres, 20.0, mode);
  for (const auto& frame : positions) {
    for (size_t i = 0; i < frame.size(); ++i) movePrimitive(s, i, frame[i]);
    scenes.push_back(s);
  }
  return scenes;
}

// The share of the influenced voxels that an exact update must recombine at least: those
// within one voxel of a primitive that moved (its old or new ball). Every 2nd voxel along
// each axis, frames after the first. Velocity changes widen it further.
double changedShare(const std::vector<Scene>& scenes) {
  std::uint64_t influenced = 0, changed = 0;
  for (size_t f = 1; f < scenes.size(); ++f) {
    const auto& now = scenes[f].primitives;
    const auto& before = scenes[f - 1].primitives;
    std::vector<std::pair<Vec3, double>> moved;
    for (size_t i = 0; i < now.size(); ++i) {
      if (now[i].center == before[i].center) continue;
      moved.emplace_back(now[i].center, now[i].radius() + kVoxelSize);
      moved.emplace_back(before[i].center, before[i].radius() + kVoxelSize);
    }
    for (double x = 0.5; x < 100.0; x += 2.0) {
      for (double y = 0.5; y < 100.0; y += 2.0) {
        for (double z = 0.5; z < 100.0; z += 2.0) {
          const Vec3 p(x, y, z);
          const auto within = [&p](const Vec3& c, double r) {
            return (p - c).squaredNorm() < r * r;
          };
          bool any = false;
          for (const Primitive& q : now) {
            if ((any = within(q.center, q.radius()))) break;
          }
          if (!any) continue;
          ++influenced;
          for (const auto& [c, r] : moved) {
            if (within(c, r)) {
              ++changed;
              break;
            }
          }
        }
      }
    }
  }
  return influenced ? double(changed) / double(influenced) : 0.0;
}

void appendixB(const BakeOptions& opt, const fs::path& dir, bool allMove) {
  const int frames = opt.quick ? 3 : 10;
  for (Mode mode : {Mode::Blob, Mode::Abc}) {
    const auto scenes = appendixScenes(mode, allMove ? 128 : 10, frames);
    std::printf("\n### %s, 128 primitives of radius 20, %s moved a frame, voxel 1, %d frames\n\n",
                modeName(mode), allMove ? "all" : "10", frames);
    printHeader();
    const FrameCost inc =
        bestOf(opt.repeat, scenes, kVoxelSize, bakeDefaults(), UpdatePolicy::Auto, dir);
    const FrameCost full =
        bestOf(opt.repeat, scenes, kVoxelSize, bakeDefaults(), UpdatePolicy::Full, dir);
    printRow("default (update or resample, every default grid)", inc);
    printRow("--full (every default grid)", full);
    std::printf(
        "\nfull / default: %.2fx a frame; the update combines %.2fx fewer voxels and "
        "computes %.2fx fewer contributions than a resample\n",
        full.total / inc.total, double(full.combined) / double(inc.combined),
        double(full.contributions) / double(inc.contributions));
    if (allMove) continue;
    const double share = changedShare(scenes);
    std::printf(
        "A moved primitive's old or new ball holds %.0f%% of the influenced voxels a "
        "frame: no exact update can be more than %.2fx cheaper than a resample in "
        "stage 2 and 3 work\n",
        100.0 * share, 1.0 / share);
    const GridSet densityOnly{true, false, false, false, false, false};
    const GridSet surfaceOnly{false, true, false, false, false, false};
    const FrameCost d =
        bestOf(opt.repeat, scenes, kVoxelSize, densityOnly, UpdatePolicy::Auto, dir);
    const FrameCost s =
        bestOf(opt.repeat, scenes, kVoxelSize, surfaceOnly, UpdatePolicy::Auto, dir);
    std::printf("\n");
    printHeader();
    printRow("density alone", d);
    printRow("surface alone", s);
    std::printf("\nsurface / density: %.2fx a frame\n", s.total / d.total);
  }
}

long peakRssKb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

void dancer(const BakeOptions& opt, const fs::path& dir) {
  const std::string src = CLAY_SOURCE_DIR;
  const Scene model = clay::loadScene(src + "/examples/dancer.model");
  clay::anim::AnimationSource anim(
      model, clay::anim::loadAnimation(src + "/examples/dancer-jump-hair.anim", model, {}));
  const int last = opt.quick ? 3 : 12;
  std::vector<Scene> scenes;
  for (int f = 0; f <= last; ++f) scenes.push_back(anim.sceneAt(f));
  const double voxel = opt.quick ? 0.3 : 0.1;
  std::printf("\n### The Dancer's jump with hair, voxel %g, frames 1-%d\n\n", voxel, last);
  printHeader();
  const FrameCost c = bake(scenes, voxel, bakeDefaults(), UpdatePolicy::Auto, dir);
  printRow("default, every default grid", c);
  std::printf("\n%.2f s a frame; peak resident memory %.0f MB\n", c.total / 1e3,
              double(peakRssKb()) / 1e3);
}

void contribution(const BakeOptions& opt) {
  const tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  const auto centres = randomCentres(opt.quick ? 8 : 128, kSceneSeed + 128);
  const Scene scene = makeScene(centres, 20.0, Mode::Blob);
  // Stage 1 alone, leaf after leaf as the pass runs it: every leaf's primitives summed over
  // the whole leaf (gatherSums), on one thread.
  const clay::vdb::LeafInfluence influence(scene, kVoxelSize);
  std::vector<int> componentOf;
  std::vector<double> strengths;
  std::vector<std::uint32_t> counts;
  for (std::size_t c = 0; c < scene.components.size(); ++c) {
    const auto& comp = scene.components[c];
    double sum = 0;
    for (std::uint32_t k = 0; k < comp.primitiveCount; ++k) {
      componentOf.push_back(int(c));
      sum += std::abs(scene.primitives[comp.firstPrimitive + k].strength());
    }
    strengths.push_back(sum);
    counts.push_back(comp.primitiveCount);
  }
  const std::vector<Vec3> colours(scene.components.size(), Vec3::Zero());
  const clay::vdb::CombineContext context{
      scene.primitives,
      componentOf,
      clay::vdb::FixedPoint(clay::vdb::FixedPoint::fractionBitsFor(strengths, counts)),
      scene.blending,
      scene.iso,
      clay::BlendingRule::Conditional,
      kVoxelSize,
      colours,
      nullptr,
      scene.contact,
      nullptr};
  double best = 1e300;
  std::uint64_t evaluations = 0;
  for (int r = 0; r < opt.repeat; ++r) {
    clay::vdb::CombineScratch scratch;
    std::uint64_t e = 0;
    const auto t0 = Clock::now();
    for (std::size_t k = 0; k < influence.leafCount(); ++k) {
      const openvdb::Coord o = influence.origin(k);
      e += clay::vdb::gatherSums(context, o, openvdb::CoordBBox::createCube(o, 8),
                                 influence.begin(k), influence.end(k), scratch);
    }
    best = std::min(best, seconds(t0));
    evaluations = e;
  }
  std::vector<float> dense;
  double naive = 1e300;
  for (int r = 0; r < opt.repeat; ++r) {
    const auto t0 = Clock::now();
    naiveDense(scene, dense);
    naive = std::min(naive, seconds(t0));
  }
  const double naiveEvaluations = double(scene.primitives.size()) * kPoints * kPoints * kPoints;
  std::printf("\n### One thread: a sparse contribution against a naive dense evaluation\n\n");
  std::printf("The sums' vector kernel runs on %s (vdb/leaf_rows.h).\n\n",
              clay::vdb::leafRowsTarget());
  std::printf("| method | evaluations | seconds | ns each |\n|---|---:|---:|---:|\n");
  std::printf("| sparse sums (gatherSums leaf by leaf, blob, R = 20) | %llu | %.3f | %.2f |\n",
              static_cast<unsigned long long>(evaluations), best, 1e9 * best / double(evaluations));
  std::printf("| naive dense | %.0f | %.3f | %.2f |\n", naiveEvaluations, naive,
              1e9 * naive / naiveEvaluations);
}

}  // namespace

int main(int argc, char** argv) {
  BakeOptions opt;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") {
      opt.quick = true;
      opt.repeat = 1;
    } else if (a == "--only" && i + 1 < argc) {
      opt.only = argv[++i];
    } else if (a == "--repeat" && i + 1 < argc) {
      opt.repeat = std::max(1, std::atoi(argv[++i]));
    } else {
      std::fprintf(stderr, "usage: clay_bake_bench [--quick] [--only LIST] [--repeat N]\n");
      return 2;
    }
  }
  openvdb::initialize();
  const fs::path dir =
      fs::temp_directory_path() / ("clay-bake-bench-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::printf("# clay_bake_bench%s\n", opt.quick ? " --quick" : "");
  if (opt.runs("appendix-b")) appendixB(opt, dir, false);
  if (opt.runs("all-move")) appendixB(opt, dir, true);
  if (opt.runs("dancer")) dancer(opt, dir);
  if (opt.runs("contribution")) contribution(opt);
  fs::remove_all(dir);
  return 0;
}
