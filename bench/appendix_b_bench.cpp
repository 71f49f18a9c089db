// SPDX-License-Identifier: Apache-2.0
// Thesis Appendix B, "Speeding Up Grid-Data Generation for Polygonisation of Implicit
// Surfaces", re-run on Clay's sparse grids, and taken beyond it.
//
// The world is 100³ units at voxel size 1 (grid points at the integer coordinates 0..100),
// with primitives of equal radius R placed uniformly at random in the central cube
// [25,75]³, POV potential, strength 1, iso 0.5. Three ways of producing a frame's grid data:
//
//   naive        every primitive evaluated at every one of the 101³ grid points into a
//                dense array, no culling (the thesis's naive method), over z-slabs in
//                parallel. In abc mode each point's component sums go through the same ABC
//                rule (combineTerms) as the sampler's.
//   full sparse  clay::vdb::FrameSampler::sampleFull: only voxels inside some primitive's
//                area of influence (the thesis's update method built from scratch).
//   incremental  FrameSampler::update on a sampler kept across frames: only the old and
//                new areas of influence of the primitives that moved are re-evaluated.
//
// Static experiment (thesis Tables 1-2): 32 and 128 primitives, R = 10..90.
// Animation experiment (Tables 3-8): 10 frames; each frame a random subset of `moved`
// primitives (fixed seed) is translated by a random direction, length uniform in [1, 2].
// Every configuration runs in two modes: blob (all primitives one component, the
// thesis's setting) and abc (each primitive its own object: no blending, collisions
// everywhere). Once per animation configuration the incremental grids are compared bit
// for bit with a full resample of the same frame; any difference exits with status 1.
//
//   clay_appendix_b_bench [--quick] [--mode blob|abc|both] [--tables static,animation]
//                         [--repeat N] [--budget SECONDS] [--max-gb GB] [--frames N]
//                         [--count N] [--radius R] [--moved M] [--no-naive]
//   clay_appendix_b_bench --write-scene DIR [--count N] [--radius R] [--moved M] [--frames N]
//
// --budget (default 12 s) is a soft limit per configuration: repetitions stop when the next
// one would exceed it, and in the animation a method is averaged over fewer frames (at least
// 3) once it has used its share of it (naive and full a quarter each, incremental half; the
// grids are then verified at the last frame the incremental sampler reached). A frame's cost
// hardly depends on which frame it is. --max-gb skips the sparse
// methods of a configuration whose estimated sampler memory exceeds it. --count, --radius,
// --moved run only the configurations with that value, and --no-naive skips the naive
// method (both for profiling). --write-scene writes the blob-mode animation of one
// configuration (default 128 primitives, R = 25, 100 moved, 10 frames: Figs B.3 and B.5) as
// DIR/scene.model and DIR/scene.motion.jsonl for clay render, and times nothing.
//
// Markdown tables on stdout, progress on stderr. docs/benchmarks/appendix-b.md records a
// full run.
#include "bench/appendix_b_options.h"
#include "bench/appendix_b_scene.h"
#include "bench/appendix_b_support.h"

