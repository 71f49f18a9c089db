// SPDX-License-Identifier: Apache-2.0
// The exact method: rays against the ABC isosurface itself (render/exact_surface.h) checked
// against closed forms (a lone sphere's and capsule's iso radius, the projected disc), the
// field value at every hit, the mesh method's silhouettes, and determinism.
#include "render/exact_render.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/field.h"
#include "tests/core/test_support.h"
#include "tests/vdb/vdb_test_support.h"
#include "vdb/frame_sampler.h"
#include "vdb/mesh.h"

namespace clay::render {
namespace {

constexpr double kPi = 3.14159265358979323846;

Ray rayFrom(const Vec3& origin, const Vec3& towards) {
  Ray r;
  r.origin = origin;
  r.direction = (towards - origin).normalized();
  return r;
}

class LoneSphere : public ::testing::Test {
 protected:
  static constexpr double kR = 2.0, kS = 1.0, kIso = 0.5;
  const Vec3 centre{0.3, -0.2, 0.1};
  const Scene scene =
      test::assembleScene({{Primitive::point(centre, {PotentialKind::Pov, kR, kS})}}, {}, kIso);
  const double rIso = kR * std::sqrt(1 - std::sqrt(kIso / kS));
};

TEST_F(LoneSphere, CentralRayHitsAtTheIsoRadiusWithTheExactNormal) {
  const ExactSurface surface(scene);
  const Vec3 eye = centre + Vec3(1, 2, 7);
  const SurfaceHit hit = surface.intersect(rayFrom(eye, centre));
  ASSERT_TRUE(hit.hit);
  EXPECT_NEAR(hit.t, (eye - centre).norm() - rIso, 1e-9);
  EXPECT_NEAR((hit.normal - (eye - centre).normalized()).norm(), 0, 1e-9);
  EXPECT_EQ(hit.component, 0);
  const Colour& k = scene.components[0].colour;
  EXPECT_NEAR((hit.colour - Vec3(k.r, k.g, k.b)).norm(), 0, 1e-12);
}

TEST_F(LoneSphere, OffCentreRaysMatchTheRaySphereIntersection) {
  const ExactSurface surface(scene);
  const Vec3 eye(0, 0, 9);
  int hits = 0;
  for (int i = 0; i < 200; ++i) {
    const Vec3 aim = centre + Vec3(-2.5 + 0.025 * i, 1.7 - 0.017 * i, 0);
    const Ray ray = rayFrom(eye, aim);
    const Vec3 e = ray.origin - centre;
    const double b = e.dot(ray.direction), disc = b * b - (e.squaredNorm() - rIso * rIso);
    const SurfaceHit hit = surface.intersect(ray);
    if (disc < 1e-9) {
      if (disc < -1e-9) {
        EXPECT_FALSE(hit.hit) << i;
      }
      continue;
    }
    ASSERT_TRUE(hit.hit) << i;
    ++hits;
    EXPECT_NEAR(hit.t, -b - std::sqrt(disc), 1e-9) << i;
  }
  EXPECT_GT(hits, 50);
}

TEST_F(LoneSphere, HitDiscHasTheProjectedArea) {
  RenderOptions options;
  options.camera.eye = centre + Vec3(0, 0, 8);
  options.camera.target = centre;
  options.camera.width = options.camera.height = 200;
  const RenderedImage image = renderExact(scene, options);
  int covered = 0;
  for (int i = 0; i < 200 * 200; ++i) covered += image.rgba[size_t(4 * i + 3)] > 0;
  // Silhouette cone of half angle asin(r / D) on an image plane at focal f pixels.
  const double f = 100 / std::tan(options.camera.fovDeg * kPi / 360);
  const double a = std::asin(rIso / 8.0);
  const double expected = kPi * std::pow(f * std::tan(a), 2);
  EXPECT_NEAR(covered, expected, 0.01 * expected);
}

// `clay render --floor`: a sphere above the floor y = h under one light from straight
// above. Floor pixels lie on the plane (depth = the ray's distance to it), have no
// component and are lit fully except in the sphere's shadow, the disc of radius r_iso
// under its centre, where only the ambient light is left.
TEST_F(LoneSphere, TheFloorIsDrawnWhereRaysMeetItAndTheSphereShadowsIt) {
  const double h = centre.y() - rIso - 0.5;
  RenderOptions options;
  options.camera.eye = centre + Vec3(0, 6, 9);
  options.camera.target = centre + Vec3(0, -2, 0);
  options.camera.width = 96;
  options.camera.height = 72;
  options.lights = {{Vec3(0, 1, 0), Vec3::Ones()}};
  options.specular = 0;
  options.floor = FloorPlane{Vec3::UnitY(), h};
  const RenderedImage image = renderExact(scene, options);
  const CameraBasis frame = options.camera.basis();
  int shadowed = 0, lit = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::size_t i = std::size_t(y) * std::size_t(image.width) + std::size_t(x);
      const Ray ray = options.camera.primaryRay(frame, x + 0.5, y + 0.5);
      if (image.component[i] >= 0 || image.rgba[4 * i + 3] == 0) continue;
      ASSERT_LT(ray.direction.y(), 0);
      const double t = (h - ray.origin.y()) / ray.direction.y();
      ASSERT_NEAR(image.depth[i], t, 1e-4 * t);
      const Vec3 p = ray.origin + t * ray.direction;
      const double fromAxis = std::hypot(p.x() - centre.x(), p.z() - centre.z());
      const double want = options.floorColour.x() * (fromAxis < rIso ? 0.15 : 1.15);
      if (std::abs(fromAxis - rIso) < 0.05) continue;  // the shadow's edge
      ASSERT_NEAR(image.rgba[4 * i], want, 1e-6) << x << "," << y;
      (fromAxis < rIso ? shadowed : lit) += 1;
    }
  }
  EXPECT_GT(shadowed, 50);
  EXPECT_GT(lit, 500);
  // Without the floor those pixels are background.
  options.floor.reset();
  const RenderedImage bare = renderExact(scene, options);
  int background = 0;
  for (std::size_t i = 0; i < bare.component.size(); ++i) background += bare.rgba[4 * i + 3] == 0;
  EXPECT_GE(background, shadowed + lit);
}

