// SPDX-License-Identifier: Apache-2.0
#include "anim/volume_estimate.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/check.h"
#include "core/field.h"
#include "core/packed_primitive.h"
#include "core/rim_blend.h"
#include "core/spatial_index.h"

namespace clay::anim {
namespace {

constexpr int kBlock = 4;  // coarse lattice points per block edge
// Points within this many cells of the surface or of a contact between objects keep their
// contributions: the strength scalings that restore a few percent of volume move surfaces
// by a small fraction of a cell.
constexpr double kBandCells = 2.0;

struct Key {
  std::int64_t x, y, z;
  bool operator<(const Key& o) const {
    return x != o.x ? x < o.x : y != o.y ? y < o.y : z < o.z;
  }
  bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
};

std::int64_t floorDiv(std::int64_t a, std::int64_t b) {
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}

// What every point's evaluation reads.
struct Context {
  const Scene& scene;
  double h, iso;
  std::vector<PackedPrimitive> packed;
  UniformGrid index;          // the primitives' bounds, in cells of the coarse spacing
  std::vector<int> objectOf;  // per component
  std::vector<double> taper;  // per primitive, under `contact ... smooth R`
};

Context makeContext(const Scene& scene, double h, bool indexed) {
  Context c{scene, h, scene.iso, {}, {}, {}, {}};
  for (size_t k = 0; k < scene.components.size(); ++k) {
    const SceneComponent& comp = scene.components[k];
    c.objectOf.push_back(comp.object);
    for (std::uint32_t i = comp.firstPrimitive; i < comp.firstPrimitive + comp.primitiveCount;
         ++i) {
      c.packed.emplace_back(scene.primitives[i], static_cast<int>(k));
      if (scene.contact.smooth > 0) c.taper.push_back(rimTaper(scene.primitives[i], scene.iso));
    }
  }
  if (indexed) {
    std::vector<Aabb> boxes;
    for (const Primitive& p : scene.primitives) boxes.push_back(p.bounds());
    c.index.build(boxes, 2.0 * h);
  }
  return c;
}

// The component terms of one point from its contributions (in primitive order, hence
// component order), each primitive's strength scaled by scale[i] if given.
void buildTerms(const Context& c, const BandContribution* first, const BandContribution* last,
                const double* scale, std::vector<ComponentTerm>& terms) {
  terms.clear();
  for (const BandContribution* b = first; b != last; ++b) {
    const PackedPrimitive& q = c.packed[b->primitive];
    if (terms.empty() || terms.back().component != q.component) {
      terms.push_back({q.component, 0.0, Vec3::Zero()});
    }
    const double s = scale ? scale[b->primitive] : 1.0;
    ComponentTerm& t = terms.back();
    t.f += s * b->f;
    t.g += s * b->slope * b->delta;
    if (!c.taper.empty()) {
      t.rimGradient += s * b->slope * (1.0 - b->r2 / q.radius2) * c.taper[b->primitive] * b->delta;
    }
  }
}

// A point's partial volume (in cells) and its split between the winner's object and that of
// the strongest unblendable component of another object.
struct PointVolume {
  double inside = 0.0;  // about [0, 1] (insideFraction)
  int winner = -1, rival = -1;  // indices into the terms
  double winnerShare = 1.0;     // of `inside`, the winner's object's part
  bool band = false;
  // First-order distances, in cells, to the surface and to a contact with another object.
  double farCells = std::numeric_limits<double>::infinity();
  double contactCells = std::numeric_limits<double>::infinity();
};

// A point's part of its cell from its first-order distance to the surface, d cells. The
// plane's partial volume over a ramp of width w cells, clamp(d / w + 1/2, 0, 1), sums to
// the volume plus c w² h² (c the integral over the surface of the curvature terms: the
// mean curvature's, and the first-order distance's own error, both second order), which
// underestimated Stickleg's volume by 0.9-1.9% at its automatic spacing as its flesh
// stretched and bulged (docs/benchmarks/volume.md). The same points over ramps of widths
// 1 and 2 extrapolate that term away (Richardson): (4 ramp_1 - ramp_2) / 3. It may leave
// [0, 1] by up to 1/12 within a cell of the surface, and is 0 or 1 beyond.
double insideFraction(double d) {
  const double narrow = std::clamp(d + 0.5, 0.0, 1.0), wide = std::clamp(0.5 * d + 0.5, 0.0, 1.0);
  return (4.0 * narrow - wide) / 3.0;
}

PointVolume pointVolume(const Context& c, const std::vector<ComponentTerm>& terms) {
  PointVolume out;
  const FieldSample s = combineTerms<true>(terms.data(), terms.size(), c.scene.blending, c.iso,
                                           BlendingRule::Conditional, c.scene.contact);
  if (s.component < 0) return out;
  for (size_t k = 0; k < terms.size(); ++k) {
    if (terms[k].component == s.component) out.winner = static_cast<int>(k);
  }
  const double slope = s.gradient.norm() * c.h;
  const double excess = s.value - c.iso;
  out.inside = slope > 0 ? insideFraction(excess / slope) : excess >= 0 ? 1.0 : 0.0;
  out.farCells = slope > 0 ? std::abs(excess) / slope : 0.0;
  out.band = out.farCells < kBandCells;
  const ComponentTerm& w = terms[static_cast<size_t>(out.winner)];
  for (size_t k = 0; k < terms.size(); ++k) {
    const ComponentTerm& z = terms[k];
    if (!(z.f > 0) || c.objectOf[z.component] == c.objectOf[w.component] ||
        c.scene.blending.blendable(z.component, w.component)) {
      continue;
    }
    if (out.rival < 0 || z.f > terms[static_cast<size_t>(out.rival)].f) {
      out.rival = static_cast<int>(k);
    }
  }
  if (out.rival >= 0) {
    const ComponentTerm& z = terms[static_cast<size_t>(out.rival)];
    const double apart = (w.g - z.g).norm() * c.h, gap = w.f - z.f;
    out.contactCells = apart > 0 ? gap / apart : 0.0;
    if (apart > 0) out.winnerShare = std::clamp(gap / apart + 0.5, 0.5, 1.0);
    out.band = out.band || out.contactCells < kBandCells;
  }
  return out;
}

// What one block of the lattice adds up to.
struct BlockResult {
  std::vector<double> objects, interior;
  std::vector<std::pair<std::uint32_t, double>> primitives;
  std::vector<std::uint32_t> bandCounts;
  std::vector<BandContribution> band;
  std::uint64_t points = 0;
};

// Gives `volume` of component terms[k]'s object to the primitives of it and of the
// components blending with it, in proportion to their positive fields.
void sharePrimitives(const Context& c, const std::vector<BandContribution>& contribs,
                     const std::vector<ComponentTerm>& terms, size_t k, double volume,
                     std::vector<double>& local, const std::vector<std::uint32_t>& candidates) {
  const int owner = terms[k].component;
  // Which terms share: the owner and the components blending with it (contributions come
  // in component order, as the terms do).
  bool group[64];
  const size_t n = std::min<size_t>(terms.size(), 64);
  for (size_t t = 0; t < n; ++t) {
    group[t] = terms[t].component == owner || c.scene.blending.blendable(terms[t].component, owner);
  }
  double total = 0;
  size_t t = 0;
  for (const BandContribution& b : contribs) {
    while (terms[t].component != c.packed[b.primitive].component) ++t;
    if (t < n && group[t] && b.f > 0) total += b.f;
  }
  if (!(total > 0)) return;
  t = 0;
  auto at = candidates.begin();
  for (const BandContribution& b : contribs) {
    while (terms[t].component != c.packed[b.primitive].component) ++t;
    if (!(t < n && group[t] && b.f > 0)) continue;
    at = std::lower_bound(at, candidates.end(), b.primitive);  // contributions ascend
    local[static_cast<size_t>(at - candidates.begin())] += volume * b.f / total;
  }
}

// The terms at p, and each primitive's contribution.
struct PointScratch {
  std::vector<BandContribution> contribs;
  std::vector<ComponentTerm> terms;
};

bool evaluatePoint(const Context& c, const Vec3& p, PointScratch& s) {
  s.contribs.clear();
  c.index.forEachCandidate(p, [&](std::uint32_t i) {
    const PackedPrimitive& q = c.packed[i];
    const Vec3 delta = q.offset(p);
    const double r2 = delta.squaredNorm();
    if (!(r2 < q.radius2)) return;
    BandContribution b;
    b.primitive = i;
    b.r2 = r2;
    b.delta = delta;
    q.potential.evaluateSquared(r2, b.f, b.slope);
    s.contribs.push_back(b);
  });
  if (s.contribs.empty()) return false;
  buildTerms(c, s.contribs.data(), s.contribs.data() + s.contribs.size(), nullptr, s.terms);
  return true;
}

// Adds `cells` cells of point v's volume to the block's sums (and, if `local` is given,
// to its primitives' shares).
void accumulate(const Context& c, const PointScratch& s, const PointVolume& v, double cells,
                bool keepBand, const std::vector<std::uint32_t>& candidates,
                std::vector<double>* local, BlockResult& out) {
  const double cell = c.h * c.h * c.h * cells;
  if (v.inside != 0) {
    const size_t w = static_cast<size_t>(v.winner);
    const double mine = v.inside * v.winnerShare * cell;
    out.objects[static_cast<size_t>(c.objectOf[s.terms[w].component])] += mine;
    if (local) sharePrimitives(c, s.contribs, s.terms, w, mine, *local, candidates);
    if (v.rival >= 0 && v.winnerShare < 1.0) {
      const size_t z = static_cast<size_t>(v.rival);
      const double theirs = v.inside * (1.0 - v.winnerShare) * cell;
      out.objects[static_cast<size_t>(c.objectOf[s.terms[z].component])] += theirs;
      if (local) sharePrimitives(c, s.contribs, s.terms, z, theirs, *local, candidates);
    }
  }
  if (v.band) {
    if (keepBand) {
      out.bandCounts.push_back(static_cast<std::uint32_t>(s.contribs.size()));
      out.band.insert(out.band.end(), s.contribs.begin(), s.contribs.end());
    }
  } else if (v.inside > 0) {
    out.interior[static_cast<size_t>(c.objectOf[s.terms[size_t(v.winner)].component])] +=
        v.inside * cell;
  }
}

// Whether a coarse point decides its 2x2x2 fine points: farther than kCoarseCells fine
// cells (first-order) from the surface and from any contact between objects, so that its
// fine points (sqrt(3)/2 cells away) are outside the partial-volume ramp (half a cell)
// even where the first-order distance overestimates twice over (as it does far inside or
// outside a small primitive), and mostly outside the band.
constexpr double kCoarseCells = 3.0;
bool decides(const PointVolume& v) {
  return v.farCells > kCoarseCells && v.contactCells > kCoarseCells;
}

// A block of kBlock³ coarse points, each at the centre of 2x2x2 fine lattice points: far
// from the surface the coarse point stands for its eight (most of the influenced space is
// well outside or inside), near it each fine point is evaluated.
BlockResult evaluateBlock(const Context& c, const Key& key,
                          const std::vector<std::uint32_t>& candidates, bool keepBand) {
  BlockResult out;
  const size_t objects = c.scene.objects.size();
  out.objects.assign(objects, 0.0);
  out.interior.assign(objects, 0.0);
  std::vector<double> local(candidates.size(), 0.0);
  PointScratch s, fine;
  for (int i = 0; i < kBlock; ++i) {
    for (int j = 0; j < kBlock; ++j) {
      for (int l = 0; l < kBlock; ++l) {
        const std::int64_t fi = 2 * (key.x * kBlock + i), fj = 2 * (key.y * kBlock + j),
                           fk = 2 * (key.z * kBlock + l);  // the first fine index
        const Vec3 coarse(double(fi + 1) * c.h, double(fj + 1) * c.h, double(fk + 1) * c.h);
        if (!evaluatePoint(c, coarse, s)) continue;
        ++out.points;
        const PointVolume v = pointVolume(c, s.terms);
        if (decides(v)) {
          accumulate(c, s, v, 8.0, keepBand, candidates, &local, out);
          continue;
        }
        // The primitives' shares of the eight fine cells' volume are the coarse point's: the
        // shares say where volume is, which needs no finer lattice (and costs most).
        double before = 0;
        for (const double o : out.objects) before += o;
        for (int f = 0; f < 8; ++f) {
          const Vec3 p((double(fi + (f & 1)) + 0.5) * c.h, (double(fj + ((f >> 1) & 1)) + 0.5) * c.h,
                       (double(fk + ((f >> 2) & 1)) + 0.5) * c.h);
          if (!evaluatePoint(c, p, fine)) continue;
          ++out.points;
          accumulate(c, fine, pointVolume(c, fine.terms), 1.0, keepBand, candidates, nullptr, out);
        }
        double added = -before;
        for (const double o : out.objects) added += o;
        if (added != 0 && v.winner >= 0) {
          sharePrimitives(c, s.contribs, s.terms, static_cast<size_t>(v.winner), added, local,
                          candidates);
        }
      }
    }
  }
  for (size_t m = 0; m < candidates.size(); ++m) {
    if (local[m] != 0.0) out.primitives.emplace_back(candidates[m], local[m]);
  }
  return out;
}

// The blocks of the lattice that some primitive's bounds reach, each with the primitives
// whose bounds overlap it (in increasing order), sorted by block.
std::vector<std::pair<Key, std::vector<std::uint32_t>>> blocksOf(const Scene& scene, double h) {
  std::vector<std::pair<Key, std::uint32_t>> pairs;
  for (std::uint32_t i = 0; i < scene.primitives.size(); ++i) {
    const Aabb b = scene.primitives[i].bounds();
    // Coarse point I is at (2I + 1) h; its fine points reach h farther.
    std::int64_t lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = floorDiv(static_cast<std::int64_t>(std::floor((b.min[a] / h - 2.0) / 2.0)), kBlock);
      hi[a] = floorDiv(static_cast<std::int64_t>(std::ceil(b.max[a] / h / 2.0)), kBlock);
    }
    for (std::int64_t x = lo[0]; x <= hi[0]; ++x) {
      for (std::int64_t y = lo[1]; y <= hi[1]; ++y) {
        for (std::int64_t z = lo[2]; z <= hi[2]; ++z) pairs.push_back({{x, y, z}, i});
      }
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const auto& a, const auto& b) {
    return a.first < b.first || (a.first == b.first && a.second < b.second);
  });
  std::vector<std::pair<Key, std::vector<std::uint32_t>>> blocks;
  for (const auto& [key, prim] : pairs) {
    if (blocks.empty() || !(blocks.back().first == key)) blocks.push_back({key, {}});
    blocks.back().second.push_back(prim);
  }
  return blocks;
}

// Adds a band point's volume (`cell` world units³ times its inside fraction) to the objects
// of its winner and, for a point split between two, its rival.
void addBandPoint(const Context& c, const std::vector<ComponentTerm>& terms, const PointVolume& v,
                  double cell, std::vector<double>& sums) {
  if (v.inside == 0) return;
  sums[size_t(c.objectOf[terms[size_t(v.winner)].component])] += v.inside * v.winnerShare * cell;
  if (v.rival >= 0) {
    sums[size_t(c.objectOf[terms[size_t(v.rival)].component])] +=
        v.inside * (1.0 - v.winnerShare) * cell;
  }
}

// The estimate's interior volumes plus the band sums of each chunk (in chunk order, so the
// result is the same on any number of threads).
std::vector<double> withInterior(const VolumeEstimate& e,
                                 const std::vector<std::vector<double>>& sums) {
  std::vector<double> out = e.interior;
  for (const auto& s : sums) {
    for (size_t o = 0; o < out.size(); ++o) out[o] += s[o];
  }
  return out;
}

}  // namespace