namespace {

struct StaticResult {
  double radius = 0;
  Stat naive, full;
  SampleStats stats;
  int reps = 0;
  bool skipped = false;
  double estGb = 0;
  double maxDiff = NAN;
  std::uint64_t overTol = 0;
};

StaticResult runStatic(const Options& opt, Mode mode, int count, double radius) {
  StaticResult res;
  res.radius = radius;
  const Scene scene =
      makeScene(randomCentres(count, kSceneSeed + std::uint64_t(count)), radius, mode);
  res.estGb = samplerBytes(scene) / 1e9;
  res.skipped = res.estGb > opt.maxGb;
  std::vector<float> dense;
  std::vector<Times> naiveMs, fullMs;
  const auto start = Clock::now();
  for (int r = 0; r < opt.repeat; ++r) {
    if (opt.naive) {
      const Stopwatch naiveClock;
      naiveDense(scene, dense);
      naiveMs.push_back(naiveClock.elapsed());
    }
    if (!res.skipped) {
      // The update method built from scratch: a fresh sampler, its construction and the
      // whole sample timed; the previous one is destroyed before the clock starts.
      std::optional<FrameSampler> sampler;
      sampler.emplace(clay::vdb::SamplerOptions{kVoxelSize, clay::BlendingRule::Conditional});
      const Stopwatch fullClock;
      res.stats = sampler->sampleFull(scene);
      fullMs.push_back(fullClock.elapsed());
      if (r == 0 && opt.naive) {
        const auto [worst, over] = compareDense(dense, *sampler->frame().field, 1e-5);
        res.maxDiff = worst;
        res.overTol = over;
      }
      const auto t1 = Clock::now();
      sampler.reset();
      if (r == 0) {
        std::fprintf(stderr, "    (sampler destruction %.0f ms, not timed)\n", msSince(t1));
      }
    }
    ++res.reps;
    const double elapsed = seconds(start);
    if (elapsed / res.reps * (res.reps + 1) > opt.budget) break;
  }
  res.naive = summarise(naiveMs);
  res.full = summarise(fullMs);
  std::fprintf(stderr, "  static %s N=%d R=%g: naive %s ms, full %s ms, %d reps%s\n",
               modeName(mode), count, radius, fmtMs(res.naive.median).c_str(),
               fmtMs(res.full.median).c_str(), res.reps,
               res.skipped ? " (sparse skipped: memory)" : "");
  return res;
}

void printStatic(Mode mode, int count, const std::vector<StaticResult>& rs) {
  Table t;
  t.title = "#### " + tableLabel(count, 0, false) + " (" + modeName(mode) + "): static image, " +
            std::to_string(count) + " primitives [ms]";
  t.header = {"method \\ radius"};
  for (const auto& r : rs) t.header.push_back(fmtCount(r.radius));
  std::vector<std::string> naive{"naive dense"}, full{"full sparse (= update, from scratch)"},
      ratio{"naive / full sparse"}, cpuRatio{"naive / full sparse, CPU time"},
      cpuN{"naive dense, CPU ms"}, cpuF{"full sparse, CPU ms"}, bestN{"best naive"},
      bestF{"best full sparse"}, active{"active voxels (sparse)"}, evals{"evaluations (sparse)"},
      combined{"combined voxels (sparse)"}, diff{"max \\|naive − sparse\\| in world"},
      reps{"repetitions"};
  for (const auto& r : rs) {
    naive.push_back(fmtMs(r.naive.median));
    full.push_back(r.skipped ? "skipped" : fmtMs(r.full.median));
    ratio.push_back(fmtRatio(r.naive.median, r.full.median));
    cpuRatio.push_back(fmtRatio(r.naive.cpu, r.full.cpu));
    cpuN.push_back(fmtMs(r.naive.cpu));
    cpuF.push_back(fmtMs(r.full.cpu));
    bestN.push_back(fmtMs(r.naive.best));
    bestF.push_back(fmtMs(r.full.best));
    active.push_back(r.skipped ? "—" : fmtCount(double(r.stats.activeVoxels)));
    evals.push_back(r.skipped ? "—" : fmtCount(double(r.stats.evaluations)));
    combined.push_back(r.skipped ? "—" : fmtCount(double(r.stats.combinedVoxels)));
    diff.push_back(std::isnan(r.maxDiff)
                       ? "—"
                       : fmtSci(r.maxDiff) +
                             (r.overTol ? " (" + std::to_string(r.overTol) + " > 1e-5)" : ""));
    reps.push_back(std::to_string(r.reps));
  }
  t.rows = {naive, full,   ratio, cpuRatio, cpuN, cpuF, bestN,
            bestF, active, evals, combined, diff, reps};
  t.notes.push_back(
      "Wall clock, median of the repetitions (CPU-time rows: process CPU time, "
      "all threads); naive: " +
      std::to_string(count) + " × 101³ = " + fmtCount(double(count) * kPoints * kPoints * kPoints) +
      " evaluations. The sparse grids are not clipped to the world box: a "
      "primitive's whole ball is sampled.");
  t.print();
}

// ---------------------------------------------------------------------------------------
// Animation experiment

struct AnimResult {
  int moved = 0;
  Stat naive, full, inc;
  double fullEvals = 0, fullCombined = 0, incEvals = 0, incCombined = 0, active = 0;
  int reps = 0;
  int naiveFrames = 0, fullFrames = 0, incFrames = 0;
  bool skipped = false;
  bool verified = false;
};

AnimResult runAnimation(const Options& opt, Mode mode, int count, double radius, int moved) {
  AnimResult res;
  res.moved = moved;
  const std::vector<Scene> frames = animationScenes(count, radius, moved, opt.frames, mode);
  // Two samplers live at once (plus a transient copy of the full one's sums).
  res.skipped = 3.0 * samplerBytes(frames[0]) / 1e9 > opt.maxGb;
  if (res.skipped) {
    std::fprintf(stderr, "  anim %s N=%d R=%g moved=%d: skipped (memory)\n", modeName(mode), count,
                 radius, moved);
    return res;
  }
  // The update itself is what is measured: no switch to a full resample.
  clay::vdb::SamplerOptions so{kVoxelSize, clay::BlendingRule::Conditional};
  so.policy = clay::vdb::UpdatePolicy::Incremental;
  // The cost of a frame hardly depends on which frame it is: when a configuration is slow,
  // each method is averaged over its first frames only (at least kMinFrames), once it has
  // used its share of the budget (naive and full a quarter each, incremental half).
  constexpr int kMinFrames = 3;
  const double methodBudgetMs = opt.budget * 1000.0 / 4.0;
  std::vector<float> dense;
  std::vector<Times> naiveMs, fullMs, incMs;
  const auto start = Clock::now();
  for (int r = 0; r < opt.repeat; ++r) {
    Times sum;
    int done = 0;
    for (int f = 1; f <= opt.frames && opt.naive; ++f) {
      const Stopwatch clock;
      naiveDense(frames[static_cast<size_t>(f)], dense);
      sum += clock.elapsed();
      ++done;
      if (done >= kMinFrames && sum.wall > methodBudgetMs) break;
    }
    if (done > 0) naiveMs.push_back(sum / done);
    res.naiveFrames = done;

    // A renderer resampling every frame with the same sampler.
    FrameSampler full(so);
    sum = Times{};
    done = 0;
    double evals = 0, combined = 0;
    for (int f = 1; f <= opt.frames; ++f) {
      const Stopwatch clock;
      const SampleStats st = full.sampleFull(frames[static_cast<size_t>(f)]);
      sum += clock.elapsed();
      ++done;
      evals += double(st.evaluations);
      combined += double(st.combinedVoxels);
      if (done >= kMinFrames && sum.wall > methodBudgetMs) break;
    }
    fullMs.push_back(sum / done);
    res.fullFrames = done;
    res.fullEvals = evals / done;
    res.fullCombined = combined / done;

    // The incremental update: frame 0 is a full sample, not counted.
    FrameSampler inc(so);
    inc.update(frames[0]);
    sum = Times{};
    evals = 0;
    combined = 0;
    done = 0;
    for (int f = 1; f <= opt.frames; ++f) {
      const Stopwatch clock;
      const SampleStats st = inc.update(frames[static_cast<size_t>(f)]);
      sum += clock.elapsed();
      ++done;
      if (st.full) {
        std::fprintf(stderr, "error: update resampled everything at frame %d (%s)\n", f,
                     st.fullReason.c_str());
        std::exit(1);
      }
      evals += double(st.evaluations);
      combined += double(st.combinedVoxels);
      if (done >= kMinFrames && sum.wall > 2.0 * methodBudgetMs) break;
    }
    incMs.push_back(sum / done);
    res.incFrames = done;
    res.incEvals = evals / done;
    res.incCombined = combined / done;

    if (r == 0) {
      // The incremental sampler is at frame `done`: its grids must be a full resample's.
      if (res.fullFrames != done) full.sampleFull(frames[static_cast<size_t>(done)]);
      res.active = double(full.frame().field->activeVoxelCount());
      if (auto d = frameDifference(inc.frame(), full.frame())) {
        std::fprintf(stderr,
                     "error: %s N=%d R=%g moved=%d: incremental grids differ from a full "
                     "resample: %s\n",
                     modeName(mode), count, radius, moved, d->c_str());
        std::exit(1);
      }
      res.verified = true;
    }
    ++res.reps;
    const double elapsed = seconds(start);
    if (elapsed / res.reps * (res.reps + 1) > opt.budget) break;
  }
  res.naive = summarise(naiveMs);
  res.full = summarise(fullMs);
  res.inc = summarise(incMs);
  std::fprintf(stderr,
               "  anim %s N=%d R=%g moved=%d: naive %s, full %s, incremental %s ms/frame, %d "
               "reps, verified\n",
               modeName(mode), count, radius, moved, fmtMs(res.naive.median).c_str(),
               fmtMs(res.full.median).c_str(), fmtMs(res.inc.median).c_str(), res.reps);
  return res;
}

void printAnimation(const Options& opt, Mode mode, int count, double radius,
                    const std::vector<AnimResult>& rs) {
  Table t;
  char title[200];
  std::snprintf(title, sizeof title,
                "#### %s (%s): animation, %d primitives, radius %g [ms per frame]",
                tableLabel(count, radius, true).c_str(), modeName(mode), count, radius);
  t.title = title;
  t.header = {"method \\ moved"};
  for (const auto& r : rs) t.header.push_back(std::to_string(r.moved));
  std::vector<std::string> naive{"naive dense"}, full{"full sparse"}, inc{"incremental"},
      fi{"full / incremental"}, ni{"naive / incremental"}, nf{"naive / full"},
      fiC{"full / incremental, CPU time"}, niC{"naive / incremental, CPU time"},
      nfC{"naive / full, CPU time"}, cpuN{"naive dense, CPU ms"}, cpuF{"full sparse, CPU ms"},
      cpuI{"incremental, CPU ms"}, bestI{"best incremental"}, fe{"evaluations/frame, full"},
      ie{"evaluations/frame, incremental"}, fc{"combined voxels/frame, full"},
      ic{"combined voxels/frame, incremental"}, reps{"repetitions"},
      timed{"frames timed: naive / full / incremental"}, ver{"incremental == full"};
  for (const auto& r : rs) {
    naive.push_back(fmtMs(r.naive.median));
    full.push_back(r.skipped ? "skipped" : fmtMs(r.full.median));
    inc.push_back(r.skipped ? "skipped" : fmtMs(r.inc.median));
    fi.push_back(fmtRatio(r.full.median, r.inc.median));
    ni.push_back(fmtRatio(r.naive.median, r.inc.median));
    nf.push_back(fmtRatio(r.naive.median, r.full.median));
    fiC.push_back(fmtRatio(r.full.cpu, r.inc.cpu));
    niC.push_back(fmtRatio(r.naive.cpu, r.inc.cpu));
    nfC.push_back(fmtRatio(r.naive.cpu, r.full.cpu));
    cpuN.push_back(fmtMs(r.naive.cpu));
    cpuF.push_back(fmtMs(r.full.cpu));
    cpuI.push_back(fmtMs(r.inc.cpu));
    bestI.push_back(fmtMs(r.inc.best));
    fe.push_back(fmtCount(r.fullEvals));
    ie.push_back(fmtCount(r.incEvals));
    fc.push_back(fmtCount(r.fullCombined));
    ic.push_back(fmtCount(r.incCombined));
    reps.push_back(std::to_string(r.reps));
    timed.push_back(std::to_string(r.naiveFrames) + " / " + std::to_string(r.fullFrames) + " / " +
                    std::to_string(r.incFrames));
    ver.push_back(r.verified ? "verified" : "—");
  }
  t.rows = {naive, full, inc,   fi, ni, nf, fiC, niC,  nfC,   cpuN,
            cpuF,  cpuI, bestI, fe, ie, fc, ic,  reps, timed, ver};
  char note[300];
  std::snprintf(note, sizeof note,
                "Per-frame wall time averaged over the frames timed (of %d), median of the "
                "repetitions "
                "(CPU-time rows: process CPU time, all threads). Active voxels in the "
                "last column's verified frame: %s.",
                opt.frames, rs.empty() ? "—" : fmtCount(rs.back().active).c_str());
  t.notes.push_back(note);
  t.print();
}

// ---------------------------------------------------------------------------------------

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  if (const std::optional<int> status = parseOptions(argc, argv, opt)) return *status;
  if (!opt.writeScene.empty()) {
    const int count = opt.onlyCount ? opt.onlyCount : 128;
    const double radius = opt.onlyRadius != 0 ? opt.onlyRadius : 25.0;
    if (count < 1 || !(radius > 0) || opt.onlyMoved < 0) return usage(argv[0], 2);
    try {
      writeScene(opt.writeScene, count, radius, opt.onlyMoved ? opt.onlyMoved : 100, opt.frames);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "clay_appendix_b_bench: %s\n", e.what());
      return 1;
    }
    return 0;
  }
  openvdb::initialize();

  std::vector<int> staticCounts{32, 128};
  std::vector<double> staticRadii{10, 20, 30, 40, 50, 60, 70, 80, 90};
  struct AnimSet {
    int count;
    std::vector<double> radii;
    std::vector<int> moved;
  };
  std::vector<AnimSet> animSets{
      {32, {20, 40, 50}, {10, 20, 30}},
      {128, {20, 40, 50}, {10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120}}};
  if (opt.quick) {
    staticCounts = {8};
    staticRadii = {10, 20};
    animSets = {{8, {20}, {2, 4}}};
    opt.frames = std::min(opt.frames, 3);
    opt.repeat = 1;
  }
  auto keep = [](auto& v, auto only) {
    if (only != 0)
      v.erase(std::remove_if(v.begin(), v.end(), [&](auto x) { return x != only; }), v.end());
  };
  keep(staticCounts, opt.onlyCount);
  keep(staticRadii, opt.onlyRadius);
  animSets.erase(std::remove_if(animSets.begin(), animSets.end(),
                                [&](const AnimSet& a) {
                                  return opt.onlyCount != 0 && a.count != opt.onlyCount;
                                }),
                 animSets.end());
  for (auto& set : animSets) {
    keep(set.radii, opt.onlyRadius);
    keep(set.moved, opt.onlyMoved);
  }
  std::vector<Mode> modes;
  if (opt.blob) modes.push_back(Mode::Blob);
  if (opt.abc) modes.push_back(Mode::Abc);

  std::printf("Machine: nproc %ld, %s; %s; command: `%s`\n\n", sysconf(_SC_NPROCESSORS_ONLN),
              cpuModel().c_str(), today().c_str(), opt.command.c_str());
  std::printf(
      "World [0,100]³ at voxel size 1, primitives uniform in [25,75]³, POV potential, "
      "strength 1, iso %g; scene seed %llu, move seed %llu; up to %d repetitions "
      "(fewer past %g s a configuration).\n\n",
      kIso, static_cast<unsigned long long>(kSceneSeed), static_cast<unsigned long long>(kMoveSeed),
      opt.repeat, opt.budget);
  std::fflush(stdout);

  try {
    for (const Mode mode : modes) {
      std::printf("### Mode %s (%s)\n\n", modeName(mode),
                  mode == Mode::Blob ? "all primitives in one component: plain blob summation"
                                     : "every primitive its own object: the full ABC field, "
                                       "collisions everywhere");
      if (opt.staticTables) {
        for (const int count : staticCounts) {
          std::vector<StaticResult> rs;
          for (const double radius : staticRadii) rs.push_back(runStatic(opt, mode, count, radius));
          printStatic(mode, count, rs);
        }
      }
      if (opt.animationTables) {
        for (const auto& set : animSets) {
          for (const double radius : set.radii) {
            std::vector<AnimResult> rs;
            for (const int moved : set.moved) {
              rs.push_back(runAnimation(opt, mode, set.count, radius, moved));
            }
            printAnimation(opt, mode, set.count, radius, rs);
          }
        }
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "clay_appendix_b_bench: %s\n", e.what());
    return 1;
  }
  std::printf("All incremental updates verified bit for bit against a full resample.\n");
  return 0;
}
