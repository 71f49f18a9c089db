// SPDX-License-Identifier: Apache-2.0
#include "render/render.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "core/check.h"
#include "core/error.h"
#include "core/stopwatch.h"
#include "render/embree_mesh.h"
#include "render/pixel_loop.h"

namespace clay::render {

namespace {

constexpr double kDefaultGrey = 0.7;
class Shader {
 public:
  Shader(const EmbreeMesh& scene, const TriangleMesh& mesh, const RenderOptions& options)
      : scene_(scene), mesh_(mesh), options_(options) {
    lightDirs_ = lightDirections(options);
    Aabb box;
    for (const Vec3& p : mesh.points) box.extend(p);
    // Shadow rays start this far off the surface: above the float rounding of hit points
    // (relative 1e-7 of the coordinates), far below any feature of the model.
    shadowOffset_ = 1e-4 * sceneExtent(box);
  }

  // The colour at barycentric weights w of triangle tri, whose corner `nearest` is nearest.
  // A triangle whose corners have different winners straddles a contact (or a seam between
  // blendable components, whose corners' colours are already nearly equal): interpolating
  // would mix two objects' colours, so it takes its nearest corner's, as the exact method
  // changes colour crisply at the contact surface.
  Vec3 surfaceColour(const std::array<std::uint32_t, 3>& tri, const double w[3],
                     int nearest) const {
    if (mesh_.colours.empty()) return Vec3::Constant(kDefaultGrey);
    const auto& c = mesh_.components;
    const bool seam = !c.empty() && (c[tri[0]] != c[tri[1]] || c[tri[1]] != c[tri[2]]);
    if (seam) return mesh_.colours[tri[size_t(nearest)]];
    return w[0] * mesh_.colours[tri[0]] + w[1] * mesh_.colours[tri[1]] +
           w[2] * mesh_.colours[tri[2]];
  }

  // Shading of a hit of `ray`; counts the shadow rays it casts.
  Shaded shade(const Ray& ray, const Hit& hit, std::uint64_t& shadowRays) const {
    const auto& tri = mesh_.triangles[hit.primId];
    const double w[3] = {1 - hit.u - hit.v, hit.u, hit.v};
    const Vec3 p = ray.origin + hit.t * ray.direction;
    const Vec3 view = -ray.direction.normalized();

    // Both sides are lit: face the geometric normal, and with it the shading one, to the
    // camera, so open meshes and back faces shade like front faces.
    Vec3 ng = hit.geometricNormal;
    double side = ng.dot(view) < 0 ? -1 : 1;
    ng *= side;
    Vec3 n = ng;
    if (!mesh_.normals.empty()) {
      const Vec3 s = w[0] * mesh_.normals[tri[0]] + w[1] * mesh_.normals[tri[1]] +
                     w[2] * mesh_.normals[tri[2]];
      if (s.squaredNorm() > 0) n = side * s.normalized();
    }
    // The corner nearest the hit (largest barycentric weight).
    int nearest = 0;
    for (int k = 1; k < 3; ++k) {
      if (w[k] > w[nearest]) nearest = k;
    }
    const Vec3 base = surfaceColour(tri, w, nearest);

    const Vec3 colour = lightPoint(options_, lightDirs_, n, view, base, [&](const Vec3& l) {
      if (floorBlocks(options_, l)) return true;
      Ray shadow;
      shadow.origin = p + shadowOffset_ * ng;
      shadow.direction = l;
      ++shadowRays;
      return scene_.occluded(shadow, std::numeric_limits<double>::infinity());
    });

    const std::int32_t component =
        mesh_.components.empty() ? -1 : mesh_.components[tri[size_t(nearest)]];
    return {colour, n, component};
  }

  const std::vector<Vec3>& lightDirs() const { return lightDirs_; }
  double shadowOffset() const { return shadowOffset_; }