VolumeEstimate estimateVolumes(const Scene& scene, double spacing, bool keepBand) {
  CLAY_CHECK(spacing > 0 && std::isfinite(spacing));
  const Context c = makeContext(scene, spacing, true);
  const auto blocks = blocksOf(scene, spacing);
  std::vector<BlockResult> results(blocks.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, blocks.size()), [&](const auto& r) {
    for (size_t b = r.begin(); b != r.end(); ++b) {
      results[b] = evaluateBlock(c, blocks[b].first, blocks[b].second, keepBand);
    }
  });
  VolumeEstimate e;
  e.spacing = spacing;
  e.objects.assign(scene.objects.size(), 0.0);
  e.interior.assign(scene.objects.size(), 0.0);
  e.primitives.assign(scene.primitives.size(), 0.0);
  e.bandStart.push_back(0);
  size_t bandPoints = 0, bandTerms = 0;
  for (const BlockResult& r : results) {
    bandPoints += r.bandCounts.size();
    bandTerms += r.band.size();
  }
  e.bandStart.reserve(bandPoints + 1);
  e.band.reserve(bandTerms);
  for (const BlockResult& r : results) {  // in block order: the same sums on any threads
    for (size_t o = 0; o < e.objects.size(); ++o) {
      e.objects[o] += r.objects[o];
      e.interior[o] += r.interior[o];
    }
    for (const auto& [prim, v] : r.primitives) e.primitives[prim] += v;
    for (const std::uint32_t n : r.bandCounts) e.bandStart.push_back(e.bandStart.back() + n);
    e.band.insert(e.band.end(), r.band.begin(), r.band.end());
    e.points += r.points;
  }
  return e;
}

