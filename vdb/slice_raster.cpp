// SPDX-License-Identifier: Apache-2.0
#include "vdb/slice_raster.h"

#include <openvdb/tools/Interpolation.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>

#include "core/check.h"
#include "core/error.h"

namespace clay::vdb {

namespace {

constexpr std::uint64_t kMaxPixels = std::uint64_t(1) << 26;

void checkWindow(const SliceWindow& w) {
  if (w.width <= 0 || w.height <= 0 || !(w.pixel > 0)) {
    throw ModelError("slice: the image size and pixel size must be positive");
  }
  if (std::uint64_t(w.width) * std::uint64_t(w.height) > kMaxPixels) {
    throw RefusedError("slice: " + std::to_string(w.width) + "x" + std::to_string(w.height) +
                     " pixels is over the limit of 2^26; ask for a smaller --size");
  }
}

SliceRaster emptyRaster(const SlicePlane& plane, const SliceWindow& window, double iso) {
  checkWindow(window);
  SliceRaster r;
  r.plane = plane;
  r.window = window;
  r.iso = iso;
  const std::size_t n = std::size_t(window.width) * std::size_t(window.height);
  r.value.assign(n, 0.0f);
  r.winner.assign(n, -1);
  return r;
}

template <class F>
void forEachPixel(const SliceWindow& w, F&& f) {
  tbb::parallel_for(tbb::blocked_range<int>(0, w.height), [&](const tbb::blocked_range<int>& rows) {
    for (int j = rows.begin(); j != rows.end(); ++j) {
      for (int i = 0; i < w.width; ++i) f(i, j);
    }
  });
}

}  // namespace

SliceWindow fitWindow(const Aabb& box, const SlicePlane& plane, int width, int height,
                      double margin) {
  double aLo = 1e300, aHi = -1e300, bLo = 1e300, bHi = -1e300;
  for (int k = 0; k < 8; ++k) {
    const Vec3 corner((k & 1) ? box.max.x() : box.min.x(), (k & 2) ? box.max.y() : box.min.y(),
                      (k & 4) ? box.max.z() : box.min.z());
    const Eigen::Vector2d c = plane.coordinates(corner);
    aLo = std::min(aLo, c.x());
    aHi = std::max(aHi, c.x());
    bLo = std::min(bLo, c.y());
    bHi = std::max(bHi, c.y());
  }
  SliceWindow w;
  w.width = width;
  w.height = height;
  const double spanA = std::max(aHi - aLo, 1e-9), spanB = std::max(bHi - bLo, 1e-9);
  w.pixel = std::max(spanA / width, spanB / height) * (1 + 2 * margin);
  w.aMin = 0.5 * (aLo + aHi) - 0.5 * w.pixel * width;
  w.bMax = 0.5 * (bLo + bHi) + 0.5 * w.pixel * height;
  return w;
}

SliceRaster sliceScene(const Scene& scene, const FieldOptions& options, const SlicePlane& plane,
                       const SliceWindow& window) {
  SliceRaster r = emptyRaster(plane, window, scene.iso);
  const SceneField field(scene, options);
  for (const SceneComponent& c : scene.components) {
    r.names.push_back(c.name);
    r.colours.emplace_back(c.colour.r, c.colour.g, c.colour.b);
  }
  const std::size_t n = r.value.size();
  std::vector<std::int32_t> second(n, -1);
  forEachPixel(window, [&](int i, int j) {
    const Eigen::Vector2d c = window.centre(i, j);
    const Vec3 p = plane.point(c.x(), c.y());
    const FieldSample s = field.sample(p);
    const std::size_t k = r.index(i, j);
    r.value[k] = float(s.value);
    if (!(s.value >= scene.iso)) return;
    r.winner[k] = s.component;
    double best = -1e300;
    for (const ComponentTerm& v : field.componentValues(p)) {
      if (v.component != s.component && v.f > best) {
        best = v.f;
        second[k] = v.component;
      }
    }
  });
  std::set<std::pair<int, int>> pairs;
  for (std::size_t k = 0; k < n; ++k) {
    const int a = r.winner[k], b = second[k];
    if (a < 0 || b < 0 || scene.blending.blendable(a, b)) continue;
    if (scene.contact.rule == ContactRule::Overlap) break;  // superimposed: no contacts
    pairs.insert({std::min(a, b), std::max(a, b)});
  }
  r.contactPairs.assign(pairs.begin(), pairs.end());
  r.contactFields.assign(r.contactPairs.size(), std::vector<float>(n, 0.0f));
  if (!r.contactPairs.empty()) {
    std::map<int, std::vector<std::size_t>> byComponent;  // pair indices per component
    for (std::size_t q = 0; q < r.contactPairs.size(); ++q) {
      byComponent[r.contactPairs[q].first].push_back(q);
      byComponent[r.contactPairs[q].second].push_back(q);
    }
    forEachPixel(window, [&](int i, int j) {
      const Eigen::Vector2d c = window.centre(i, j);
      const std::size_t k = r.index(i, j);
      for (const ComponentTerm& v : field.componentValues(plane.point(c.x(), c.y()))) {
        const auto it = byComponent.find(v.component);
        if (it == byComponent.end()) continue;
        for (const std::size_t q : it->second) {
          const float sign = r.contactPairs[q].first == v.component ? 1.0f : -1.0f;
          r.contactFields[q][k] += sign * float(v.f);
        }
      }
    });
  }
  for (const SceneComponent& c : scene.components) {
    for (std::uint32_t k = c.firstPrimitive; k < c.firstPrimitive + c.primitiveCount; ++k) {
      const Primitive& p = scene.primitives[k];
      PrimitiveSection s;
      s.outline = influenceSection(p, plane);
      if (s.outline.empty()) continue;
      s.positive = p.strength() > 0;
      s.component = int(&c - scene.components.data());
      r.sections.push_back(std::move(s));
    }
  }
  return r;
}

SliceRaster sliceGrids(const frames::Frame& frame, const SlicePlane& plane, const SliceWindow& window) {
  CLAY_CHECK(frame.field || frame.density);
  // The raw field where the frame has it (contact surfaces show), else the union's fog.
  const openvdb::FloatGrid& density = frame.field ? *frame.field : *frame.density;
  const openvdb::Int32Grid* component = frame.component.get();
  const openvdb::Vec3SGrid* colour = frame.colour.get();
  const double iso = frame.field ? frame.meta.iso : frames::kFogIso;
  const std::vector<std::string>& names = frame.meta.components;
  const std::vector<std::pair<int, int>>* blendable =
      frame.meta.blendable ? &*frame.meta.blendable : nullptr;
  SliceRaster r = emptyRaster(plane, window, iso);
  const std::size_t n = r.value.size();
  std::vector<Vec3> pixelColour(colour ? n : 0, Vec3::Zero());
  forEachPixel(window, [&](int i, int j) {
    // Accessors are per call: they cache nodes and are not thread-safe.
    const openvdb::tools::GridSampler<openvdb::FloatGrid, openvdb::tools::BoxSampler> f(density);
    const Eigen::Vector2d c = window.centre(i, j);
    const Vec3 p = plane.point(c.x(), c.y());
    const openvdb::Vec3d w(p.x(), p.y(), p.z());
    const std::size_t k = r.index(i, j);
    r.value[k] = f.wsSample(w);
    if (!(double(r.value[k]) >= iso)) return;
    if (component) {
      const openvdb::tools::GridSampler<openvdb::Int32Grid, openvdb::tools::PointSampler> l(
          *component);
      r.winner[k] = std::max(0, int(l.wsSample(w)));
    } else {
      r.winner[k] = 0;
    }
    if (colour) {
      const openvdb::tools::GridSampler<openvdb::Vec3SGrid, openvdb::tools::BoxSampler> cd(*colour);
      const openvdb::Vec3s v = cd.wsSample(w);
      pixelColour[k] = Vec3(double(v.x()), double(v.y()), double(v.z()));
    }
  });
  // The winners are indices the reader checked (frames::checkFrameValues): sizes from them are
  // bounded.
  int count = int(names.size());
  for (const std::int32_t w : r.winner) {
    CLAY_CHECK(w < frames::kMaxUnnamedComponents);
    count = std::max(count, w + 1);
  }
  std::vector<Vec3> sum(std::size_t(count), Vec3::Zero());
  std::vector<double> pixels(std::size_t(count), 0);
  for (std::size_t k = 0; k < n; ++k) {
    if (r.winner[k] < 0) continue;
    pixels[std::size_t(r.winner[k])] += 1;
    if (colour) sum[std::size_t(r.winner[k])] += pixelColour[k];
  }
  for (int c = 0; c < count; ++c) {
    r.names.push_back(c < int(names.size()) ? names[std::size_t(c)]
                                            : "component " + std::to_string(c));
    const double m = pixels[std::size_t(c)];
    r.colours.push_back(colour && m > 0 ? Vec3(sum[std::size_t(c)] / m) : Vec3(0.7, 0.7, 0.7));
  }
  // Labels meeting between 4-neighbours, less the pairs the file says blend (without that
  // record every touching pair is a contact).
  std::vector<std::pair<int, int>> blends;
  if (blendable) {
    blends = *blendable;
    std::sort(blends.begin(), blends.end());
  }
  std::set<std::pair<int, int>> pairs;
  const SliceWindow& w = window;
  for (int j = 0; j < w.height; ++j) {
    for (int i = 0; i < w.width; ++i) {
      const int a = r.winner[r.index(i, j)];
      if (a < 0) continue;
      for (const auto& [di, dj] : {std::pair<int, int>{1, 0}, {0, 1}}) {
        if (i + di >= w.width || j + dj >= w.height) continue;
        const int b = r.winner[r.index(i + di, j + dj)];
        if (b < 0 || b == a) continue;
        const std::pair<int, int> pair{std::min(a, b), std::max(a, b)};
        if (std::binary_search(blends.begin(), blends.end(), pair)) continue;
        pairs.insert(pair);
      }
    }
  }
  r.contactPairs.assign(pairs.begin(), pairs.end());
  for (const auto& [a, b] : r.contactPairs) {
    std::vector<float> d(n, 1.0f);
    for (std::size_t k = 0; k < n; ++k) d[k] = r.winner[k] == b ? -1.0f : 1.0f;
    r.contactFields.push_back(std::move(d));
  }
  return r;
}

Aabb activeBounds(const openvdb::FloatGrid& grid) {
  Aabb box;
  const openvdb::CoordBBox b = grid.evalActiveVoxelBoundingBox();
  if (b.empty()) return box;
  const openvdb::Vec3d lo = grid.indexToWorld(b.min().asVec3d());
  const openvdb::Vec3d hi = grid.indexToWorld(b.max().asVec3d());
  box.extend(Vec3(lo.x(), lo.y(), lo.z()));
  box.extend(Vec3(hi.x(), hi.y(), hi.z()));
  return box;
}

}  // namespace clay::vdb