// A light below the floor's horizon is behind the floor: with the floor, the sphere's
// underside gets only the ambient light; without it, that light reaches it.
TEST_F(LoneSphere, TheFloorHidesLightsBelowItsHorizon) {
  RenderOptions options;
  options.camera = framing(scene.influenceBounds(), 128, 96, 40);
  options.lights = {{Vec3(0, -1, 0.2), Vec3::Ones()}};
  options.specular = 0;
  const RenderedImage open = renderExact(scene, options);
  options.floor = FloorPlane{Vec3::UnitY(), centre.y() - 10};
  const RenderedImage floored = renderExact(scene, options);
  const double ambient = 0.15 * scene.components[0].colour.r;
  int litBelow = 0;
  for (std::size_t i = 0; i < open.component.size(); ++i) {
    if (open.component[i] != 0 || open.rgba[4 * i + 3] < 1) continue;
    ASSERT_EQ(floored.component[i], 0);
    ASSERT_NEAR(floored.rgba[4 * i], ambient, 1e-6);
    litBelow += double(open.rgba[4 * i]) > ambient + 0.05;
  }
  EXPECT_GT(litBelow, 100);
}

TEST(ExactSurface, CapsuleHitsAtTheIsoRadiusFromItsAxis) {
  const Potential pov(PotentialKind::Pov, 1.5, 1.0);
  const Scene scene =
      test::assembleScene({{Primitive::segment(Vec3(-2, 0, 0), Vec3(2, 0, 0), pov)}});
  const ExactSurface surface(scene);
  const double rIso = *pov.isoRadius(0.5);
  for (double x : {-1.9, -0.4, 0.0, 1.3}) {
    const SurfaceHit hit = surface.intersect(rayFrom(Vec3(x + 0.5, 3, 6), Vec3(x, 0, 0)));
    ASSERT_TRUE(hit.hit) << x;
    EXPECT_NEAR(std::hypot(hit.point.y(), hit.point.z()), rIso, 1e-9) << x;
  }
  // Past the end the cap is a sphere around the end point.
  const SurfaceHit cap = surface.intersect(rayFrom(Vec3(9, 0.2, 0.1), Vec3(0, 0.2, 0.1)));
  ASSERT_TRUE(cap.hit);
  EXPECT_NEAR((cap.point - Vec3(2, 0, 0)).norm(), rIso, 1e-9);
}

TEST(ExactSurface, BlendedPairHitsLieOnTheIsosurface) {
  const Potential pov(PotentialKind::Pov, 2.0, 1.0);
  const Scene scene = test::assembleScene(
      {{Primitive::point(Vec3(-1, 0, 0), pov)}, {Primitive::point(Vec3(1, 0.3, 0), pov)}},
      {{0, 1}});
  const ExactSurface surface(scene);
  const SceneField& field = surface.field();
  int hits = 0;
  for (int i = 0; i < 40; ++i) {
    for (int j = 0; j < 40; ++j) {
      const Ray ray = rayFrom(Vec3(0.5, 1, 8), Vec3(-3 + 0.15 * i, -2.5 + 0.13 * j, 0));
      const SurfaceHit hit = surface.intersect(ray);
      if (!hit.hit) continue;
      ++hits;
      ASSERT_NEAR(field.value(hit.point), 0.5, 1e-9) << i << " " << j;
      ASSERT_LT(field.value(hit.point - 1e-6 * ray.direction), 0.5) << i << " " << j;
    }
  }
  EXPECT_GT(hits, 300);
}

