// SPDX-License-Identifier: Apache-2.0
// Mesh ray tracing: Embree queries and renderMesh's images checked against closed forms
// (projected sphere area, depths, normals, Lambert), shadows and determinism.
#include "render/render.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstring>
#include <map>

#include "core/check.h"
#include "core/error.h"
#include "render/embree_mesh.h"

namespace clay::render {
namespace {

constexpr double kPi = 3.14159265358979323846;

// An icosphere: the icosahedron subdivided `levels` times, points on the sphere, smooth
// normals, every point of the given component.
TriangleMesh icosphere(const Vec3& centre, double radius, int levels, std::int32_t component = 0) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<Vec3> p = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                         {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  for (Vec3& q : p) q.normalize();
  std::vector<std::array<std::uint32_t, 3>> f = {
      {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      p.push_back((p[a] + p[b]).normalized());
      const auto i = std::uint32_t(p.size() - 1);
      mid.emplace(key, i);
      return i;
    };
    std::vector<std::array<std::uint32_t, 3>> next;
    for (const auto& tri : f) {
      const std::uint32_t a = midpoint(tri[0], tri[1]), b = midpoint(tri[1], tri[2]),
                          c = midpoint(tri[2], tri[0]);
      next.push_back({tri[0], a, c});
      next.push_back({tri[1], b, a});
      next.push_back({tri[2], c, b});
      next.push_back({a, b, c});
    }
    f = std::move(next);
  }
  TriangleMesh mesh;
  for (auto& tri : f) {  // counter-clockwise seen from outside
    const Vec3 n = (p[tri[1]] - p[tri[0]]).cross(p[tri[2]] - p[tri[0]]);
    if (n.dot(p[tri[0]]) < 0) std::swap(tri[1], tri[2]);
  }
  mesh.triangles = f;
  for (const Vec3& q : p) {
    mesh.points.push_back(centre + radius * q);
    mesh.normals.push_back(q);
  }
  mesh.components.assign(p.size(), component);
  return mesh;
}

void append(TriangleMesh& to, const TriangleMesh& from) {
  const auto offset = std::uint32_t(to.points.size());
  for (auto tri : from.triangles) {
    for (auto& i : tri) i += offset;
    to.triangles.push_back(tri);
  }
  to.points.insert(to.points.end(), from.points.begin(), from.points.end());
  to.normals.insert(to.normals.end(), from.normals.begin(), from.normals.end());
  to.components.insert(to.components.end(), from.components.begin(), from.components.end());
}

RenderOptions sphereView(int size, double fov = 30) {
  RenderOptions o;
  o.camera.eye = Vec3(0, 0, 5);
  o.camera.target = Vec3(0, 0, 0);
  o.camera.fovDeg = fov;
  o.camera.width = o.camera.height = size;
  return o;
}

// Pixels of the projected unit sphere seen from distance 5: a disc of angular radius
// asin(1/5) on an image plane whose half height tan(fov/2) spans size/2 pixels.
double projectedSphereArea(int size, double fov) {
  const double r = std::tan(std::asin(0.2)) / std::tan(radians(fov) / 2) * size / 2;
  return kPi * r * r;
}

std::size_t at(const RenderedImage& im, int x, int y) {
  return std::size_t(y) * std::size_t(im.width) + std::size_t(x);
}

TEST(EmbreeMesh, TriangleHitHasDistanceBarycentricsAndNormal) {
  TriangleMesh mesh;
  mesh.points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  mesh.triangles = {{0, 1, 2}};
  const EmbreeMesh scene(mesh);
  EXPECT_EQ(scene.triangleCount(), 1u);
  Ray ray;
  ray.origin = Vec3(0.25, 0.5, 3);
  ray.direction = Vec3(0, 0, -1);
  const Hit hit = scene.intersect(ray);
  ASSERT_TRUE(hit.hit());
  EXPECT_EQ(hit.primId, 0u);
  EXPECT_NEAR(hit.t, 3.0, 1e-6);
  EXPECT_NEAR(hit.u, 0.25, 1e-6);  // weight of point 1 = x
  EXPECT_NEAR(hit.v, 0.5, 1e-6);   // weight of point 2 = y
  EXPECT_NEAR((hit.geometricNormal - Vec3(0, 0, 1)).norm(), 0.0, 1e-12);
  EXPECT_TRUE(scene.occluded(ray, 10));
  EXPECT_FALSE(scene.occluded(ray, 2.5));  // the triangle is beyond tMax
  EXPECT_FALSE(scene.intersect(ray, 2.5).hit());
  ray.origin = Vec3(0.75, 0.75, 3);  // beside the hypotenuse
  EXPECT_FALSE(scene.intersect(ray).hit());
  EXPECT_FALSE(scene.occluded(ray, 10));

  const EmbreeMesh empty{TriangleMesh{}};
  EXPECT_FALSE(empty.intersect(ray).hit());
  mesh.triangles = {{0, 1, 3}};
  EXPECT_THROW(EmbreeMesh{mesh}, ModelError);
}

TEST(RenderMesh, SphereCoversItsProjectedDisc) {
  const int size = 400;
  const RenderedImage im = renderMesh(icosphere(Vec3::Zero(), 1, 5), sphereView(size));
  ASSERT_EQ(im.width, size);
  ASSERT_EQ(im.height, size);
  ASSERT_EQ(im.rgba.size(), 4u * size * size);
  int hits = 0;
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const std::size_t i = at(im, x, y);
      if (im.rgba[4 * i + 3] > 0) {
        ++hits;
        EXPECT_EQ(im.rgba[4 * i + 3], 1.0f);
        EXPECT_EQ(im.component[i], 0);
        ASSERT_GT(im.depth[i], 3.99f);
        ASSERT_LT(im.depth[i], 5.0f);
      } else {
        ASSERT_EQ(im.component[i], -1);
        ASSERT_EQ(im.rgba[4 * i], 0.0f);
        ASSERT_TRUE(std::isinf(im.depth[i]));
        ASSERT_EQ(im.normal[3 * i + 2], 0.0f);
      }
    }
  }
  EXPECT_NEAR(hits / projectedSphereArea(size, 30), 1.0, 0.02);
  // The corner is background.
  EXPECT_EQ(im.rgba[4 * at(im, 0, 0) + 3], 0.0f);
  EXPECT_EQ(im.component[at(im, 0, 0)], -1);
}