LinearBand linearBand(const Scene& scene, const VolumeEstimate& e, const std::vector<double>& w) {
  CLAY_CHECK(w.size() == scene.primitives.size() && !e.bandStart.empty());
  const Context c = makeContext(scene, e.spacing, false);
  LinearBand out;
  out.start.reserve(e.bandStart.size());
  out.terms.reserve(e.band.size());
  out.start.push_back(0);
  for (size_t p = 0; p + 1 < e.bandStart.size(); ++p) {
    for (std::uint32_t k = e.bandStart[p]; k < e.bandStart[p + 1]; ++k) {
      const BandContribution& b = e.band[k];
      const PackedPrimitive& q = c.packed[b.primitive];
      if (out.terms.size() == out.start.back() || out.terms.back().component != q.component) {
        out.terms.push_back({});
        out.terms.back().component = q.component;
      }
      LinearTerm& t = out.terms.back();
      const double wi = w[b.primitive];
      const Vec3 g = b.slope * b.delta;
      t.f += b.f;
      t.df += wi * b.f;
      t.g += g;
      t.dg += wi * g;
      if (!c.taper.empty()) {
        const Vec3 r = (1.0 - b.r2 / q.radius2) * c.taper[b.primitive] * g;
        t.rim += r;
        t.drim += wi * r;
      }
    }
    out.start.push_back(static_cast<std::uint32_t>(out.terms.size()));
  }
  return out;
}

