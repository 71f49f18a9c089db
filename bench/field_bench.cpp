// SPDX-License-Identifier: Apache-2.0
// Field benchmark: evaluations per second of the ABC scene field (core/field.h) on the
// Dancer, against a plain blob sum of the same primitives, a brute-force sum without the
// spatial index, and a scaling series of k Dancers side by side.
//
//   build/bench/clay_field_bench [--model PATH] [--benchmark_* flags]
//
// Before the benchmarks run it prints a summary measured with std::chrono in the same run
// (evaluations/s, the ratios ABC/blob-sum and index/brute-force, the grid's parameters).
// docs/benchmarks/field.md records the figures.
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <memory>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "core/field.h"
#include "core/math.h"
#include "core/scene.h"
#include "core/scene_builder.h"

namespace {

using clay::Aabb;
using clay::Scene;
using clay::SceneField;
using clay::Vec3;

constexpr size_t kPointCount = size_t{1} << 16;  // points per benchmark set
constexpr std::uint64_t kSeed = 20240611;        // fixed: every run sees the same points
constexpr int kSummaryPasses = 5;                // 5 x 65536 = 327680 evaluations each

/// `n` points uniformly distributed in `box`, from a fixed seed.
std::vector<Vec3> randomPoints(const Aabb& box, size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(box.min.x(), box.max.x());
  std::uniform_real_distribution<double> uy(box.min.y(), box.max.y());
  std::uniform_real_distribution<double> uz(box.min.z(), box.max.z());
  std::vector<Vec3> points;
  points.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    const double x = ux(rng);
    const double y = uy(rng);
    const double z = uz(rng);
    points.emplace_back(x, y, z);
  }
  return points;
}

/// The baseline: every world primitive of `scene` in one component (world = identity), so
/// the field is the plain sum of all primitives. Same iso.
Scene oneComponentScene(const Scene& scene) {
  Scene blob;
  blob.iso = scene.iso;
  blob.sourceFile = scene.sourceFile;
  clay::SceneObject object;
  object.name = scene.objects.empty() ? std::string("Blob") : scene.objects.front().name;
  object.components = {0};
  object.anchor = 0;
  object.order = {0};
  object.parent = {-1};
  object.parentEdge = {-1};
  blob.objects.push_back(object);
  clay::SceneComponent all;
  all.name = object.name + "/all";
  all.definition = "all";
  all.object = 0;
  if (!scene.components.empty()) all.colour = scene.components.front().colour;
  all.world = clay::Mat4::Identity();
  blob.addComponent(all, scene.primitives);  // blending graph: size 1, no pairs
  blob.validate();
  return blob;
}

/// `k` copies of `scene` as separate objects in a row along x, each shifted by the width
/// of the influence bounds (influence areas touch at most; copies never interact). Blending
/// pairs are copied within each copy; components of different copies are unblendable.
Scene replicated(const Scene& scene, int k) {
  const Aabb box = scene.influenceBounds();
  const double step = box.max.x() - box.min.x();
  const auto nc = static_cast<int>(scene.components.size());
  const auto pairs = scene.blending.pairs();
  Scene out;
  out.iso = scene.iso;
  out.sourceFile = scene.sourceFile;
  for (int copy = 0; copy < k; ++copy) {
    const int objOffset = copy * static_cast<int>(scene.objects.size());
    const int compOffset = copy * nc;
    const std::string suffix = fmt::format("#{}", copy + 1);
    const clay::Mat4 shift =
        clay::translationMatrix(Vec3(static_cast<double>(copy) * step, 0.0, 0.0));
    for (const auto& c : scene.components) {
      clay::SceneComponent cc = c;
      // "Dancer/head" -> "Dancer#3/head".
      const auto slash = cc.name.find('/');
      cc.name = slash == std::string::npos
                    ? cc.name + suffix
                    : cc.name.substr(0, slash) + suffix + cc.name.substr(slash);
      cc.object = c.object + objOffset;
      cc.world = c.world * shift;  // row vectors: the component's placement, then the shift
      const auto first = scene.localPrimitives.begin() + c.firstPrimitive;
      const std::vector<clay::Primitive> local(first, first + c.primitiveCount);
      out.addComponent(cc, local);
    }
    for (const auto& [a, b] : pairs) out.blending.addPair(a + compOffset, b + compOffset);
    for (const auto& o : scene.objects) {
      clay::SceneObject oo = o;
      oo.name += suffix;
      for (int& c : oo.components) c += compOffset;
      if (oo.anchor >= 0) oo.anchor += compOffset;
      for (int& c : oo.order) c += compOffset;
      for (int& c : oo.parent) {
        if (c >= 0) c += compOffset;
      }
      for (auto& e : oo.edges) {
        e.joint += compOffset;
        e.link += compOffset;
      }
      out.objects.push_back(oo);
    }
  }
  out.validate();
  return out;
}

