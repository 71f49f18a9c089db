// SPDX-License-Identifier: Apache-2.0
// The pieces of the Appendix B benchmark (bench/appendix_b_bench.cpp) that are not the
// experiment itself: the world and its random scenes, the naive dense method, timing,
// grid comparison and Markdown tables. Shared by that program and bench/bake_bench.cpp
// (which times the same scenes); each includes it once, in an unnamed namespace, so each
// program has its own copy and no library is needed.
#pragma once

#include <openvdb/openvdb.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <unistd.h>

#include <time.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <exception>
#include <fstream>
#include <functional>
#include <numeric>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "core/field.h"
#include "core/math.h"
#include "core/potential.h"
#include "core/primitive.h"
#include "core/scene.h"
#include "vdb/frame_sampler.h"
#include "vdb/voxel_budget.h"

namespace {

using clay::Primitive;
using clay::Scene;
using clay::Vec3;
using clay::vdb::FrameSampler;
using clay::vdb::SampleStats;
using Clock = std::chrono::steady_clock;

constexpr int kWorld = 100;          // world [0,100]³
constexpr int kPoints = kWorld + 1;  // grid points per axis
constexpr double kVoxelSize = 1.0;   // world units per voxel
constexpr double kCubeMin = 25.0;    // primitives in [25,75]³
constexpr double kCubeMax = 75.0;
constexpr double kIso = 0.5;
constexpr double kStrength = 1.0;
constexpr std::uint64_t kSceneSeed = 19950328;  // the conference's first day
constexpr std::uint64_t kMoveSeed = 19950330;

enum class Mode { Blob, Abc };

const char* modeName(Mode m) {
  return m == Mode::Blob ? "blob" : "abc";
}

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

/// CPU time of the whole process (all threads), ms.
double cpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
}

/// Wall-clock and process CPU time of one measurement, ms. On a shared machine the wall
/// time grows with other people's load; the CPU time much less.
struct Times {
  double wall = 0.0;
  double cpu = 0.0;
  Times& operator+=(const Times& o) {
    wall += o.wall;
    cpu += o.cpu;
    return *this;
  }
  Times operator/(double n) const { return {wall / n, cpu / n}; }
};

class Stopwatch {
 public:
  Stopwatch() : wall_(Clock::now()), cpu_(cpuMs()) {}
  Times elapsed() const { return {msSince(wall_), cpuMs() - cpu_}; }

 private:
  Clock::time_point wall_;
  double cpu_;
};