TEST(ExactSurface, WyvillAndBlinnSpheresHitAtTheirNumericIsoRadius) {
  for (const PotentialKind kind :
       {PotentialKind::Wyvill, PotentialKind::Blinn, PotentialKind::Nishimura}) {
    const Potential potential(kind, 2.0, 1.0);
    const Scene scene = test::assembleScene({{Primitive::point(Vec3(0, 0, 0), potential)}});
    const ExactSurface surface(scene);
    const double rIso = *potential.isoRadiusNumeric(0.5);
    const SurfaceHit hit = surface.intersect(rayFrom(Vec3(0.5, 0.5, 7), Vec3(0, 0, 0)));
    ASSERT_TRUE(hit.hit) << potentialName(kind);
    EXPECT_NEAR(hit.point.norm(), rIso, 1e-6) << potentialName(kind);
  }
}

TEST(ExactSurface, CollisionHitsLieOnTheSurfaceAndSplitAtTheContactPlane) {
  const Scene scene = test::loadExample("collision-two.model");
  const ExactSurface surface(scene);
  const SceneField& field = surface.field();
  int hits = 0;
  for (int i = 0; i < 60; ++i) {
    for (int j = 0; j < 40; ++j) {
      const Ray ray = rayFrom(Vec3(1, 2, 10), Vec3(-4.5 + 0.15 * i, -3 + 0.15 * j, 0));
      const SurfaceHit hit = surface.intersect(ray);
      if (!hit.hit) continue;
      ++hits;
      ASSERT_LT(std::abs(field.value(hit.point) - scene.iso), 1e-7) << i << " " << j;
    }
  }
  EXPECT_GT(hits, 1000);
  // Seen from the front, the crease where the balls meet is the contact plane x = 0: on
  // either side the hit belongs to that side's ball, on its undeformed sphere.
  const double rIso = 4 * std::sqrt(1 - std::sqrt(0.5));
  for (double y : {-1.0, 0.0, 0.8}) {
    for (double x : {-1e-3, 1e-3}) {
      const SurfaceHit hit = surface.intersect(rayFrom(Vec3(x, y, 10), Vec3(x, y, 0)));
      ASSERT_TRUE(hit.hit);
      const double cx = x < 0 ? -1.5 : 1.5;
      EXPECT_EQ(hit.component, x < 0 ? 0 : 1);
      EXPECT_NEAR(hit.point.z(), std::sqrt(rIso * rIso - (x - cx) * (x - cx) - y * y), 1e-9);
    }
  }
}

// A render of Fig 3.11's red (1, 0, 0) and blue (0, 0, 1) balls in contact: both colours
// cover much of the picture and no pixel mixes them. Lights are white, so a pixel's green
// is its specular part alone; a mixed colour shows both red and blue above it. The fill
// light is not pure white, so a red surface's specular has a little more blue than green
// (b - g about a tenth of g): each channel's excess is judged against the other.
void expectRedAndBlueNeverMix(const RenderedImage& image) {
  int red = 0, blue = 0, mixed = 0;
  for (int i = 0; i < image.width * image.height; ++i) {
    const float* p = image.rgba.data() + 4 * i;
    if (p[3] == 0) continue;
    const float r = p[0] - p[1], b = p[2] - p[1];
    red += r > 1e-3f && b < 0.05f * r;
    blue += b > 1e-3f && r < 0.05f * b;
    mixed += std::min(r, b) > 1e-4f && std::min(r, b) >= 0.05f * std::max(r, b);
  }
  EXPECT_GT(red, 1000);
  EXPECT_GT(blue, 1000);
  EXPECT_EQ(mixed, 0);
}

RenderOptions contactView(const Scene& scene) {
  RenderOptions options;
  options.camera = framing(scene.influenceBounds(), 320, 240, 40);
  options.shadows = false;
  return options;
}

// Colours blend only within the winner's blending group (issue 17): across the contact of
// two unblendable objects, red and blue, no pixel mixes the two. Right at the contact plane
// each side is its own object's colour.
TEST(ExactRender, NoPixelMixesTheColoursOfTwoCollidingObjects) {
  const Scene scene = test::loadExample("collision-two.model");
  const ExactSurface surface(scene);
  for (const double x : {-1e-3, 1e-3}) {
    const SurfaceHit hit = surface.intersect(rayFrom(Vec3(x, 0.5, 10), Vec3(x, 0.5, 0)));
    ASSERT_TRUE(hit.hit);
    EXPECT_EQ(hit.colour, x < 0 ? Vec3(1, 0, 0) : Vec3(0, 0, 1)) << x;
  }
  expectRedAndBlueNeverMix(renderExact(surface, contactView(scene)));
}