/// The brute-force reference: the sum of every primitive, no spatial index. For a
/// one-component scene with positive strengths it is the scene field.
double bruteForceSum(const std::vector<clay::Primitive>& prims, const Vec3& p) {
  double sum = 0.0;
  for (const auto& q : prims) sum += q.value(p);
  return sum;
}

/// Evaluations per second of `eval` over one pass of `points` (wall clock, after the
/// caller's warm-up).
template <class F>
double passRate(const std::vector<Vec3>& points, F&& eval) {
  double sink = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  for (const auto& p : points) sink += eval(p);
  const auto t1 = std::chrono::steady_clock::now();
  benchmark::DoNotOptimize(sink);
  return static_cast<double>(points.size()) / std::chrono::duration<double>(t1 - t0).count();
}

void setItems(benchmark::State& state, size_t perIteration) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(perIteration));
}

void benchValue(benchmark::State& state, const SceneField& field, const std::vector<Vec3>& points) {
  for (auto _ : state) {
    double sum = 0.0;
    for (const auto& p : points) sum += field.value(p);
    benchmark::DoNotOptimize(sum);
  }
  setItems(state, points.size());
}

void benchSample(benchmark::State& state, const SceneField& field,
                 const std::vector<Vec3>& points) {
  for (auto _ : state) {
    double sum = 0.0;
    for (const auto& p : points) {
      const clay::FieldSample s = field.sample(p);
      sum += s.value + s.gradient.x() + s.gradient.y() + s.gradient.z() + s.component;
    }
    benchmark::DoNotOptimize(sum);
  }
  setItems(state, points.size());
}

void benchBruteForce(benchmark::State& state, const Scene& scene, const std::vector<Vec3>& points) {
  for (auto _ : state) {
    double sum = 0.0;
    for (const auto& p : points) sum += bruteForceSum(scene.primitives, p);
    benchmark::DoNotOptimize(sum);
  }
  setItems(state, points.size());
}

/// Mean number of index candidates (primitives listed in the point's cell) per point.
double meanCandidates(const SceneField& field, const std::vector<Vec3>& points) {
  size_t total = 0;
  for (const auto& p : points) field.index().forEachCandidate(p, [&](std::uint32_t) { ++total; });
  return static_cast<double>(total) / static_cast<double>(points.size());
}

/// Fraction of points where the field is positive.
double insideFraction(const SceneField& field, const std::vector<Vec3>& points) {
  size_t n = 0;
  for (const auto& p : points) n += field.value(p) > 0.0 ? 1 : 0;
  return static_cast<double>(n) / static_cast<double>(points.size());
}

/// Everything the benchmarks read; kept alive until they have run.
struct Fixture {
  Scene dancer;
  Scene blob;
  std::unique_ptr<SceneField> dancerField;
  std::unique_ptr<SceneField> blobField;
  std::vector<Vec3> points;  // in the Dancer's influence bounds
  struct Copies {
    int k = 0;
    Scene scene;
    std::unique_ptr<SceneField> field;
    std::vector<Vec3> points;  // in the k-copy scene's influence bounds
  };
  std::vector<Copies> scaling;
};