TEST(RenderMesh, CentrePixelHasDepthFourAndFacingNormal) {
  // Odd size: the centre pixel's centre is on the view axis.
  TriangleMesh mesh = icosphere(Vec3::Zero(), 1, 5);
  const RenderedImage smooth = renderMesh(mesh, sphereView(201));
  const std::size_t c = at(smooth, 100, 100);
  EXPECT_NEAR(smooth.depth[c], 4.0, 1e-3);
  EXPECT_NEAR(smooth.normal[3 * c + 0], 0.0, 1e-2);
  EXPECT_NEAR(smooth.normal[3 * c + 1], 0.0, 1e-2);
  EXPECT_NEAR(smooth.normal[3 * c + 2], 1.0, 1e-3);
  // Without vertex normals the (flat) geometric normal still faces the camera.
  mesh.normals.clear();
  const RenderedImage flat = renderMesh(mesh, sphereView(201));
  EXPECT_NEAR(flat.normal[3 * c + 2], 1.0, 2e-3);
  // A point off-centre: the normal is the sphere's (the hit point on the unit sphere).
  const std::size_t q = at(smooth, 150, 60);
  const Ray ray = sphereView(201).camera.primaryRay(150.5, 60.5);
  const Vec3 p = ray.origin + double(smooth.depth[q]) * ray.direction;
  const Vec3 n(smooth.normal[3 * q], smooth.normal[3 * q + 1], smooth.normal[3 * q + 2]);
  EXPECT_NEAR((n - p.normalized()).norm(), 0.0, 1e-2);
  EXPECT_NEAR(p.norm(), 1.0, 1e-3);
}

TEST(RenderMesh, LambertAndColourAtTheCentre) {
  TriangleMesh mesh = icosphere(Vec3::Zero(), 1, 4);
  RenderOptions o = sphereView(101);
  o.lights = {{Vec3(0, 0, 2), Vec3(1, 1, 1)}};
  o.ambient = Vec3::Zero();
  o.specular = 0;
  const std::size_t c = 50 * 101 + 50;
  RenderedImage im = renderMesh(mesh, o);
  EXPECT_NEAR(im.rgba[4 * c], 0.7, 1e-3);  // default grey * N.L, N.L ~ 1
  // Half the light angle: N.L = cos(60 degrees).
  o.lights = {{Vec3(0, std::sin(radians(60)), std::cos(radians(60))), Vec3(1, 1, 1)}};
  mesh.colours.assign(mesh.points.size(), Vec3(0.2, 0.4, 0.8));
  im = renderMesh(mesh, o);
  EXPECT_NEAR(im.rgba[4 * c + 0], 0.2 * 0.5, 2e-3);
  EXPECT_NEAR(im.rgba[4 * c + 1], 0.4 * 0.5, 2e-3);
  EXPECT_NEAR(im.rgba[4 * c + 2], 0.8 * 0.5, 2e-3);
  // Specular adds a white highlight where the half vector meets the normal.
  o.lights = {{Vec3(0, 0, 1), Vec3(1, 1, 1)}};
  o.specular = 0.3;
  im = renderMesh(mesh, o);
  EXPECT_NEAR(im.rgba[4 * c + 0], 0.2 + 0.3, 2e-3);
}

