// SPDX-License-Identifier: Apache-2.0
// POV-Ray 3.7 as an independent reference renderer: for scenes where every component
// blends with every other the ABC field is the plain sum of the primitives, which is
// POV-Ray's `blob` (s (1 - r²/R²)² per sphere). POV-Ray renders the blob with a camera
// matching ours; the silhouettes of renderExact and renderMesh must match its image.
//
// Camera mapping: POV-Ray is left-handed (x right, y up, z into the screen). Mirroring
// every point and vector z -> -z maps our right-handed world onto it without mirroring
// the image. Our fov is vertical; POV-Ray's `angle` is horizontal for `right x*W/H`.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/core/test_support.h"
#include "tests/vdb/vdb_test_support.h"
#include "render/exact_render.h"
#include "vdb/frame_sampler.h"
#include "vdb/mesh.h"

namespace clay::render {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;
constexpr int kWidth = 160, kHeight = 120;

bool havePovray() {
  return std::system("command -v povray > /dev/null 2>&1") == 0;
}

std::string pov(const Vec3& v) {
  std::ostringstream s;
  s.precision(17);
  s << "<" << v.x() << ", " << v.y() << ", " << -v.z() << ">";
  return s.str();
}

// POV-Ray's rendering of `scene` (point POV primitives, all blending) as a hit mask.
std::vector<bool> povrayMask(const Scene& scene, const Camera& camera) {
  const fs::path dir = fs::temp_directory_path() / ("clay-povray-" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::ofstream out(dir / "scene.pov");
  out.precision(17);
  const double aspect = double(camera.width) / camera.height;
  const double hfov = 2 * std::atan(std::tan(camera.fovDeg * kPi / 360) * aspect) * 180 / kPi;
  out << "camera { perspective location " << pov(camera.eye) << " right x*" << aspect
      << " up y sky " << pov(camera.up) << " angle " << hfov << " look_at " << pov(camera.target)
      << " }\nbackground { rgb 0 }\nblob { threshold " << scene.iso << "\n";
  for (const Primitive& p : scene.primitives) {
    EXPECT_EQ(p.generator, GeneratorKind::Point);
    EXPECT_EQ(p.potential.kind(), PotentialKind::Pov);
    out << "  sphere { " << pov(p.center) << ", " << p.radius() << ", " << p.strength() << " }\n";
  }
  out << "  pigment { rgb 1 } finish { ambient 1 diffuse 0 }\n}\n";
  out.close();
  const fs::path png = dir / "out.png";
  const std::string command = "cd '" + dir.string() + "' && povray +I'" +
                              (dir / "scene.pov").string() + "' +O'" + png.string() + "' +W" +
                              std::to_string(camera.width) + " +H" + std::to_string(camera.height) +
                              " -D +Q0 -A -GA > /dev/null 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  std::vector<bool> mask;
  auto in = OIIO::ImageInput::open(png.string());
  if (!in) {
    ADD_FAILURE() << "cannot read " << png;
    return mask;
  }
  const OIIO::ImageSpec& spec = in->spec();
  EXPECT_EQ(spec.width, camera.width);
  EXPECT_EQ(spec.height, camera.height);
  std::vector<unsigned char> pixels(size_t(spec.width) * size_t(spec.height) *
                                    size_t(spec.nchannels));
  EXPECT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, pixels.data()));
  in->close();
  for (size_t i = 0; i < size_t(spec.width) * size_t(spec.height); ++i) {
    mask.push_back(pixels[i * size_t(spec.nchannels)] > 127);
  }
  fs::remove_all(dir);
  return mask;
}

double agreement(const std::vector<bool>& mask, const RenderedImage& image) {
  if (mask.size() != image.depth.size()) return 0;
  size_t same = 0;
  for (size_t i = 0; i < mask.size(); ++i) same += mask[i] == (image.rgba[4 * i + 3] > 0);
  return double(same) / double(mask.size());
}

size_t count(const std::vector<bool>& mask) {
  size_t n = 0;
  for (const bool b : mask) n += b;
  return n;
}

RenderOptions silhouetteOptions(const Camera& camera) {
  RenderOptions options;
  options.camera = camera;
  options.shadows = false;
  return options;
}

TEST(PovrayCompare, OneOffCentreSphereFromAnObliqueCamera) {
  if (!havePovray()) GTEST_SKIP() << "povray is not on PATH";
  const Scene scene = test::assembleScene(
      {{Primitive::point(Vec3(0.7, -0.4, 0.5), {PotentialKind::Pov, 2.0, 1.0})}});
  Camera camera;
  camera.eye = Vec3(3, 2, 6);
  camera.target = Vec3(0, 0, 0);  // the sphere is off the image centre (tests the mapping)
  camera.width = kWidth;
  camera.height = kHeight;
  const std::vector<bool> reference = povrayMask(scene, camera);
  ASSERT_GT(count(reference), 500u);
  const double exact = agreement(reference, renderExact(scene, silhouetteOptions(camera)));
  EXPECT_GE(exact, 0.99);
  RecordProperty("sphere_agreement", std::to_string(exact));
}

TEST(PovrayCompare, BlendAllArmMatchesExactAndMeshMethods) {
  if (!havePovray()) GTEST_SKIP() << "povray is not on PATH";
  const Scene scene = test::loadExample("arm-blend-all.model");
  const Aabb box = scene.influenceBounds();
  const Camera camera = framing(box, kWidth, kHeight, 40, Vec3(-0.3, -0.2, -1));
  const std::vector<bool> reference = povrayMask(scene, camera);
  ASSERT_GT(count(reference), 1000u);
  const RenderOptions options = silhouetteOptions(camera);
  const double exact = agreement(reference, renderExact(scene, options));
  EXPECT_GE(exact, 0.99);

  vdb::FrameSampler sampler(vdb::SamplerOptions((box.max - box.min).maxCoeff() / 200));
  sampler.sampleFull(scene);
  const TriangleMesh mesh = vdb::meshFromDensity(*sampler.frame().field, scene.iso, 0.0);
  const double meshed = agreement(reference, renderMesh(mesh, options));
  EXPECT_GE(meshed, 0.99);
  RecordProperty("exact_agreement", std::to_string(exact));
  RecordProperty("mesh_agreement", std::to_string(meshed));
}

}  // namespace
}  // namespace clay::render