 private:
  const EmbreeMesh& scene_;
  const TriangleMesh& mesh_;
  const RenderOptions& options_;
  std::vector<Vec3> lightDirs_;
  double shadowOffset_ = 0;
};

void validate(const TriangleMesh& mesh, const RenderOptions& options) {
  validateRenderOptions(options);
  const std::size_t n = mesh.points.size();
  auto checkCount = [n](std::size_t count, const char* what) {
    CLAY_CHECK_MSG(count == 0 || count == n,
                   std::to_string(count) + " " + what + " for " + std::to_string(n) + " points");
  };
  checkCount(mesh.normals.size(), "normals");
  checkCount(mesh.colours.size(), "colours");
  checkCount(mesh.components.size(), "components");
}

}  // namespace

std::vector<Light> defaultLights() {
  return {{Vec3(-1, 1, 1), Vec3(0.85, 0.85, 0.85)}, {Vec3(1, -0.3, 0.6), Vec3(0.25, 0.27, 0.3)}};
}

void validateRenderOptions(const RenderOptions& options) {
  options.camera.validate();
  const long long pixels = static_cast<long long>(options.camera.width) * options.camera.height;
  if (pixels > kMaxRenderPixels) {
    throw RefusedError("render: " + std::to_string(options.camera.width) + "x" +
                       std::to_string(options.camera.height) + " exceeds the limit of " +
                       std::to_string(kMaxRenderPixels) + " pixels; render a smaller image");
  }
  if (options.spp < 1) throw ModelError("render: samples per pixel must be at least 1");
  if (!(options.specular >= 0) || !(options.shininess > 0)) {
    throw ModelError("render: specular must be >= 0 and shininess > 0");
  }
  if (options.floor && (!isFinite(options.floor->normal) || !std::isfinite(options.floor->offset) ||
                        std::abs(options.floor->normal.norm() - 1) > 1e-9)) {
    throw ModelError("render: the floor needs a finite unit normal and a finite offset");
  }
  for (const Light& light : options.lights) {
    if (!isFinite(light.direction) || light.direction.squaredNorm() == 0 ||
        !isFinite(light.colour)) {
      throw ModelError("render: a light has a zero or non-finite direction or colour");
    }
  }
}

RenderedImage renderMesh(const TriangleMesh& mesh, const RenderOptions& options,
                         RenderStats* stats) {
  validate(mesh, options);  // before the (possibly long) scene build
  const auto start = std::chrono::steady_clock::now();
  const EmbreeMesh scene(mesh);
  const double build = secondsSince(start);
  RenderedImage image = renderMesh(scene, mesh, options, stats);
  if (stats) stats->buildSeconds = build;
  return image;
}

RenderedImage renderMesh(const EmbreeMesh& scene, const TriangleMesh& mesh,
                         const RenderOptions& options, RenderStats* stats) {
  validate(mesh, options);
  CLAY_CHECK_MSG(scene.triangleCount() == mesh.triangles.size(),
                 "the ray tracing scene was built from this mesh");
  const auto start = std::chrono::steady_clock::now();
  const Shader shader(scene, mesh, options);
  return renderPixels(
      options,
      [&](const Ray& ray, std::uint64_t& shadowRays) -> std::optional<PixelSample> {
        const Hit hit = scene.intersect(ray);
        const double tHit = hit.hit() ? hit.t : std::numeric_limits<double>::infinity();
        auto occluded = [&](const Ray& r) {
          return scene.occluded(r, std::numeric_limits<double>::infinity());
        };
        if (auto floor = floorSample(options, shader.lightDirs(), ray, tHit, shader.shadowOffset(),
                                     occluded, shadowRays)) {
          return floor;
        }
        if (!hit.hit()) return std::nullopt;
        const Shaded shaded = shader.shade(ray, hit, shadowRays);
        return PixelSample{hit.t, shaded.colour, shaded.normal, shaded.component};
      },
      stats, start);
}

}  // namespace clay::render