// A square facing the camera, split along its diagonal (0, 2): corners 0 and 3 on the left
// red, 1 and 2 on the right blue, with the given winning components.
TriangleMesh twoColourSquare(std::int32_t left, std::int32_t right) {
  TriangleMesh mesh;
  mesh.points = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  mesh.normals.assign(4, Vec3(0, 0, 1));
  mesh.colours = {{1, 0, 0}, {0, 0, 1}, {0, 0, 1}, {1, 0, 0}};
  mesh.components = {left, right, right, left};
  return mesh;
}

// Across a change of winner (a contact) a triangle takes its nearest corner's colour, so no
// pixel mixes red and blue; within one winner (blendable colours) colours interpolate.
TEST(RenderMesh, ColoursChangeCrisplyWhereTheCornersHaveDifferentWinners) {
  RenderOptions o = sphereView(101, 40);
  o.lights = {{Vec3(0, 0, 1), Vec3(1, 1, 1)}};
  o.ambient = Vec3::Zero();
  o.specular = 0;
  o.shadows = false;
  int red = 0, blue = 0, mixed = 0;
  const RenderedImage crisp = renderMesh(twoColourSquare(0, 1), o);
  for (int i = 0; i < crisp.width * crisp.height; ++i) {
    const float* p = crisp.rgba.data() + 4 * i;
    if (p[3] == 0) continue;
    red += p[0] > 0.5f && p[2] == 0;
    blue += p[2] > 0.5f && p[0] == 0;
    mixed += p[0] > 0 && p[2] > 0;
  }
  EXPECT_GT(red, 1000);
  EXPECT_GT(blue, 1000);
  EXPECT_EQ(mixed, 0);
  // The centre pixel is (0, 0) of the square, weights about a half on corners 0 and 2 of
  // either triangle: interpolated it is half red, half blue.
  const RenderedImage blended = renderMesh(twoColourSquare(0, 0), o);
  const std::size_t c = at(blended, 50, 50);
  EXPECT_NEAR(blended.rgba[4 * c + 0], 0.5, 0.05);
  EXPECT_NEAR(blended.rgba[4 * c + 2], 0.5, 0.05);
}

TEST(RenderMesh, SmallSphereShadowsTheBigOne) {
  TriangleMesh mesh = icosphere(Vec3::Zero(), 1, 4, 0);
  append(mesh, icosphere(Vec3(0, 2.2, 0), 0.4, 3, 1));
  RenderOptions o = sphereView(200, 45);
  o.camera.eye = Vec3(0, 3, 6);                 // from above, to see the top of the big sphere
  o.lights = {{Vec3(0, 1, 0), Vec3(1, 1, 1)}};  // straight above
  o.ambient = Vec3(0.1, 0.1, 0.1);
  o.specular = 0;
  const RenderedImage lit = [&] {
    RenderOptions noShadow = o;
    noShadow.shadows = false;
    return renderMesh(mesh, noShadow);
  }();
  RenderStats stats;
  const RenderedImage shadowed = renderMesh(mesh, o, &stats);
  int darkened = 0, bigLit = 0;
  for (std::size_t i = 0; i < shadowed.component.size(); ++i) {
    ASSERT_EQ(shadowed.component[i], lit.component[i]);
    if (lit.component[i] != 0 || lit.rgba[4 * i] <= 0.1f * 0.7f + 1e-4f) continue;
    ++bigLit;
    if (shadowed.rgba[4 * i] < lit.rgba[4 * i] - 0.05f) {
      ++darkened;
      // In the shadow only the ambient term is left.
      EXPECT_NEAR(shadowed.rgba[4 * i], 0.1 * 0.7, 1e-5);
    }
  }
  // The shadow of a 0.4 sphere on the top of a unit sphere: a sizeable cap (the points
  // with x^2 + z^2 < 0.16), not all of the lit half.
  EXPECT_GT(darkened, 100);
  EXPECT_LT(darkened, bigLit / 2);
  // A point of the big sphere under the small one is in its shadow.
  const auto top = o.camera.project(Vec3(0, 0.95, 0.31));
  ASSERT_TRUE(top.has_value());
  const std::size_t t = at(shadowed, int(top->x()), int(top->y()));
  ASSERT_EQ(shadowed.component[t], 0);
  EXPECT_NEAR(shadowed.rgba[4 * t], 0.07, 1e-5);
  EXPECT_GT(lit.rgba[4 * t], 0.6f);

  EXPECT_EQ(stats.primaryRays, 200u * 200u);
  EXPECT_GT(stats.shadowRays, 0u);
  EXPECT_EQ(stats.rays(), stats.primaryRays + stats.shadowRays);
}

