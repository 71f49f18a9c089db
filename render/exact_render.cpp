// SPDX-License-Identifier: Apache-2.0
#include "render/exact_render.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/stopwatch.h"
#include "render/pixel_loop.h"

namespace clay::render {

namespace {

class Shader {
 public:
  Shader(const ExactSurface& surface, const RenderOptions& options)
      : surface_(surface), options_(options) {
    lightDirs_ = lightDirections(options);
    // Hits are exact to double rounding, so shadow rays may start much closer to the
    // surface than the mesh renderer's 1e-4 (float hits), which darkens less at grazing
    // light.
    shadowOffset_ = 1e-7 * sceneExtent(surface.bounds());
  }

  /// Shades `hit`, adding its shadow rays' work to `work`.
  Shaded shade(const Ray& ray, const SurfaceHit& hit, std::uint64_t& shadowRays,
               ExactWork& work) const {
    const Vec3 view = -ray.direction.normalized();
    Vec3 n = hit.normal.squaredNorm() > 0 ? hit.normal : view;
    if (n.dot(view) < 0) n = -n;  // seen from inside: light the side facing the camera
    const Vec3 colour = lightPoint(options_, lightDirs_, n, view, hit.colour, [&](const Vec3& l) {
      if (floorBlocks(options_, l)) return true;
      Ray shadow;
      shadow.origin = hit.point + shadowOffset_ * n;
      shadow.direction = l;
      ++shadowRays;
      return surface_.occluded(shadow, std::numeric_limits<double>::infinity(), &work);
    });
    return {colour, n, hit.component};
  }

  const std::vector<Vec3>& lightDirs() const { return lightDirs_; }
  double shadowOffset() const { return shadowOffset_; }

 private:
  const ExactSurface& surface_;
  const RenderOptions& options_;
  std::vector<Vec3> lightDirs_;
  double shadowOffset_ = 0;
};

}  // namespace

RenderedImage renderExact(const Scene& scene, const RenderOptions& options, RenderStats* stats) {
  validateRenderOptions(options);  // before building the surface
  const auto start = std::chrono::steady_clock::now();
  const ExactSurface surface(scene);
  const double build = secondsSince(start);
  RenderedImage image = renderExact(surface, options, stats);
  if (stats) stats->buildSeconds = build;
  return image;
}

RenderedImage renderExact(const ExactSurface& surface, const RenderOptions& options,
                          RenderStats* stats) {
  validateRenderOptions(options);
  const auto start = std::chrono::steady_clock::now();
  tbb::enumerable_thread_specific<ExactWork> work;
  const Shader shader(surface, options);
  const Camera& camera = options.camera;
  const CameraBasis frame = camera.basis();
  auto coneOf = [&](const PixelTile& t) { return tileCone(camera, frame, t.x0, t.y0, t.x1, t.y1); };
  // Primary rays share the eye: what a block's and then a tile's cone may meet is gathered
  // once, and each ray sweeps its tile's list instead of walking the BVH.
  RenderedImage image = renderTiles(
      options,
      [&](const PixelTile& block) {
        CandidateList blockIds;
        surface.candidates(coneOf(block), nullptr, blockIds);
        return [&, blockIds = std::move(blockIds)](const PixelTile& tile) {
          CandidateList ids;
          surface.candidates(coneOf(tile), &blockIds, ids);
          ExactWork& counts = work.local();
          return [&, ids = std::move(ids), &counts = counts](
                     const Ray& ray, std::uint64_t& shadowRays) -> std::optional<PixelSample> {
            const SurfaceHit hit =
                surface.intersect(ray, ids, std::numeric_limits<double>::infinity(), &counts);
            auto occluded = [&](const Ray& r) {
              return surface.occluded(r, std::numeric_limits<double>::infinity(), &counts);
            };
            if (auto floor = floorSample(options, shader.lightDirs(), ray, hit.t,
                                         shader.shadowOffset(), occluded, shadowRays)) {
              return floor;
            }
            if (!hit.hit) return std::nullopt;
            const Shaded shaded = shader.shade(ray, hit, shadowRays, counts);
            return PixelSample{hit.t, shaded.colour, shaded.normal, shaded.component};
          };
        };
      },
      stats, start);
  if (stats) {
    stats->exact = {};
    for (const ExactWork& w : work) stats->exact += w;
  }
  return image;
}

}  // namespace clay::render
