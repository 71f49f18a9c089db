#include "vdb/exact_render.h"
#include "vdb/sample_pattern.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"

namespace clay::vdb {

namespace {

struct Shaded {
  Vec3 colour;
  Vec3 normal;
  std::int32_t component;
};

class Shader {
 public:
  Shader(const ExactSurface& surface, const RenderOptions& options)
      : surface_(surface), options_(options) {
    for (const Light& light : options.lights) lightDirs_.push_back(light.direction.normalized());
    const Aabb& box = surface.bounds();
    const double extent =
        box.empty() ? 1.0
                    : std::max((box.max - box.min).norm(), std::max(box.max.cwiseAbs().maxCoeff(),
                                                                    box.min.cwiseAbs().maxCoeff()));
    // Hits are exact to double rounding, so shadow rays may start much closer to the
    // surface than the mesh renderer's 1e-4 (float hits), which darkens less at grazing
    // light.
    shadowOffset_ = 1e-7 * extent;
  }

  Shaded shade(const Ray& ray, const SurfaceHit& hit, std::uint64_t& shadowRays) const {
    const Vec3 view = -ray.direction.normalized();
    Vec3 n = hit.normal.squaredNorm() > 0 ? hit.normal : view;
    if (n.dot(view) < 0) n = -n;  // seen from inside: light the side facing the camera
    Vec3 colour = options_.ambient.cwiseProduct(hit.colour);
    for (std::size_t i = 0; i < lightDirs_.size(); ++i) {
      const Vec3& l = lightDirs_[i];
      const double lambert = n.dot(l);
      if (lambert <= 0) continue;
      if (options_.shadows) {
        Ray shadow;
        shadow.origin = hit.point + shadowOffset_ * n;
        shadow.direction = l;
        ++shadowRays;
        if (surface_.occluded(shadow, std::numeric_limits<double>::infinity())) continue;
      }
      const Vec3 h = (l + view).normalized();
      const double spec = options_.specular * std::pow(std::max(0.0, n.dot(h)), options_.shininess);
      colour += options_.lights[i].colour.cwiseProduct(lambert * hit.colour + Vec3::Constant(spec));
    }
    return {colour, n, hit.component};
  }

 private:
  const ExactSurface& surface_;
  const RenderOptions& options_;
  std::vector<Vec3> lightDirs_;
  double shadowOffset_ = 0;
};

void validate(const RenderOptions& options) {
  options.camera.validate();
  const long long pixels = static_cast<long long>(options.camera.width) * options.camera.height;
  if (pixels > kMaxRenderPixels) {
    throw LimitError("render: " + std::to_string(options.camera.width) + "x" +
                     std::to_string(options.camera.height) + " exceeds the limit of " +
                     std::to_string(kMaxRenderPixels) + " pixels; render a smaller image");
  }
  if (options.spp < 1) throw ModelError("render: samples per pixel must be at least 1");
  if (!(options.specular >= 0) || !(options.shininess > 0)) {
    throw ModelError("render: specular must be >= 0 and shininess > 0");
  }
  for (const Light& light : options.lights) {
    if (!isFinite(light.direction) || light.direction.squaredNorm() == 0 ||
        !isFinite(light.colour)) {
      throw ModelError("render: a light has a zero or non-finite direction or colour");
    }
  }
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

RenderedImage renderExact(const Scene& scene, const RenderOptions& options, RenderStats* stats) {
  validate(options);  // before building the surface
  const auto start = std::chrono::steady_clock::now();
  const ExactSurface surface(scene);
  const double build = secondsSince(start);
  RenderedImage image = renderExact(surface, options, stats);
  if (stats) stats->buildSeconds = build;
  return image;
}

RenderedImage renderExact(const ExactSurface& surface, const RenderOptions& options,
                          RenderStats* stats) {
  validate(options);
  const auto start = std::chrono::steady_clock::now();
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
  for (int a = 0; a < 3; ++a) image.background[a] = float(options.background[a]);

  const Shader shader(surface, options);
  const auto spp = std::uint32_t(options.spp);
  std::atomic<std::uint64_t> shadowRays{0};
  // Every pixel depends only on its own samples: any split of the rows gives the same bits.
  tbb::parallel_for(tbb::blocked_range<int>(0, height), [&](const tbb::blocked_range<int>& rows) {
    std::uint64_t localShadowRays = 0;
    for (int y = rows.begin(); y != rows.end(); ++y) {
      for (int x = 0; x < width; ++x) {
        const std::uint32_t pattern = pixelPattern(x, y);
        Vec3 sum = Vec3::Zero();
        std::uint32_t hits = 0;
        double nearest = std::numeric_limits<double>::infinity();
        Shaded nearestShade{Vec3::Zero(), Vec3::Zero(), -1};
        for (std::uint32_t s = 0; s < spp; ++s) {
          const Eigen::Vector2d o = subPixel(s, spp, pattern);
          const Ray ray = camera.primaryRay(double(x) + o.x(), double(y) + o.y());
          const SurfaceHit hit = surface.intersect(ray);
          if (!hit.hit) continue;
          const Shaded shaded = shader.shade(ray, hit, localShadowRays);
          sum += shaded.colour;
          ++hits;
          if (hit.t < nearest) {
            nearest = hit.t;
            nearestShade = shaded;
          }
        }
        if (hits == 0) continue;
        const std::size_t i = std::size_t(y) * std::size_t(width) + std::size_t(x);
        for (int a = 0; a < 3; ++a) {
          image.rgba[4 * i + a] = float(sum[a] / double(spp));
          image.normal[3 * i + a] = float(nearestShade.normal[a]);
        }
        image.rgba[4 * i + 3] = float(double(hits) / double(spp));
        image.depth[i] = float(nearest);
        image.component[i] = nearestShade.component;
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

}  // namespace clay::vdb