std::vector<double> linearBandVolumes(const Scene& scene, const VolumeEstimate& e,
                                      const LinearBand& band, const std::vector<double>& lambda) {
  const Context c = makeContext(scene, e.spacing, false);
  const size_t points = band.start.size() - 1;
  constexpr size_t kChunk = 1024;
  const size_t chunks = (points + kChunk - 1) / kChunk;
  std::vector<std::vector<double>> sums(chunks, std::vector<double>(scene.objects.size(), 0.0));
  const double cell = c.h * c.h * c.h;
  tbb::parallel_for(tbb::blocked_range<size_t>(0, chunks), [&](const auto& r) {
    std::vector<ComponentTerm> terms;
    for (size_t k = r.begin(); k != r.end(); ++k) {
      for (size_t p = k * kChunk; p < std::min(points, (k + 1) * kChunk); ++p) {
        terms.clear();
        for (std::uint32_t i = band.start[p]; i < band.start[p + 1]; ++i) {
          const LinearTerm& t = band.terms[i];
          const double l = lambda[static_cast<size_t>(c.objectOf[t.component])];
          terms.push_back({t.component, t.f + l * t.df, t.g + l * t.dg, t.rim + l * t.drim});
        }
        addBandPoint(c, terms, pointVolume(c, terms), cell, sums[k]);
      }
    }
  });
  return withInterior(e, sums);
}

