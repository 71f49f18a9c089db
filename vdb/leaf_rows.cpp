// SPDX-License-Identifier: Apache-2.0
// Highway compiles this file once per instruction set (foreach_target.h re-includes it);
// HWY_DYNAMIC_DISPATCH picks the best one the processor runs.
#include "vdb/leaf_rows.h"

#include <cstring>

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "vdb/leaf_rows.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>
#include <hwy/targets.h>

HWY_BEFORE_NAMESPACE();
namespace clay::vdb {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using D = hn::ScalableTag<double>;
using DI = hn::RebindToSigned<D>;
using V = hn::Vec<D>;

// roundToInt of vdb/leaf_sums.cpp, lane by lane: the integer nearest x, ties to even, read
// from the low mantissa bits after adding 1.5 * 2^52 (exact for |x| < 2^51).
HWY_INLINE hn::Vec<DI> roundToInt(V x) {
  const D d;
  const DI di;
  const V y = hn::Add(x, hn::Set(d, 6755399441055744.0));
  return hn::Sub(hn::BitCast(di, y), hn::Set(di, std::int64_t{0x4338000000000000}));
}

// Potential::valueSquaredAs<K> at x = r² / R², lane by lane, the same operations in the
// same order.
template <PotentialKind K>
HWY_INLINE V potentialAt(V x, double s) {
  const D d;
  const V one = hn::Set(d, 1.0);
  V f;
  if constexpr (K == PotentialKind::Pov) {
    const V t = hn::Sub(one, x);
    f = hn::Mul(hn::Mul(hn::Set(d, s), t), t);
  } else if constexpr (K == PotentialKind::Wyvill) {
    V inner = hn::Sub(hn::Set(d, 17.0 / 9.0), hn::Mul(x, hn::Set(d, 4.0 / 9.0)));
    inner = hn::Add(hn::Set(d, -22.0 / 9.0), hn::Mul(x, inner));
    f = hn::Mul(hn::Set(d, s), hn::Add(one, hn::Mul(x, inner)));
  } else {
    static_assert(K == PotentialKind::Nishimura, "Blinn has no vector rows");
    const V nearPart = hn::Mul(hn::Set(d, s), hn::Sub(one, hn::Mul(hn::Set(d, 3.0), x)));
    const V t = hn::Sub(one, hn::Sqrt(x));
    const V farPart = hn::Mul(hn::Mul(hn::Set(d, 1.5 * s), t), t);
    f = hn::IfThenElse(hn::Le(x, hn::Set(d, 1.0 / 9.0)), nearPart, farPart);
  }
  return hn::IfThenZeroElse(hn::Ge(x, one), f);
}

// The per-leaf constants of the rows: the eight voxels' z offsets from the generator.
struct RowConstants {
  HWY_ALIGN double dz[8];
  HWY_ALIGN double dz2[8];   // point: dz²
  HWY_ALIGN double dzdz[8];  // segment: dz d.z, the dot product's last term
};

// One row (x, y fixed): the squared distances as RowDistance gives them, then the sums.
template <PotentialKind K, bool Point>
HWY_INLINE std::uint64_t row(const LeafRows& r, const RowConstants& k, double dx, double dy,
                             std::size_t offset) {
  const D d;
  const DI di;
  const std::size_t lanes = hn::Lanes(d);
  std::uint64_t evaluated = 0;
  for (std::size_t n = 0; n < 8; n += lanes) {
    V r2;
    if constexpr (Point) {
      r2 = hn::Add(hn::Set(d, dx * dx + dy * dy), hn::Load(d, k.dz2 + n));
    } else {
      const V zero = hn::Zero(d), one = hn::Set(d, 1.0);
      V t = hn::Mul(hn::Add(hn::Set(d, dx * r.d[0] + dy * r.d[1]), hn::Load(d, k.dzdz + n)),
                    hn::Set(d, r.invLength2));
      t = hn::IfThenElse(hn::Lt(t, zero), zero, hn::IfThenElse(hn::Lt(one, t), one, t));
      const V ox = hn::Sub(hn::Set(d, dx), hn::Mul(t, hn::Set(d, r.d[0])));
      const V oy = hn::Sub(hn::Set(d, dy), hn::Mul(t, hn::Set(d, r.d[1])));
      const V oz = hn::Sub(hn::Load(d, k.dz + n), hn::Mul(t, hn::Set(d, r.d[2])));
      r2 = hn::Add(hn::Add(hn::Mul(ox, ox), hn::Mul(oy, oy)), hn::Mul(oz, oz));
    }
    const auto in = hn::Lt(r2, hn::Set(d, r.radius2));
    if (hn::AllFalse(d, in)) continue;
    const V f = potentialAt<K>(hn::Mul(r2, hn::Set(d, r.invRadius2)), r.strength);
    const auto inInt = hn::RebindMask(di, in);
    const auto term = hn::Add(hn::ShiftLeft<16>(roundToInt(hn::Mul(f, hn::Set(d, r.scale)))),
                              hn::Set(di, std::int64_t{1}));
    std::int64_t* sums = r.sums + offset + n;
    hn::StoreU(hn::Add(hn::LoadU(di, sums), hn::IfThenElseZero(inInt, term)), di, sums);
    evaluated += hn::CountTrue(d, in);
    if (r.velocity[0]) {
      for (int a = 0; a < 3; ++a) {
        std::int64_t* v = r.velocity[a] + offset + n;
        const auto w = roundToInt(hn::Mul(f, hn::Set(d, r.motion[a])));
        hn::StoreU(hn::Add(hn::LoadU(di, v), hn::IfThenElseZero(inInt, w)), di, v);
      }
    }
  }
  return evaluated;
}

template <PotentialKind K, bool Point>
std::uint64_t rowsAs(const LeafRows& r) {
  RowConstants k;
  for (int n = 0; n < 8; ++n) {
    k.dz[n] = (r.z0 + n) * r.voxelSize - r.a[2];
    k.dz2[n] = k.dz[n] * k.dz[n];
    k.dzdz[n] = k.dz[n] * r.d[2];
  }
  std::uint64_t evaluated = 0;
  for (int x = r.xMin; x <= r.xMax; ++x) {
    const double dx = x * r.voxelSize - r.a[0];
    for (int y = r.yMin; y <= r.yMax; ++y) {
      const double dy = y * r.voxelSize - r.a[1];
      // A row that misses the ball (as the scalar path skips it).
      if (Point && !(dx * dx + dy * dy < r.radius2)) continue;
      // LeafNode<T, 3>::coordToOffset of (x, y, 0).
      const std::size_t offset = (std::size_t(x & 7) << 6) | (std::size_t(y & 7) << 3);
      evaluated += row<K, Point>(r, k, dx, dy, offset);
    }
  }
  return evaluated;
}

std::uint64_t AccumulateLeafRows(const LeafRows& r) {
  const bool point = r.invLength2 == 0.0;
  switch (r.kind) {
    case PotentialKind::Pov:
      return point ? rowsAs<PotentialKind::Pov, true>(r) : rowsAs<PotentialKind::Pov, false>(r);
    case PotentialKind::Wyvill:
      return point ? rowsAs<PotentialKind::Wyvill, true>(r)
                   : rowsAs<PotentialKind::Wyvill, false>(r);
    case PotentialKind::Nishimura:
      return point ? rowsAs<PotentialKind::Nishimura, true>(r)
                   : rowsAs<PotentialKind::Nishimura, false>(r);
    case PotentialKind::Blinn:
      break;
  }
  return 0;
}

}  // namespace HWY_NAMESPACE
}  // namespace clay::vdb
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace clay::vdb {

HWY_EXPORT(AccumulateLeafRows);

std::uint64_t accumulateLeafRows(const LeafRows& rows) {
  return HWY_DYNAMIC_DISPATCH(AccumulateLeafRows)(rows);
}

const char* leafRowsTarget() {
  // The dispatch table's choice: the best of the compiled targets this processor supports.
  return hwy::TargetName(hwy::SupportedAndGeneratedTargets()[0]);
}

}  // namespace clay::vdb
#endif