// The mesh method too: the triangles that straddle the contact seam (their corners won by
// different components) take their nearest corner's colour instead of mixing the two.
TEST(MeshRender, NoPixelMixesTheColoursOfTwoCollidingObjects) {
  const Scene scene = test::loadExample("collision-two.model");
  const SceneField field(scene);
  vdb::FrameSampler sampler{vdb::SamplerOptions(0.1)};
  sampler.sampleFull(scene);
  TriangleMesh mesh = vdb::meshFromDensity(*sampler.frame().field, scene.iso, 0.0);
  vdb::addFieldAttributes(mesh, field, scene);
  expectRedAndBlueNeverMix(renderMesh(mesh, contactView(scene)));
}

// Hit/miss agreement of the exact method with the mesh method at a fine voxel.
double silhouetteAgreement(const Scene& scene, double voxelsAcross) {
  const Aabb box = scene.influenceBounds();
  RenderOptions options;
  options.camera = framing(box, 160, 120, 40);
  options.shadows = false;
  const double voxel = (box.max - box.min).maxCoeff() / voxelsAcross;
  vdb::FrameSampler sampler{vdb::SamplerOptions(voxel)};
  sampler.sampleFull(scene);
  const TriangleMesh mesh = vdb::meshFromDensity(*sampler.frame().field, scene.iso, 0.0);
  const RenderedImage a = renderExact(scene, options), b = renderMesh(mesh, options);
  int same = 0;
  const int n = a.width * a.height;
  for (int i = 0; i < n; ++i) {
    same += (a.rgba[size_t(4 * i + 3)] > 0) == (b.rgba[size_t(4 * i + 3)] > 0);
  }
  return double(same) / n;
}

TEST(ExactRender, AgreesWithTheMeshMethodOnSilhouettes) {
  const double collision = silhouetteAgreement(test::loadExample("collision-two.model"), 200);
  const double dancer = silhouetteAgreement(test::loadExample("dancer.model"), 300);
  EXPECT_GE(collision, 0.99);
  EXPECT_GE(dancer, 0.99);
  RecordProperty("collision_agreement", std::to_string(collision));
  RecordProperty("dancer_agreement", std::to_string(dancer));
}

// Under `contact max` both methods take combineTerms's largest unblendable field: the exact
// pieces and the grid. (The two rules differ only inside collisions, which lie inside the
// union, so from outside their surfaces are the same: SamplerContact and
// ExactSurface.FirstCrossingMatchesMarchingUnderMaxAndTheRimBlend check the inside.)
TEST(ExactRender, AgreesWithTheMeshMethodUnderMax) {
  for (const char* name : {"collision-three.model", "collision-four.model"}) {
    SCOPED_TRACE(name);
    Scene scene = test::loadExample(name);
    scene.contact.rule = ContactRule::Max;
    const double agreement = silhouetteAgreement(scene, 200);
    EXPECT_GE(agreement, 0.99);
    RecordProperty(std::string(name) + "_max_agreement", std::to_string(agreement));
  }
}

TEST(ExactRender, IsDeterministicAcrossThreadCounts) {
  const Scene scene = test::loadExample("collision-two.model");
  RenderOptions options;
  options.camera = framing(scene.influenceBounds(), 64, 48, 40);
  options.spp = 4;
  const ExactSurface surface(scene);
  RenderStats stats;
  const RenderedImage a = renderExact(surface, options, &stats);
  RenderedImage b;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    b = renderExact(surface, options);
  }
  EXPECT_EQ(stats.primaryRays, 64u * 48u * 4u);
  EXPECT_GT(stats.shadowRays, 0u);
  ASSERT_EQ(a.rgba.size(), b.rgba.size());
  EXPECT_EQ(std::memcmp(a.rgba.data(), b.rgba.data(), a.rgba.size() * sizeof(float)), 0);
  EXPECT_EQ(std::memcmp(a.depth.data(), b.depth.data(), a.depth.size() * sizeof(float)), 0);
  EXPECT_EQ(a.component, b.component);
  int left = 0, right = 0;
  for (const auto c : a.component) {
    left += c == 0;
    right += c == 1;
  }
  EXPECT_GT(left, 100);
  EXPECT_GT(right, 100);
}

}  // namespace
}  // namespace clay::render