double seconds(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// ---------------------------------------------------------------------------------------
// Scenes

/// Point primitives of radius `radius` at `centres`: in blob mode all in one component, in
/// abc mode one component (and one object) each, nothing blendable.
Scene makeScene(const std::vector<Vec3>& centres, double radius, Mode mode) {
  Scene s;
  s.iso = kIso;
  const clay::Potential pot(clay::PotentialKind::Pov, radius, kStrength);
  std::vector<std::vector<Primitive>> groups;
  if (mode == Mode::Blob) {
    groups.emplace_back();
    for (const auto& c : centres) groups.back().push_back(Primitive::point(c, pot));
  } else {
    for (const auto& c : centres) groups.push_back({Primitive::point(c, pot)});
  }
  for (size_t g = 0; g < groups.size(); ++g) {
    clay::SceneObject object;
    object.name = mode == Mode::Blob ? std::string("Blob") : "P" + std::to_string(g);
    clay::SceneComponent comp;
    comp.name = object.name + "/c";
    comp.definition = "c";
    comp.object = static_cast<int>(g);
    comp.colour = {0.1 + 0.1 * double(g % 8), 0.9 - 0.1 * double(g % 8), 0.5};
    const int index = s.addComponent(comp, groups[g]);
    object.components = {index};
    object.anchor = index;
    object.order = {index};
    object.parent = {-1};
    object.parentEdge = {-1};
    s.objects.push_back(object);
  }
  s.validate();
  return s;
}

/// Moves point primitive i of `s` (world = local coordinates) to `c`.
void movePrimitive(Scene& s, size_t i, const Vec3& c) {
  const Primitive p = Primitive::point(c, s.primitives[i].potential);
  s.primitives[i] = p;
  s.localPrimitives[i] = p;
}

std::vector<Vec3> randomCentres(int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(kCubeMin, kCubeMax);
  std::vector<Vec3> out;
  for (int i = 0; i < count; ++i) {
    const double x = u(rng);
    const double y = u(rng);
    const double z = u(rng);
    out.emplace_back(x, y, z);
  }
  return out;
}

/// Frames 0..frames of the animation: frame 0 is `centres`; each later frame moves a random
/// subset of `moved` primitives by a random direction, length uniform in [1, 2] voxels.
std::vector<std::vector<Vec3>> animate(const std::vector<Vec3>& centres, int moved, int frames,
                                       std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> length(1.0, 2.0);
  std::vector<std::vector<Vec3>> out{centres};
  std::vector<size_t> order(centres.size());
  for (int f = 1; f <= frames; ++f) {
    std::vector<Vec3> next = out.back();
    std::iota(order.begin(), order.end(), size_t{0});
    std::shuffle(order.begin(), order.end(), rng);
    for (int k = 0; k < moved && k < static_cast<int>(order.size()); ++k) {
      Vec3 dir;
      do {
        const double x = normal(rng);
        const double y = normal(rng);
        const double z = normal(rng);
        dir = Vec3(x, y, z);
      } while (dir.squaredNorm() < 1e-12);
      next[order[static_cast<size_t>(k)]] += dir.normalized() * length(rng);
    }
    out.push_back(std::move(next));
  }
  return out;
}

/// The scenes of one animation configuration, frames 0..frames: the scene of `count`
/// primitives of radius `radius` (world units) drawn with the static experiment's seed, then
/// `moved` of them moved a frame (animate's move seed for count and moved). Frame 0 is also
/// the static experiment's scene of that count.
std::vector<Scene> animationScenes(int count, double radius, int moved, int frames, Mode mode) {
  const auto centres = randomCentres(count, kSceneSeed + std::uint64_t(count));
  const auto positions = animate(centres, moved, frames,
                                 kMoveSeed + std::uint64_t(count) * 1000 + std::uint64_t(moved));
  std::vector<Scene> out;
  out.push_back(makeScene(positions[0], radius, mode));
  for (size_t f = 1; f < positions.size(); ++f) {
    Scene s = out.back();
    for (size_t i = 0; i < positions[f].size(); ++i) {
      if (positions[f][i] != positions[f - 1][i]) movePrimitive(s, i, positions[f][i]);
    }
    s.validate();
    out.push_back(std::move(s));
  }
  return out;
}

// ---------------------------------------------------------------------------------------
// The naive method

/// Every primitive at every grid point of [0,100]³, no culling; each point's component
/// sums combined by the ABC rule (for one component: the plain sum where positive).
/// out[(z * 101 + y) * 101 + x] is the field at (x, y, z).
void naiveDense(const Scene& s, std::vector<float>& out) {
  struct Packed {
    Vec3 c;
    double r2;
    clay::Potential pot;
  };
  std::vector<Packed> prims;
  for (const auto& p : s.primitives)
    prims.push_back({p.center, p.radius() * p.radius(), p.potential});
  struct Range {
    std::uint32_t component, first, end;
  };
  std::vector<Range> comps;
  for (size_t c = 0; c < s.components.size(); ++c) {
    const auto& comp = s.components[c];
    comps.push_back({static_cast<std::uint32_t>(c), comp.firstPrimitive,
                     comp.firstPrimitive + comp.primitiveCount});
  }
  out.assign(static_cast<size_t>(kPoints) * kPoints * kPoints, 0.0f);
  const double iso = s.iso;
  tbb::parallel_for(tbb::blocked_range<int>(0, kPoints), [&](const tbb::blocked_range<int>& r) {
    std::vector<clay::ComponentTerm> terms;
    terms.reserve(comps.size());
    for (int z = r.begin(); z != r.end(); ++z) {
      for (int y = 0; y < kPoints; ++y) {
        for (int x = 0; x < kPoints; ++x) {
          const Vec3 p(x * kVoxelSize, y * kVoxelSize, z * kVoxelSize);
          terms.clear();
          for (const Range& c : comps) {
            double f = 0.0;
            bool influenced = false;
            for (std::uint32_t k = c.first; k < c.end; ++k) {
              const Packed& q = prims[k];
              const double r2 = (p - q.c).squaredNorm();
              f += q.pot.valueSquared(r2);
              influenced |= r2 < q.r2;
            }
            if (influenced) {
              clay::ComponentTerm t;
              t.component = c.component;
              t.f = f;
              terms.push_back(t);
            }
          }
          const clay::FieldSample fs = clay::combineTerms<false>(
              terms.data(), terms.size(), s.blending, iso, clay::BlendingRule::Conditional);
          out[(static_cast<size_t>(z) * kPoints + static_cast<size_t>(y)) * kPoints +
              static_cast<size_t>(x)] = static_cast<float>(fs.value);
        }
      }
    }
  });
}

/// Largest |naive - sparse| over the world's grid points, and how many exceed `tol`.
std::pair<double, std::uint64_t> compareDense(const std::vector<float>& dense,
                                              const openvdb::FloatGrid& grid, double tol) {
  auto acc = grid.getConstAccessor();
  double worst = 0.0;
  std::uint64_t over = 0;
  for (int z = 0; z < kPoints; ++z) {
    for (int y = 0; y < kPoints; ++y) {
      for (int x = 0; x < kPoints; ++x) {
        const float a =
            dense[(static_cast<size_t>(z) * kPoints + static_cast<size_t>(y)) * kPoints +
                  static_cast<size_t>(x)];
        const float b = acc.getValue(openvdb::Coord(x, y, z));
        const double d = std::abs(double(a) - double(b));
        worst = std::max(worst, d);
        if (d > tol) ++over;
      }
    }
  }
  return {worst, over};
}

// ---------------------------------------------------------------------------------------
// Bitwise grid comparison (as tests/vdb/vdb_test_support.h's sameGrid)

template <class GridT>
std::optional<std::string> gridDifference(const GridT& a, const GridT& b) {
  using ValueT = typename GridT::ValueType;
  if (a.activeVoxelCount() != b.activeVoxelCount()) {
    return "active voxels " + std::to_string(a.activeVoxelCount()) + " vs " +
           std::to_string(b.activeVoxelCount());
  }
  if (a.tree().leafCount() != b.tree().leafCount()) {
    return "leaves " + std::to_string(a.tree().leafCount()) + " vs " +
           std::to_string(b.tree().leafCount());
  }
  auto acc = b.getConstAccessor();
  auto where = [](const openvdb::Coord& c) {
    std::ostringstream os;
    os << c;
    return os.str();
  };
  for (auto it = a.cbeginValueOn(); it; ++it) {
    ValueT other;
    if (!acc.probeValue(it.getCoord(), other)) {
      return "voxel " + where(it.getCoord()) + " inactive in the full resample";
    }
    const ValueT mine = *it;
    if (std::memcmp(&mine, &other, sizeof(ValueT)) != 0) {
      return "voxel " + where(it.getCoord()) + " differs";
    }
  }
  return std::nullopt;
}

std::optional<std::string> frameDifference(const clay::frames::Frame& a,
                                           const clay::frames::Frame& b) {
  if (auto d = gridDifference(*a.field, *b.field)) return *d + " (field)";
  if (a.density && b.density) {
    if (auto d = gridDifference(*a.density, *b.density)) return *d + " (density)";
  }
  if (a.surface && b.surface) {
    if (auto d = gridDifference(*a.surface, *b.surface)) return *d + " (surface)";
  }
  if (a.velocity && b.velocity) {
    if (auto d = gridDifference(*a.velocity, *b.velocity)) return *d + " (vel)";
  }
  if (a.component && b.component) {
    if (auto d = gridDifference(*a.component, *b.component)) return *d + " (component)";
  }
  if (a.colour && b.colour) {
    if (auto d = gridDifference(*a.colour, *b.colour)) return *d + " (Cd)";
  }
  return std::nullopt;
}

// ---------------------------------------------------------------------------------------
// Options and output helpers

struct Options {
  bool quick = false;
  bool naive = true;  // --no-naive: time the sparse methods only (for profiling them)
  bool blob = true, abc = true;
  bool staticTables = true, animationTables = true;
  int repeat = 3;
  int frames = 10;
  double budget = 12.0;  // seconds per configuration before repetitions are cut short
  double maxGb = 10.0;   // estimated sampler memory above which a configuration is skipped
  // Restrict the run to one primitive count, radius or moved count (0: all).
  int onlyCount = 0;
  double onlyRadius = 0.0;
  int onlyMoved = 0;
  std::string writeScene;  // --write-scene DIR: write that configuration out, time nothing
  std::string command;
};

struct Stat {
  double median = NAN;  ///< wall clock
  double best = NAN;    ///< wall clock
  double cpu = NAN;     ///< median CPU time, all threads
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

Stat summarise(const std::vector<Times>& v) {
  Stat s;
  if (v.empty()) return s;
  std::vector<double> wall, cpu;
  for (const auto& t : v) {
    wall.push_back(t.wall);
    cpu.push_back(t.cpu);
  }
  s.best = *std::min_element(wall.begin(), wall.end());
  s.median = median(wall);
  s.cpu = median(cpu);
  return s;
}

std::string fmtMs(double ms) {
  if (std::isnan(ms)) return "—";
  char buf[32];
  if (ms >= 100.0) {
    std::snprintf(buf, sizeof buf, "%.0f", ms);
  } else if (ms >= 10.0) {
    std::snprintf(buf, sizeof buf, "%.1f", ms);
  } else if (ms >= 1.0) {
    std::snprintf(buf, sizeof buf, "%.2f", ms);
  } else {
    std::snprintf(buf, sizeof buf, "%.3f", ms);
  }
  return buf;
}

std::string fmtRatio(double a, double b) {
  if (std::isnan(a) || std::isnan(b) || b <= 0.0) return "—";
  const double r = a / b;
  char buf[32];
  std::snprintf(buf, sizeof buf, r >= 100.0 ? "%.0f×" : r >= 10.0 ? "%.1f×" : "%.2f×", r);
  return buf;
}

std::string fmtCount(double n) {
  if (std::isnan(n)) return "—";
  char buf[32];
  if (n >= 1e6) {
    std::snprintf(buf, sizeof buf, "%.2fM", n / 1e6);
  } else if (n >= 1e4) {
    std::snprintf(buf, sizeof buf, "%.1fk", n / 1e3);
  } else {
    std::snprintf(buf, sizeof buf, "%.0f", n);
  }
  return buf;
}

std::string fmtSci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1e", v);
  return buf;
}

/// A Markdown table: a header row, then rows of cells.
struct Table {
  std::string title;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> notes;

  void print() const {
    std::printf("%s\n\n", title.c_str());
    std::string line = "|";
    std::string rule = "|";
    for (size_t i = 0; i < header.size(); ++i) {
      line += " " + header[i] + " |";
      rule += i == 0 ? "---|" : "---:|";
    }
    std::printf("%s\n%s\n", line.c_str(), rule.c_str());
    for (const auto& row : rows) {
      line = "|";
      for (const auto& cell : row) line += " " + cell + " |";
      std::printf("%s\n", line.c_str());
    }
    for (const auto& n : notes) std::printf("\n%s\n", n.c_str());
    std::printf("\n");
    std::fflush(stdout);
  }
};

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) {
        auto s = line.substr(colon + 1);
        s.erase(0, s.find_first_not_of(" \t"));
        return s;
      }
    }
  }
  return "unknown CPU";
}

std::string today() {
  const std::time_t t = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M %Z", std::localtime(&t));
  return buf;
}

/// Estimated peak bytes of one sampler for `scene`: every component's accumulator leaves
/// (8 bytes a voxel; apply() touches whole leaf boxes before dropping empty leaves) and
/// the density, component and colour grids (4 + 4 + 12 bytes a voxel).
double samplerBytes(const Scene& scene) {
  const auto e = clay::vdb::estimateVoxels(scene, kVoxelSize);
  return 8.0 * double(e.componentVoxels) + 20.0 * double(e.densityVoxels);
}

/// "Table n" for the thesis's configurations (Tables 1-8), "Table -" for others.
std::string tableLabel(int count, double radius, bool animation) {
  int n = 0;
  if (!animation) {
    n = count == 32 ? 1 : count == 128 ? 2 : 0;
  } else if (count == 32 || count == 128) {
    const int r = radius == 20 ? 0 : radius == 40 ? 1 : radius == 50 ? 2 : -1;
    if (r >= 0) n = (count == 32 ? 3 : 6) + r;
  }
  return n ? "Table " + std::to_string(n) : std::string("Table -");
}

// ---------------------------------------------------------------------------------------
// Static experiment

}  // namespace