void printSummary(const Fixture& fx, const std::string& modelPath) {
  const SceneField& abc = *fx.dancerField;
  const SceneField& blob = *fx.blobField;
  const auto& pts = fx.points;
  const Aabb box = fx.dancer.influenceBounds();

  // Wall-clock timing on a shared machine: the three measurements are interleaved, round
  // after round, and each keeps its fastest pass, so a burst of load from elsewhere does
  // not land on one of them only.
  auto abcEval = [&](const Vec3& p) { return abc.value(p); };
  auto blobEval = [&](const Vec3& p) { return blob.value(p); };
  auto bruteEval = [&](const Vec3& p) { return bruteForceSum(fx.blob.primitives, p); };
  passRate(pts, abcEval);  // warm-up
  passRate(pts, blobEval);
  passRate(pts, bruteEval);
  double abcRate = 0.0, blobRate = 0.0, bruteRate = 0.0;
  for (int round = 0; round < kSummaryPasses; ++round) {
    abcRate = std::max(abcRate, passRate(pts, abcEval));
    blobRate = std::max(blobRate, passRate(pts, blobEval));
    bruteRate = std::max(bruteRate, passRate(pts, bruteEval));
  }

  // The index must not change the one-component field: compare it with the brute force.
  double maxDiff = 0.0;
  for (const auto& p : pts) {
    maxDiff = std::max(maxDiff, std::abs(blob.value(p) - bruteForceSum(fx.blob.primitives, p)));
  }

  const auto& grid = abc.index();
  fmt::print(
      "Clay field benchmark summary (std::chrono wall clock; {} evaluations per "
      "figure in {} interleaved passes of {}, fastest pass kept)\n",
      pts.size() * static_cast<size_t>(kSummaryPasses), kSummaryPasses, pts.size());
  fmt::print("  model              {}\n", modelPath);
  fmt::print("  scene              {} components, {} primitives, {} blendable pairs, iso {}\n",
             fx.dancer.components.size(), fx.dancer.primitives.size(),
             fx.dancer.blending.pairs().size(), fx.dancer.iso);
  fmt::print("  influence bounds   ({:.2f}, {:.2f}, {:.2f}) .. ({:.2f}, {:.2f}, {:.2f})\n",
             box.min.x(), box.min.y(), box.min.z(), box.max.x(), box.max.y(), box.max.z());
  fmt::print("  points             {} uniform random (seed {}), {:.1f}% with a positive field\n",
             pts.size(), kSeed, 100.0 * insideFraction(abc, pts));
  fmt::print(
      "  spatial index      cell size {:.4g}, {} cells, {} entries, "
      "{:.2f} candidates per point (of {})\n",
      grid.cellSize(), grid.cellCount(), grid.entryCount(), meanCandidates(abc, pts),
      fx.dancer.primitives.size());
  fmt::print("  ABC value          {:>12.4g} evals/s\n", abcRate);
  fmt::print("  blob-sum value     {:>12.4g} evals/s\n", blobRate);
  fmt::print("  brute force        {:>12.4g} evals/s\n", bruteRate);
  fmt::print("  ABC / blob-sum     {:>12.3f}  (rate ratio; < 1 means ABC is slower)\n",
             abcRate / blobRate);
  fmt::print("  index / brute      {:>12.3f}  (blob-sum value rate / brute-force rate)\n",
             blobRate / bruteRate);
  fmt::print("  index vs brute     max |difference| {:.3g} over the points\n", maxDiff);
  for (const auto& c : fx.scaling) {
    const auto& g = c.field->index();
    fmt::print(
        "  scaling k={:<3}      {} primitives, cell size {:.4g}, {} cells, {} entries, "
        "{:.2f} candidates per point\n",
        c.k, c.scene.primitives.size(), g.cellSize(), g.cellCount(), g.entryCount(),
        meanCandidates(*c.field, c.points));
  }
  fmt::print("\n");
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  std::string modelPath = CLAY_SOURCE_DIR "/examples/dancer.model";
  std::vector<char*> args;
  args.push_back(argv[0]);
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (a == "--model") {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "clay_field_bench: --model needs a path\n");
        return 2;
      }
      modelPath = argv[++i];
    } else if (a.substr(0, 8) == "--model=") {
      modelPath = std::string(a.substr(8));
    } else {
      args.push_back(argv[i]);
    }
  }
  int benchArgc = static_cast<int>(args.size());
  args.push_back(nullptr);
  benchmark::Initialize(&benchArgc, args.data());
  if (benchmark::ReportUnrecognizedArguments(benchArgc, args.data())) return 2;

  Fixture fx;
  try {
    fx.dancer = clay::loadScene(modelPath);
    fx.dancer.validate();
    fx.blob = oneComponentScene(fx.dancer);
    for (const int k : {1, 4, 16, 64}) {
      Fixture::Copies c;
      c.k = k;
      c.scene = replicated(fx.dancer, k);
      fx.scaling.push_back(std::move(c));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "clay_field_bench: %s\n", e.what());
    return 1;
  }
  fx.dancerField = std::make_unique<SceneField>(fx.dancer);
  fx.blobField = std::make_unique<SceneField>(fx.blob);
  fx.points = randomPoints(fx.dancer.influenceBounds(), kPointCount, kSeed);
  for (auto& c : fx.scaling) {
    c.field = std::make_unique<SceneField>(c.scene);
    c.points = randomPoints(c.scene.influenceBounds(), kPointCount, kSeed);
  }

  printSummary(fx, modelPath);

  const SceneField& abc = *fx.dancerField;
  const SceneField& blob = *fx.blobField;
  const auto& pts = fx.points;
  benchmark::RegisterBenchmark("Dancer/ABC/value",
                               [&](benchmark::State& s) { benchValue(s, abc, pts); });
  benchmark::RegisterBenchmark("Dancer/ABC/sample",
                               [&](benchmark::State& s) { benchSample(s, abc, pts); });
  benchmark::RegisterBenchmark("Dancer/BlobSum/value",
                               [&](benchmark::State& s) { benchValue(s, blob, pts); });
  benchmark::RegisterBenchmark("Dancer/BlobSum/sample",
                               [&](benchmark::State& s) { benchSample(s, blob, pts); });
  benchmark::RegisterBenchmark("Dancer/BruteForce/value",
                               [&](benchmark::State& s) { benchBruteForce(s, fx.blob, pts); });
  for (const auto& c : fx.scaling) {
    const SceneField& f = *c.field;
    const auto& cp = c.points;
    benchmark::RegisterBenchmark(fmt::format("Scaling/ABC/value/k:{}", c.k).c_str(),
                                 [&f, &cp](benchmark::State& s) { benchValue(s, f, cp); });
  }

  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
