// SPDX-License-Identifier: Apache-2.0
#include "vdb/component_sums.h"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>

#include "core/error.h"
#include "core/packed_primitive.h"

namespace clay::vdb {
namespace {

using openvdb::Coord;
using openvdb::CoordBBox;

constexpr std::int64_t kCountUnit = std::int64_t{1} << kCountBits;

// x rounded to the nearest integer, ties to even: what llrint gives in the default rounding
// mode, without a library call. Exact for |x| < 2^51: adding 1.5 * 2^52 leaves the integer
// in the low bits of the mantissa.
inline std::int64_t roundToInt(double x) {
  constexpr double kMagic = 6755399441055744.0;  // 1.5 * 2^52
  constexpr std::int64_t kMagicBits = 0x4338000000000000;
  const double y = x + kMagic;
  std::int64_t bits;
  std::memcpy(&bits, &y, sizeof bits);
  return bits - kMagicBits;
}

// One primitive entering (sign +1) or leaving (-1) one leaf's sums.
struct Contribution {
  const Primitive& p;
  Vec3 motion;   // w, world units per second; zero: no velocity sums to touch
  std::int64_t sign;
  double scale;  // 2^fractionBits
  double velocityScale;
};

// A primitive's distance arithmetic for the voxels of one leaf row (x, y fixed, z along the
// row): SceneField's (PackedPrimitive::distance2), term for term, so the voxels counted as
// influenced are exactly those where the field sees the primitive.
template <bool Point>
struct RowDistance {
  const PackedPrimitive& g;
  double dx, dy;
  double base;  // point: dx² + dy²; segment: (dx d.x + dy d.y), the dot product's first terms
  RowDistance(const PackedPrimitive& p, double x, double y)
      : g(p), dx(x), dy(y), base(Point ? x * x + y * y : x * p.d.x() + y * p.d.y()) {}
  double operator()(double dz) const {
    if constexpr (Point) {
      return base + dz * dz;
    } else {
      const double t = std::clamp((base + dz * g.d.z()) * g.invLength2, 0.0, 1.0);
      const double ox = dx - t * g.d.x(), oy = dy - t * g.d.y(), oz = dz - t * g.d.z();
      return ox * ox + oy * oy + oz * oz;
    }
  }
};

// One leaf row's values of a primitive: its field at the eight voxels and whether each is
// inside its area of influence.
struct RowValues {
  double f[8];
  bool in[8];
};

// The leaf-row kernel: all eight voxels of one row (z = z0 .. z0 + 7; those outside the
// primitive's box are outside its ball too), evaluated with a fixed trip count and no
// branch so the compiler unrolls and vectorises it, then added to the sums. The dirty bits
// of a row are one byte of the leaf's mask (z is the fastest index).
template <PotentialKind K, bool Point>
std::uint64_t accumulateRow(std::int64_t* data, std::uint8_t& dirtyByte, RowValues& row,
                            const RowDistance<Point>& distance, const Contribution& c,
                            double zStart, double voxelSize, int z0) {
  const double radius2 = distance.g.radius2;
  const Potential& potential = c.p.potential;
  for (int n = 0; n < 8; ++n) {
    const double r2 = distance((z0 + n) * voxelSize - zStart);
    row.in[n] = r2 < radius2;
    row.f[n] = potential.valueSquaredAs<K>(r2);
  }
  std::uint64_t evaluated = 0;
  unsigned bits = 0;
  for (int n = 0; n < 8; ++n) {
    const std::int64_t in = row.in[n];
    data[n] += in * c.sign * (roundToInt(row.f[n] * c.scale) * kCountUnit + 1);
    bits |= static_cast<unsigned>(in) << n;
    evaluated += static_cast<std::uint64_t>(in);
  }
  dirtyByte = static_cast<std::uint8_t>(dirtyByte | bits);
  return evaluated;
}

// Adds sign * (contribution, 1) of c.p to every voxel of `leaf` it influences (and, when it
// moves, sign * f w to the velocity sums) and marks them in `dirty`; returns the number of
// voxels evaluated.
template <PotentialKind K, bool Point>
std::uint64_t accumulateAs(SumLeaf& leaf, VelocityLeaf* velocity, SumLeaf::NodeMaskType& dirty,
                           const Contribution& c, const PackedPrimitive& g, const CoordBBox& box,
                           double voxelSize) {
  const bool moving = velocity && !c.motion.isZero(0.0);
  const Vec3 motion = c.motion.cwiseMax(Vec3::Constant(-kMaxSpeed))
                         .cwiseMin(Vec3::Constant(kMaxSpeed)) * c.velocityScale;
  std::int64_t* data = leaf.buffer().data();
  const int z0 = leaf.origin().z();
  std::uint64_t evaluated = 0;
  for (int x = box.min().x(); x <= box.max().x(); ++x) {
    const double dx = x * voxelSize - g.a.x();
    for (int y = box.min().y(); y <= box.max().y(); ++y) {
      const double dy = y * voxelSize - g.a.y();
      if constexpr (Point) {
        // A row that misses the ball. (Trimming a row to its chord costs a square root and
        // two roundings, more than the at most eight branch-free evaluations it saves.)
        if (!(dx * dx + dy * dy < g.radius2)) continue;
      }
      const openvdb::Index row = SumLeaf::coordToOffset(Coord(x, y, 0)) & ~openvdb::Index(7);
      const RowDistance<Point> distance(g, dx, dy);
      RowValues values;
      evaluated += accumulateRow<K, Point>(data + row, dirty.template getWord<std::uint8_t>(row >> 3),
                                           values, distance, c, g.a.z(), voxelSize, z0);
      if (moving) {
        for (int n = 0; n < 8; ++n) {
          if (!values.in[n]) continue;
          for (int a = 0; a < 3; ++a) {
            velocity->v[a][row | openvdb::Index(n)] += c.sign * roundToInt(values.f[n] * motion[a]);
          }
        }
      }
    }
  }
  return evaluated;
}

std::uint64_t accumulate(SumLeaf& leaf, VelocityLeaf* velocity, SumLeaf::NodeMaskType& dirty,
                         const Contribution& c, double voxelSize) {
  CoordBBox box = voxelBounds(c.p, voxelSize);
  box.intersect(leaf.getNodeBoundingBox());
  if (box.empty()) return 0;
  const PackedPrimitive g(c.p, 0);
  switch (c.p.potential.kind()) {
#define CLAY_ACCUMULATE(K)                                                                   \
  case K:                                                                                    \
    return g.isPoint() ? accumulateAs<K, true>(leaf, velocity, dirty, c, g, box, voxelSize)  \
                       : accumulateAs<K, false>(leaf, velocity, dirty, c, g, box, voxelSize);
    CLAY_ACCUMULATE(PotentialKind::Pov)
    CLAY_ACCUMULATE(PotentialKind::Wyvill)
    CLAY_ACCUMULATE(PotentialKind::Nishimura)
    CLAY_ACCUMULATE(PotentialKind::Blinn)
#undef CLAY_ACCUMULATE
  }
  return 0;
}

void forEachLeafOrigin(const CoordBBox& box, const std::function<void(const Coord&)>& f) {
  if (box.empty()) return;
  const Coord lo = box.min() & ~(SumLeaf::DIM - 1), hi = box.max() & ~(SumLeaf::DIM - 1);
  for (int x = lo.x(); x <= hi.x(); x += SumLeaf::DIM) {
    for (int y = lo.y(); y <= hi.y(); y += SumLeaf::DIM) {
      for (int z = lo.z(); z <= hi.z(); z += SumLeaf::DIM) f(Coord(x, y, z));
    }
  }
}

}  // namespace

CoordBBox voxelBounds(const Primitive& p, double voxelSize) {
  const Aabb b = p.bounds();
  // Limits of OpenVDB's 32-bit index space, with room for the leaf rounding.
  constexpr double kLimit = 1 << 30;
  Coord lo, hi;
  for (int a = 0; a < 3; ++a) {
    const double l = std::floor(b.min[a] / voxelSize), h = std::ceil(b.max[a] / voxelSize);
    if (!(std::abs(l) < kLimit && std::abs(h) < kLimit)) {
      throw ModelError(fmt::format(
          "a primitive reaches {:g} world units, beyond the 2^30 voxels of index space at "
          "voxel size {:g}; use a larger voxel size",
          std::max(std::abs(b.min[a]), std::abs(b.max[a])), voxelSize));
    }
    lo[a] = static_cast<int>(l);
    hi[a] = static_cast<int>(h);
  }
  return CoordBBox(lo, hi);
}

ComponentSums::ComponentSums(double voxelSize, int fractionBits, size_t componentCount)
    : voxelSize_(voxelSize),
      fractionBits_(fractionBits),
      unit_(std::ldexp(1.0, -fractionBits)),
      velocityBits_(velocityBitsFor(fractionBits)),
      velocityUnit_(std::ldexp(1.0, -velocityBits_)),
      velocity_(componentCount) {
  trees_.reserve(componentCount);
  for (size_t c = 0; c < componentCount; ++c) trees_.push_back(std::make_shared<SumTree>(0));
}

const VelocityLeaf* ComponentSums::velocityLeaf(size_t c, const Coord& origin) const {
  const auto& leaves = velocity_[c];
  if (leaves.empty()) return nullptr;
  const auto it = leaves.find(origin);
  return it == leaves.end() ? nullptr : it->second.get();
}

int ComponentSums::fractionBitsFor(const std::vector<double>& strengthSums,
                                   const std::vector<std::uint32_t>& primitiveCounts) {
  for (size_t c = 0; c < primitiveCounts.size(); ++c) {
    if (primitiveCounts[c] > kMaxPrimitivesPerComponent) {
      throw RefusedError(fmt::format(
          "component {} has {} primitives; the grid sampler takes at most {} per component "
          "(split it into components)",
          c, primitiveCounts[c], kMaxPrimitivesPerComponent));
    }
  }
  double largest = 1.0;
  for (double s : strengthSums) largest = std::max(largest, s);
  // Contributions round to at most |s| * 2^bits + 1/2 each; keep the sum below 2^46 so
  // that sum * 2^16 + count fits in 63 bits.
  const int bits = std::min(32, 45 - static_cast<int>(std::ceil(std::log2(largest))));
  if (bits < 8) {
    throw ModelError(
        fmt::format("strengths add up to {:g} in one component, too much for the grid sampler's "
                    "fixed-point sums; scale the strengths (and the isovalue) down",
                    largest));
  }
  return bits;
}

size_t ComponentSums::leafCount() const {
  size_t n = 0;
  for (const auto& t : trees_) n += t->leafCount();
  return n;
}

std::vector<DirtyLeaf> ComponentSums::apply(const std::vector<PrimitiveChange>& changes) {
  struct Entry {
    int component;
    Coord origin;
    std::uint32_t change;
    bool operator<(const Entry& o) const {
      if (component != o.component) return component < o.component;
      if (origin != o.origin) return origin < o.origin;
      return change < o.change;
    }
    bool operator==(const Entry& o) const {
      return component == o.component && origin == o.origin && change == o.change;
    }
  };
  std::vector<Entry> entries;
  for (size_t i = 0; i < changes.size(); ++i) {
    const auto& ch = changes[i];
    const auto push = [&](const Coord& o) {
      entries.push_back({ch.component, o, static_cast<std::uint32_t>(i)});
    };
    if (ch.before) forEachLeafOrigin(voxelBounds(*ch.before, voxelSize_), push);
    if (ch.after) forEachLeafOrigin(voxelBounds(*ch.after, voxelSize_), push);
  }
  std::sort(entries.begin(), entries.end());
  entries.erase(std::unique(entries.begin(), entries.end()), entries.end());

  // One task per (component, leaf); tree topology changes only outside the parallel loop.
  struct Task {
    int component;
    SumLeaf* leaf;
    VelocityLeaf* velocity;
    size_t begin, end;
    SumLeaf::NodeMaskType dirty;
  };
  std::vector<Task> tasks;
  for (size_t k = 0; k < entries.size();) {
    size_t e = k;
    while (e < entries.size() && entries[e].component == entries[k].component &&
           entries[e].origin == entries[k].origin) {
      ++e;
    }
    SumLeaf* leaf = trees_[entries[k].component]->touchLeaf(entries[k].origin);
    VelocityLeaf* velocity = nullptr;
    for (size_t m = k; m < e; ++m) {
      const PrimitiveChange& ch = changes[entries[m].change];
      if (!ch.motionBefore.isZero(0.0) || !ch.motionAfter.isZero(0.0)) {
        auto& slot = velocity_[entries[k].component][entries[k].origin];
        if (!slot) slot = std::make_unique<VelocityLeaf>();
        velocity = slot.get();
        break;
      }
    }
    if (!velocity) {  // a leaf a moving primitive reached before keeps its sums up to date
      auto& leaves = velocity_[entries[k].component];
      if (const auto it = leaves.find(entries[k].origin); it != leaves.end()) velocity = it->second.get();
    }
    tasks.push_back({entries[k].component, leaf, velocity, k, e, {}});
    k = e;
  }

  const double scale = std::ldexp(1.0, fractionBits_);
  const double velocityScale = std::ldexp(1.0, velocityBits_);
  std::atomic<std::uint64_t> evaluations{0};
  tbb::parallel_for(tbb::blocked_range<size_t>(0, tasks.size()), [&](const auto& r) {
    std::uint64_t local = 0;
    for (size_t t = r.begin(); t != r.end(); ++t) {
      SumLeaf& leaf = *tasks[t].leaf;
      for (size_t k = tasks[t].begin; k < tasks[t].end; ++k) {
        const auto& ch = changes[entries[k].change];
        auto& dirty = tasks[t].dirty;
        VelocityLeaf* v = tasks[t].velocity;
        if (ch.before) {
          local += accumulate(leaf, v, dirty, {*ch.before, ch.motionBefore, -1, scale, velocityScale},
                              voxelSize_);
        }
        if (ch.after) {
          local += accumulate(leaf, v, dirty, {*ch.after, ch.motionAfter, +1, scale, velocityScale},
                              voxelSize_);
        }
      }
      const std::int64_t* data = leaf.buffer().data();
      for (openvdb::Index n = 0; n < SumLeaf::SIZE; ++n) {
        leaf.setActiveState(n, contributionCount(data[n]) != 0);
      }
    }
    evaluations += local;
  });
  lastEvaluations_ = evaluations;

  std::vector<DirtyLeaf> dirty;
  dirty.reserve(tasks.size());
  for (const auto& t : tasks) dirty.push_back({t.leaf->origin(), t.dirty});
  for (const auto& t : tasks) {
    if (t.leaf->isEmpty()) {
      velocity_[t.component].erase(t.leaf->origin());
      delete trees_[t.component]->stealNode<SumLeaf>(t.leaf->origin(), 0, false);
    }
  }
  // Several components may share a leaf: one entry per origin, with the union of voxels.
  std::sort(dirty.begin(), dirty.end(),
            [](const DirtyLeaf& a, const DirtyLeaf& b) { return a.origin < b.origin; });
  size_t out = 0;
  for (size_t k = 0; k < dirty.size(); ++k) {
    if (out > 0 && dirty[out - 1].origin == dirty[k].origin) {
      dirty[out - 1].voxels |= dirty[k].voxels;
    } else {
      dirty[out++] = dirty[k];
    }
  }
  dirty.resize(out);
  return dirty;
}

}  // namespace clay::vdb
