// SPDX-License-Identifier: Apache-2.0
// The cone test against rays actually cast: a ball met by any ray of a tile's cone must be
// kept (the tracer would otherwise miss a primitive), and balls well away must not be.
#include "render/ray_cone.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "render/camera.h"

namespace clay::render {
namespace {

// The smallest distance from the ball's centre to the ray (t >= 0).
double distanceToRay(const Ray& ray, const Vec3& centre) {
  const Vec3 d = ray.direction.normalized();
  const double t = std::max(0.0, (centre - ray.origin).dot(d));
  return (ray.origin + t * d - centre).norm();
}

Camera testCamera(double fov) {
  Camera c;
  c.eye = Vec3(0.5, 1.0, 9.0);
  c.target = Vec3(0.0, 0.2, 0.0);
  c.up = Vec3(0, 1, 0);
  c.fovDeg = fov;
  c.width = 320;
  c.height = 240;
  return c;
}

TEST(RayCone, KeepsEveryBallARayOfItsTileMeets) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(0, 1), pos(-4, 4), rad(0.05, 1.5);
  for (const double fov : {20.0, 40.0, 100.0}) {
    const Camera camera = testCamera(fov);
    const CameraBasis b = camera.basis();
    int met = 0, culled = 0;
    for (int trial = 0; trial < 400; ++trial) {
      const int x0 = int(u(rng) * 300), y0 = int(u(rng) * 220);
      const int size = trial % 2 ? 8 : 20;
      const RayCone cone = tileCone(camera, b, x0, y0, x0 + size, y0 + size);
      Vec3 centre(pos(rng), pos(rng), pos(rng));
      const double radius = rad(rng);
      if (trial % 4 < 2) {
        // Grazing a ray through the tile or just past it: the cases a cone can get wrong.
        const Ray through = camera.primaryRay(b, x0 + size * u(rng), y0 + size * u(rng));
        const Vec3 side = through.direction.cross(Vec3(u(rng), u(rng), u(rng))).normalized();
        centre = through.origin + (2 + 10 * u(rng)) * through.direction +
                 (0.9 + 0.2 * u(rng)) * radius * side;
      }
      // Rays through a lattice of the tile, its edges included.
      bool anyMeets = false;
      double nearest = 1e300;
      for (int i = 0; i <= 16; ++i) {
        for (int j = 0; j <= 16; ++j) {
          const Ray ray = camera.primaryRay(b, x0 + size * i / 16.0, y0 + size * j / 16.0);
          const double dist = distanceToRay(ray, centre);
          nearest = std::min(nearest, dist);
          anyMeets = anyMeets || dist <= radius;
        }
      }
      const bool kept = coneMeetsBall(cone, centre, radius);
      if (anyMeets) {
        ++met;
        EXPECT_TRUE(kept) << "fov " << fov << " trial " << trial;
      }
      // Far from every ray of the tile, it is culled. The cone around the tile's corners
      // holds directions up to 0.71 of the tile's size outside its edges; off the axis a
      // pixel's angle shrinks, never grows, so 1.5 sizes at the centre's pixel angle is far.
      const double pixelAngle = 2 * std::tan(fov * M_PI / 360) / camera.height;
      const double slack = (centre - camera.eye).norm() * pixelAngle * size * 1.5;
      if (nearest > radius + slack) {
        ++culled;
        EXPECT_FALSE(kept) << "fov " << fov << " trial " << trial;
      }
    }
    EXPECT_GT(met, 5);
    EXPECT_GT(culled, 100);
  }
}

TEST(RayCone, AnApexInsideTheBallIsKept) {
  const Camera camera = testCamera(40);
  const RayCone cone = tileCone(camera, camera.basis(), 10, 10, 18, 18);
  EXPECT_TRUE(coneMeetsBall(cone, camera.eye + Vec3(0.1, 0, 0), 0.5));
  // Behind the eye and not holding it: no ray (t >= 0) meets it.
  const Vec3 behind = camera.eye - 5.0 * (camera.target - camera.eye).normalized();
  EXPECT_FALSE(coneMeetsBall(cone, behind, 0.5));
}

TEST(RayCone, TooWideACameraTakesEveryBall) {
  Camera camera = testCamera(170);
  camera.width = 64;
  camera.height = 16;
  const RayCone cone = tileCone(camera, camera.basis(), 0, 0, 64, 16);
  EXPECT_TRUE(cone.all);
  EXPECT_TRUE(coneMeetsBall(cone, Vec3(100, 100, 100), 0.1));
}

}  // namespace
}  // namespace clay::render
