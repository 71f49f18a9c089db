// SPDX-License-Identifier: Apache-2.0
// The pixel loop both renderers share (mesh and exact): every pixel's samples at the same
// sub-pixel positions, averaged colour and coverage, the nearest sample's depth, normal and
// component, rows in parallel. Every pixel depends only on its own samples, so any split of
// the rows gives the same bits; integer counters sum the same in any order.
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "core/stopwatch.h"
#include "render/render.h"
#include "render/sample_pattern.h"

namespace clay::render {

/// The scale shadow-ray offsets are relative to: the box's diagonal or its largest
/// coordinate, whichever is larger (float rounding of hits grows with the coordinates); 1
/// for an empty box.
inline double sceneExtent(const Aabb& box) {
  if (box.empty()) return 1.0;
  return std::max((box.max - box.min).norm(),
                  std::max(box.max.cwiseAbs().maxCoeff(), box.min.cwiseAbs().maxCoeff()));
}

/// The unit directions towards options.lights, in order.
inline std::vector<Vec3> lightDirections(const RenderOptions& options) {
  std::vector<Vec3> dirs;
  for (const Light& light : options.lights) dirs.push_back(light.direction.normalized());
  return dirs;
}

/// Ambient plus, for each light whose direction l (from lightDirections) faces the unit
/// normal n and for which `occluded(l)` is false, Lambert and Blinn-Phong as seen along
/// `view` (unit, towards the eye), on the linear base colour. `occluded` is called only
/// when options.shadows is on, and only for lights facing n (each call is a shadow ray).
template <class Occluded>
Vec3 lightPoint(const RenderOptions& options, const std::vector<Vec3>& lightDirs, const Vec3& n,
                const Vec3& view, const Vec3& base, Occluded&& occluded) {
  Vec3 colour = options.ambient.cwiseProduct(base);
  for (std::size_t i = 0; i < lightDirs.size(); ++i) {
    const Vec3& l = lightDirs[i];
    const double lambert = n.dot(l);
    if (lambert <= 0) continue;
    if (options.shadows && occluded(l)) continue;
    const Vec3 h = (l + view).normalized();
    const double spec = options.specular * std::pow(std::max(0.0, n.dot(h)), options.shininess);
    colour += options.lights[i].colour.cwiseProduct(lambert * base + Vec3::Constant(spec));
  }
  return colour;
}

/// Whether options.floor hides the light towards l from points above it: a light below
/// the floor's horizon shines from behind the (infinite) plane.
inline bool floorBlocks(const RenderOptions& options, const Vec3& l) {
  return options.floor && l.dot(options.floor->normal) < 0;
}

/// A hit's shading: linear colour, the normal facing the camera, the component.
struct Shaded {
  Vec3 colour;
  Vec3 normal;
  std::int32_t component;
};

/// What one sample of a pixel saw: the hit's distance along the (unit) primary ray and its
/// shading.
struct PixelSample {
  double t = 0.0;
  Vec3 colour = Vec3::Zero();  ///< Linear RGB.
  Vec3 normal = Vec3::Zero();  ///< World unit normal facing the camera.
  std::int32_t component = -1;
};

/// The sample of options.floor for a primary ray whose nearest surface hit is at tSurface
/// (+inf for none): nullopt when there is no floor, the ray starts below it, misses it or
/// meets the surface first. Its shadow rays start shadowOffset above the floor and ask
/// `occluded(ray)` (the renderer's surface); the floor's component is -1.
template <class Occluded>
std::optional<PixelSample> floorSample(const RenderOptions& options,
                                       const std::vector<Vec3>& lightDirs, const Ray& ray,
                                       double tSurface, double shadowOffset, Occluded&& occluded,
                                       std::uint64_t& shadowRays) {
  if (!options.floor) return std::nullopt;
  const Vec3& n = options.floor->normal;
  const double height = n.dot(ray.origin) - options.floor->offset, rate = n.dot(ray.direction);
  if (!(height > 0) || !(rate < 0)) return std::nullopt;
  const double t = -height / rate;
  if (!(t > ray.tMin) || !(t < tSurface)) return std::nullopt;
  const Vec3 p = ray.origin + t * ray.direction;
  const Vec3 colour = lightPoint(options, lightDirs, n, -ray.direction.normalized(),
                                 options.floorColour, [&](const Vec3& l) {
                                   Ray shadow;
                                   shadow.origin = p + shadowOffset * n;
                                   shadow.direction = l;
                                   ++shadowRays;
                                   return occluded(shadow);
                                 });
  return PixelSample{t, colour, n, -1};
}

/// A rectangle of pixels, [x0, x1) x [y0, y1); its samples' rays pass through the
/// continuous image rectangle with those corners.
struct PixelTile {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

/// Pixels a side of the blocks renderTiles hands out as tasks, and of the tiles in them.
inline constexpr int kPixelBlock = 64;
inline constexpr int kPixelTile = 8;

/// Renders options.camera's image by blocks of kPixelBlock pixels a side (in parallel),
/// each cut into tiles of kPixelTile: `blockTracer(block)` is called once per block and
/// returns a callable `tileTracer(tile)`, called once per tile of the block, which returns
/// the tile's `trace(ray, shadowRays)`: the sample of one primary ray (nullopt for a
/// miss), adding the shadow rays it cast to `shadowRays`. The levels let a tracer prepare
/// what the rays of a block or a tile share. Fills `stats` (primary and shadow rays, trace
/// time since `start`) when given. Preconditions: the camera and options are valid (the
/// caller checked them).
template <class BlockTracer>
RenderedImage renderTiles(const RenderOptions& options, BlockTracer&& blockTracer,
                          RenderStats* stats, std::chrono::steady_clock::time_point start) {
  const Camera& camera = options.camera;
  const int width = camera.width, height = camera.height;
  const auto pixels = std::size_t(width) * std::size_t(height);
  RenderedImage image;
  image.width = width;
  image.height = height;
  image.rgba.assign(4 * pixels, 0.0f);
  image.depth.assign(pixels, std::numeric_limits<float>::infinity());
  image.normal.assign(3 * pixels, 0.0f);
  image.component.assign(pixels, -1);
  for (int a = 0; a < 3; ++a) image.background[std::size_t(a)] = float(options.background[a]);
  const auto spp = std::uint32_t(options.spp);
  std::atomic<std::uint64_t> shadowRays{0};
  const CameraBasis frame = camera.basis();
  const int blocksX = (width + kPixelBlock - 1) / kPixelBlock;
  const int blocks = blocksX * ((height + kPixelBlock - 1) / kPixelBlock);
  auto renderPixel = [&](int x, int y, auto& trace, std::uint64_t& localShadowRays) {
    const std::uint32_t pattern = pixelPattern(x, y);
    Vec3 sum = Vec3::Zero();
    std::uint32_t hits = 0;
    PixelSample nearest;
    nearest.t = std::numeric_limits<double>::infinity();
    for (std::uint32_t s = 0; s < spp; ++s) {
      const Eigen::Vector2d o = subPixel(s, spp, pattern);
      const Ray ray = camera.primaryRay(frame, double(x) + o.x(), double(y) + o.y());
      const std::optional<PixelSample> sample = trace(ray, localShadowRays);
      if (!sample) continue;
      sum += sample->colour;
      ++hits;
      if (sample->t < nearest.t) nearest = *sample;
    }
    if (hits == 0) return;
    const std::size_t i = std::size_t(y) * std::size_t(width) + std::size_t(x);
    for (int a = 0; a < 3; ++a) {
      image.rgba[4 * i + std::size_t(a)] = float(sum[a] / double(spp));
      image.normal[3 * i + std::size_t(a)] = float(nearest.normal[a]);
    }
    image.rgba[4 * i + 3] = float(double(hits) / double(spp));
    image.depth[i] = float(nearest.t);
    image.component[i] = nearest.component;
  };
  tbb::parallel_for(tbb::blocked_range<int>(0, blocks, 1), [&](const tbb::blocked_range<int>& r) {
    std::uint64_t localShadowRays = 0;
    for (int b = r.begin(); b != r.end(); ++b) {
      PixelTile block;
      block.x0 = (b % blocksX) * kPixelBlock;
      block.y0 = (b / blocksX) * kPixelBlock;
      block.x1 = std::min(width, block.x0 + kPixelBlock);
      block.y1 = std::min(height, block.y0 + kPixelBlock);
      auto tileTracer = blockTracer(block);
      for (int ty = block.y0; ty < block.y1; ty += kPixelTile) {
        for (int tx = block.x0; tx < block.x1; tx += kPixelTile) {
          const PixelTile tile{tx, ty, std::min(block.x1, tx + kPixelTile),
                               std::min(block.y1, ty + kPixelTile)};
          auto trace = tileTracer(tile);
          for (int y = tile.y0; y < tile.y1; ++y) {
            for (int x = tile.x0; x < tile.x1; ++x) renderPixel(x, y, trace, localShadowRays);
          }
        }
      }
    }
    shadowRays += localShadowRays;
  });
  if (stats) {
    *stats = RenderStats{};
    stats->primaryRays = std::uint64_t(pixels) * spp;
    stats->shadowRays = shadowRays.load();
    stats->traceSeconds = secondsSince(start);
  }
  return image;
}

/// renderTiles with one `trace(ray, shadowRays)` for every tile.
template <class Trace>
RenderedImage renderPixels(const RenderOptions& options, Trace&& trace, RenderStats* stats,
                           std::chrono::steady_clock::time_point start) {
  return renderTiles(
      options,
      [&](const PixelTile&) {
        return [&](const PixelTile&) {
          return [&](const Ray& ray, std::uint64_t& shadowRays) { return trace(ray, shadowRays); };
        };
      },
      stats, start);
}

}  // namespace clay::render
