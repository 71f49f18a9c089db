// SPDX-License-Identifier: Apache-2.0
#include "vdb/leaf_sums.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "core/error.h"
#include "core/packed_primitive.h"
#include "vdb/leaf_rows.h"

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

// One primitive entering one leaf's sums.
struct Contribution {
  const Primitive& p;
  Vec3 motion;   // w, world units per second; zero: no velocity sums to touch
  double scale;  // 2^fractionBits
  double velocityScale;
};

// The velocity offset in fixed-point units, saturated at kMaxSpeed.
Vec3 velocityOffset(const Contribution& c) {
  return c.motion.cwiseMax(Vec3::Constant(-kMaxSpeed)).cwiseMin(Vec3::Constant(kMaxSpeed)) *
         c.velocityScale;
}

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
// branch so the compiler unrolls and vectorises it, then added to the sums.
template <PotentialKind K, bool Point>
std::uint64_t accumulateRow(std::int64_t* data, RowValues& row, const RowDistance<Point>& distance,
                            const Contribution& c, double zStart, double voxelSize, int z0) {
  const double radius2 = distance.g.radius2;
  const Potential& potential = c.p.potential;
  for (int n = 0; n < 8; ++n) {
    const double r2 = distance((z0 + n) * voxelSize - zStart);
    row.in[n] = r2 < radius2;
    row.f[n] = potential.valueSquaredAs<K>(r2);
  }
  std::uint64_t evaluated = 0;
  for (int n = 0; n < 8; ++n) {
    const std::int64_t in = row.in[n];
    data[n] += in * (roundToInt(row.f[n] * c.scale) * kCountUnit + 1);
    evaluated += static_cast<std::uint64_t>(in);
  }
  return evaluated;
}

// The sums for a box one voxel deep in z (a neighbour's face layer across z), for every
// potential: voxel by voxel rather than a row of eight each, with the row kernels'
// arithmetic, so the same bits.
template <PotentialKind K, bool Point>
std::uint64_t accumulateLayer(SumLeaf& leaf, VelocityLeaf* velocity, const Contribution& c,
                              const PackedPrimitive& g, const CoordBBox& box, double voxelSize) {
  const Vec3 offset = velocityOffset(c);
  const Vec3* motion = velocity && !c.motion.isZero(0.0) ? &offset : nullptr;
  std::int64_t* data = leaf.buffer().data();
  const int z = box.min().z();
  const double dz = z * voxelSize - g.a.z();
  std::uint64_t evaluated = 0;
  for (int x = box.min().x(); x <= box.max().x(); ++x) {
    const double dx = x * voxelSize - g.a.x();
    for (int y = box.min().y(); y <= box.max().y(); ++y) {
      const double dy = y * voxelSize - g.a.y();
      const RowDistance<Point> distance(g, dx, dy);
      const double r2 = distance(dz);
      if (!(r2 < g.radius2)) continue;
      const double f = c.p.potential.valueSquaredAs<K>(r2);
      const openvdb::Index n = SumLeaf::coordToOffset(Coord(x, y, z));
      data[n] += roundToInt(f * c.scale) * kCountUnit + 1;
      ++evaluated;
      if (motion) {
        for (int a = 0; a < 3; ++a) velocity->v[a][n] += roundToInt(f * (*motion)[a]);
      }
    }
  }
  return evaluated;
}

// Adds (contribution, 1) of c.p to every voxel of `leaf` in `box` it influences (and, when
// it moves, f w to the velocity sums), a row at a time in scalar code: the Blinn
// potential's rows (the others' are vdb/leaf_rows.h's); returns the number of voxels it
// influences.
template <PotentialKind K, bool Point>
std::uint64_t accumulateScalarRows(SumLeaf& leaf, VelocityLeaf* velocity, const Contribution& c,
                                   const PackedPrimitive& g, const CoordBBox& box,
                                   double voxelSize) {
  const bool moving = velocity && !c.motion.isZero(0.0);
  const Vec3 motion = velocityOffset(c);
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
      evaluated += accumulateRow<K, Point>(data + row, values, distance, c, g.a.z(), voxelSize, z0);
      if (moving) {
        for (int n = 0; n < 8; ++n) {
          if (!values.in[n]) continue;
          for (int a = 0; a < 3; ++a) {
            velocity->v[a][row | openvdb::Index(n)] += roundToInt(values.f[n] * motion[a]);
          }
        }
      }
    }
  }
  return evaluated;
}