double bandReach(const Scene& scene, const VolumeEstimate& e, const LinearBand& band,
                 const std::vector<double>& lambda) {
  const Context c = makeContext(scene, e.spacing, false);
  const size_t points = band.start.size() - 1;
  constexpr size_t kChunk = 1024;
  const size_t chunks = (points + kChunk - 1) / kChunk;
  std::vector<double> largest(chunks, 0.0);
  // A point's first-order distance to the surface in cells, and whether it has one.
  auto cells = [&](const std::vector<ComponentTerm>& terms, double& d) {
    const FieldSample s = combineTerms<true>(terms.data(), terms.size(), c.scene.blending, c.iso,
                                             BlendingRule::Conditional, c.scene.contact);
    const double slope = s.gradient.norm() * c.h;
    d = slope > 0 ? (s.value - c.iso) / slope : 0.0;
    return s.component >= 0 && slope > 0;
  };
  tbb::parallel_for(tbb::blocked_range<size_t>(0, chunks), [&](const auto& r) {
    std::vector<ComponentTerm> before, after;
    for (size_t k = r.begin(); k != r.end(); ++k) {
      for (size_t p = k * kChunk; p < std::min(points, (k + 1) * kChunk); ++p) {
        before.clear();
        after.clear();
        for (std::uint32_t i = band.start[p]; i < band.start[p + 1]; ++i) {
          const LinearTerm& t = band.terms[i];
          const double l = lambda[static_cast<size_t>(c.objectOf[t.component])];
          before.push_back({t.component, t.f, t.g, t.rim});
          after.push_back({t.component, t.f + l * t.df, t.g + l * t.dg, t.rim + l * t.drim});
        }
        double d0 = 0, d1 = 0;
        if (cells(after, d1) && std::abs(d1) < 1.0 && cells(before, d0)) {
          largest[k] = std::max(largest[k], std::abs(d0));
        }
      }
    }
  });
  double out = 0;
  for (const double m : largest) out = std::max(out, m);
  return out;
}

double volumeSpacing(const Scene& scene, double maxPoints) {
  double finest = std::numeric_limits<double>::infinity(), influence = 0;
  for (const Primitive& p : scene.primitives) {
    const auto r = p.potential.isoRadius(scene.iso);
    finest = std::min(finest, r ? *r : p.radius());
    const Aabb b = p.bounds();
    const Vec3 size = b.max - b.min;
    influence += size.x() * size.y() * size.z() * 0.52;  // a ball in its box
  }
  if (!std::isfinite(finest) || !(finest > 0)) return 1.0;
  const double h = finest / 3.0;
  // Boxes overlap, so this overestimates the points: the bound is conservative.
  return std::max(h, std::cbrt(influence / maxPoints));
}

}  // namespace clay::anim