TEST(RenderMesh, SupersamplingGivesCoverageAtSilhouettes) {
  const int size = 120;
  RenderOptions o = sphereView(size);
  o.spp = 16;
  RenderStats stats;
  const RenderedImage im = renderMesh(icosphere(Vec3::Zero(), 1, 4), o, &stats);
  double coverage = 0;
  int partial = 0;
  for (std::size_t i = 0; i < im.depth.size(); ++i) {
    const float a = im.rgba[4 * i + 3];
    coverage += double(a);
    if (a > 0 && a < 1) {
      ++partial;
      EXPECT_LE(im.rgba[4 * i], a * 2.0f);  // premultiplied: colour scales with coverage
    }
    EXPECT_EQ(a > 0, std::isfinite(im.depth[i]));
    EXPECT_EQ(a > 0, im.component[i] == 0);
  }
  EXPECT_GT(partial, 100);
  EXPECT_NEAR(coverage / projectedSphereArea(size, 30), 1.0, 0.01);
  EXPECT_EQ(stats.primaryRays, 16u * size * size);
}

bool bitwiseEqual(const RenderedImage& a, const RenderedImage& b) {
  auto same = [](const auto& x, const auto& y) {
    return x.size() == y.size() && std::memcmp(x.data(), y.data(), x.size() * sizeof(x[0])) == 0;
  };
  return same(a.rgba, b.rgba) && same(a.depth, b.depth) && same(a.normal, b.normal) &&
         same(a.component, b.component);
}

TEST(RenderMesh, DeterministicAcrossRunsAndThreadCounts) {
  TriangleMesh mesh = icosphere(Vec3::Zero(), 1, 4, 0);
  append(mesh, icosphere(Vec3(0.9, 0.9, 0.5), 0.5, 3, 1));
  RenderOptions o = sphereView(96);
  o.spp = 5;
  const RenderedImage first = renderMesh(mesh, o);
  EXPECT_TRUE(bitwiseEqual(first, renderMesh(mesh, o)));
  RenderedImage one, two;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = renderMesh(mesh, o);
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    two = renderMesh(mesh, o);
  }
  EXPECT_TRUE(bitwiseEqual(first, one));
  EXPECT_TRUE(bitwiseEqual(one, two));
  // And the jitter matters: another spp gives another image.
  o.spp = 4;
  EXPECT_FALSE(bitwiseEqual(first, renderMesh(mesh, o)));
}

TEST(RenderMesh, BackFacesShadeTowardsTheCamera) {
  TriangleMesh mesh;  // one triangle facing away from the camera (clockwise from +z)
  mesh.points = {Vec3(-1, -1, 0), Vec3(0, 1, 0), Vec3(1, -1, 0)};
  mesh.triangles = {{0, 1, 2}};
  const RenderedImage im = renderMesh(mesh, sphereView(51));
  const std::size_t c = 25 * 51 + 25;
  EXPECT_EQ(im.rgba[4 * c + 3], 1.0f);
  EXPECT_NEAR(im.normal[3 * c + 2], 1.0, 1e-9);
  EXPECT_NEAR(im.depth[c], 5.0, 1e-5);
  EXPECT_EQ(im.component[c], -1);  // no components in the mesh
}

TEST(RenderMesh, InvalidInputsAreRejected) {
  TriangleMesh mesh = icosphere(Vec3::Zero(), 1, 1);
  RenderOptions o = sphereView(10);
  o.spp = 0;
  EXPECT_THROW(renderMesh(mesh, o), ModelError);
  o = sphereView(10);
  mesh.colours.assign(3, Vec3(1, 0, 0));
  EXPECT_THROW(renderMesh(mesh, o), InternalError);
  mesh.colours.clear();
  o.camera.width = 1 << 14;
  o.camera.height = 1 << 14;
  EXPECT_THROW(renderMesh(mesh, o), RefusedError);
  o = sphereView(10);
  o.lights = {{Vec3::Zero(), Vec3(1, 1, 1)}};
  EXPECT_THROW(renderMesh(mesh, o), ModelError);
}

}  // namespace
}  // namespace clay::render
