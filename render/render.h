// SPDX-License-Identifier: Apache-2.0
// Ray-traced images of a TriangleMesh (the `mesh` method of `clay render`): Lambert +
// Blinn-Phong shading under directional lights with shadow rays, per-vertex colours and
// normals, and per-pixel AOVs (depth, normal, component) for compositing. Embree finds
// the hits (render/embree_mesh.h); images are written by render/image_plugin.h.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/math.h"
#include "core/triangle_mesh.h"
#include "render/camera.h"
#include "render/exact_work.h"

namespace clay::render {

class EmbreeMesh;

/// A directional light (at infinity).
struct Light {
  Vec3 direction;  ///< Towards the light (world); need not be unit length, must be non-zero.
  Vec3 colour;     ///< Linear RGB intensity.
};

/// The default rig: a key light from the upper left front (front = +z, where the default
/// framing looks from) and a dimmer fill from the lower right.
std::vector<Light> defaultLights();

struct RenderOptions {
  Camera camera;
  std::vector<Light> lights = defaultLights();
  Vec3 ambient{0.15, 0.15, 0.15};     ///< Linear RGB, multiplied by the surface colour.
  Vec3 background{0.05, 0.05, 0.05};  ///< Linear RGB, for writers that flatten alpha.
  int spp = 1;                        ///< Samples per pixel, >= 1; 1 samples the pixel centre.
  bool shadows = true;                ///< Cast shadow rays towards every light.
  double specular = 0.3;              ///< Blinn-Phong weight (white highlights), >= 0.
  double shininess = 32;              ///< Blinn-Phong exponent, > 0.
  /// A floor to draw (seen from above only), lit and shadowed like the surface, which it
  /// shadows in turn from lights below its horizon. Normal of unit length.
  std::optional<FloorPlane> floor;
  Vec3 floorColour{0.6, 0.6, 0.6};  ///< Linear RGB.
};

/// Pixel arrays are row-major with row 0 at the top of the image.
struct RenderedImage {
  int width = 0, height = 0;
  /// 4 floats per pixel: linear RGB premultiplied by alpha, alpha = the fraction of the
  /// pixel's samples that hit the mesh (1 inside, 0 on the background, in between at
  /// silhouettes when spp > 1). Background pixels are (0, 0, 0, 0).
  std::vector<float> rgba;
  /// Per pixel: distance from the eye to the nearest hit among the pixel's samples (world
  /// units), +inf on the background. normal and component come from that same sample.
  std::vector<float> depth;
  /// 3 floats per pixel: the world-space unit shading normal facing the camera, 0 0 0 on
  /// the background.
  std::vector<float> normal;
  /// Per pixel: the component of the hit triangle's vertex with the largest barycentric
  /// weight, -1 on the background or when the mesh has no components.
  std::vector<std::int32_t> component;
  /// RenderOptions::background, for writers without alpha (JPEG).
  std::array<float, 3> background{0, 0, 0};
};

/// Counters of one render, for the rays/second benchmark.
struct RenderStats {
  std::uint64_t primaryRays = 0;
  std::uint64_t shadowRays = 0;
  double buildSeconds = 0;  ///< Building the Embree scene (0 for a prebuilt one).
  double traceSeconds = 0;  ///< Tracing and shading.
  ExactWork exact;          ///< The exact method's work (renderExact; zero for meshes).

  std::uint64_t rays() const { return primaryRays + shadowRays; }
  double raysPerSecond() const { return traceSeconds > 0 ? double(rays()) / traceSeconds : 0; }
};

/// The largest image renderMesh accepts (width * height pixels): 64 Mpixel, 2.4 GB of
/// pixel arrays at 36 bytes per pixel.
inline constexpr long long kMaxRenderPixels = 1LL << 26;

/// Checks what every renderer needs of `options`: a valid camera, an image of at most
/// kMaxRenderPixels (RefusedError), spp >= 1, specular >= 0, shininess > 0, finite non-zero
/// lights (ModelError).
void validateRenderOptions(const RenderOptions& options);

/// Renders `mesh` as seen by options.camera. Attributes (normals, colours, components)
/// are used when present (one per point); a mesh without colours is light grey (0.7),
/// without normals flat shaded. Triangles are lit on both sides (the side facing the camera).
/// Multithreaded (TBB); the result is bitwise identical for any thread count. Throws
/// ModelError for an invalid camera, options or mesh (attribute counts, indices),
/// RefusedError for an image above kMaxRenderPixels. `stats`, when given, is overwritten.
RenderedImage renderMesh(const TriangleMesh& mesh, const RenderOptions& options,
                         RenderStats* stats = nullptr);

/// The same with a scene built beforehand from the same `mesh` (e.g. to render several
/// views of one mesh); `scene` must have been built from `mesh`.
RenderedImage renderMesh(const EmbreeMesh& scene, const TriangleMesh& mesh,
                         const RenderOptions& options, RenderStats* stats = nullptr);

}  // namespace clay::render