// The rows through the vector kernel (vdb/leaf_rows.h), for every kind but Blinn.
std::uint64_t accumulateVectorRows(SumLeaf& leaf, VelocityLeaf* velocity, const Contribution& c,
                                   const PackedPrimitive& g, const CoordBBox& box,
                                   double voxelSize) {
  static_assert(SumLeaf::LOG2DIM == 3, "the kernel computes 8³ leaf offsets");
  LeafRows rows;
  rows.sums = leaf.buffer().data();
  if (velocity && !c.motion.isZero(0.0)) {
    const Vec3 motion = velocityOffset(c);
    for (int a = 0; a < 3; ++a) {
      rows.velocity[a] = velocity->v[a];
      rows.motion[a] = motion[a];
    }
  }
  rows.scale = c.scale;
  rows.voxelSize = voxelSize;
  rows.xMin = box.min().x();
  rows.xMax = box.max().x();
  rows.yMin = box.min().y();
  rows.yMax = box.max().y();
  rows.z0 = leaf.origin().z();
  for (int a = 0; a < 3; ++a) {
    rows.a[a] = g.a[a];
    rows.d[a] = g.d[a];
  }
  rows.invLength2 = g.invLength2;
  rows.radius2 = g.radius2;
  rows.kind = c.p.potential.kind();
  rows.strength = c.p.potential.strength();
  rows.invRadius2 = c.p.potential.invRadius2();
  return accumulateLeafRows(rows);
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

FixedPoint::FixedPoint(int bits)
    : fractionBits(bits),
      scale(std::ldexp(1.0, bits)),
      unit(std::ldexp(1.0, -bits)),
      velocityScale(std::ldexp(1.0, velocityBitsFor(bits))),
      velocityUnit(std::ldexp(1.0, -velocityBitsFor(bits))) {}

std::uint64_t accumulatePrimitive(SumLeaf& leaf, VelocityLeaf* velocity, const Primitive& p,
                                  const Vec3& motion, const FixedPoint& fixed,
                                  const CoordBBox& within, double voxelSize) {
  CoordBBox box = voxelBounds(p, voxelSize);
  box.intersect(leaf.getNodeBoundingBox());
  box.intersect(within);
  if (box.empty()) return 0;
  const PackedPrimitive g(p, 0);
  const Contribution c{p, motion, fixed.scale, fixed.velocityScale};
  if (box.min().z() == box.max().z()) {
    switch (p.potential.kind()) {
#define CLAY_LAYER(K)                                                                   \
  case K:                                                                               \
    return g.isPoint() ? accumulateLayer<K, true>(leaf, velocity, c, g, box, voxelSize) \
                       : accumulateLayer<K, false>(leaf, velocity, c, g, box, voxelSize);
      CLAY_LAYER(PotentialKind::Pov)
      CLAY_LAYER(PotentialKind::Wyvill)
      CLAY_LAYER(PotentialKind::Nishimura)
      CLAY_LAYER(PotentialKind::Blinn)
#undef CLAY_LAYER
    }
    return 0;
  }
  if (hasVectorRows(p.potential.kind())) {
    return accumulateVectorRows(leaf, velocity, c, g, box, voxelSize);
  }
  return g.isPoint() ? accumulateScalarRows<PotentialKind::Blinn, true>(leaf, velocity, c, g, box,
                                                                        voxelSize)
                     : accumulateScalarRows<PotentialKind::Blinn, false>(leaf, velocity, c, g, box,
                                                                         voxelSize);
}

int FixedPoint::fractionBitsFor(const std::vector<double>& strengthSums,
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

}  // namespace clay::vdb
