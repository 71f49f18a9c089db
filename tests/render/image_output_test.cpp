// SPDX-License-Identifier: Apache-2.0
// Image files through OpenImageIO: PNG/JPEG 8-bit sRGB, EXR with AOV channels, atomic
// writes, and the dlopen()ed plugin (libclay_image.so) that keeps OIIO out of `clay`.
#include "render/image_output.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <Imath/half.h>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "core/colour.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "render/image_plugin.h"
#include "tests/support/temp_dir.h"

namespace clay::render {
namespace {

namespace fs = std::filesystem;

// What writeImage does with the plugin's bytes, without the plugin.
void writeImageOiio(const std::string& path, const RenderedImage& image,
                    const ImageWriteOptions& options = {}) {
  io::writeFileAtomically(path, encodeImageOiio(path, image, options));
}

class ImageOutputTest : public test::TempDirTest {
 protected:
};

// 4x3 pixels: background, full coverage and partial coverage, assorted AOVs.
RenderedImage sampleImage() {
  RenderedImage im;
  im.width = 4;
  im.height = 3;
  const int n = im.width * im.height;
  im.background = {0.2f, 0.3f, 0.4f};
  for (int i = 0; i < n; ++i) {
    const float alpha = i % 3 == 0 ? 0.0f : i % 3 == 1 ? 1.0f : 0.5f;
    const float straight[3] = {0.05f * float(i), 0.5f, 1.0f - 0.07f * float(i)};
    for (int c = 0; c < 3; ++c) im.rgba.push_back(straight[c] * alpha);
    im.rgba.push_back(alpha);
    im.depth.push_back(alpha > 0 ? 3.25f + 0.125f * float(i)
                                 : std::numeric_limits<float>::infinity());
    const Vec3 normal = alpha > 0 ? Vec3(0.1 * i, 0.5, 1).normalized() : Vec3::Zero();
    for (int c = 0; c < 3; ++c) im.normal.push_back(float(normal[c]));
    im.component.push_back(alpha > 0 ? i : -1);
  }
  return im;
}

// Independent sRGB encoding (IEC 61966-2-1) to 8 bits.
int srgb8(double linear) {
  linear = std::clamp(linear, 0.0, 1.0);
  const double s = linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1 / 2.4) - 0.055;
  return int(std::lround(s * 255));
}

// All channels as floats (8-bit ones as their codes 0..255), with the spec.
std::vector<float> readBack(const std::string& file, OIIO::ImageSpec& spec, bool eightBit) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // the raw PNG values
  auto in = OIIO::ImageInput::open(file, &config);
  EXPECT_TRUE(in) << OIIO::geterror();
  if (!in) return {};
  spec = in->spec();
  std::vector<float> pixels(std::size_t(spec.width) * std::size_t(spec.height) *
                            std::size_t(spec.nchannels));
  if (eightBit) {
    std::vector<unsigned char> bytes(pixels.size());
    EXPECT_TRUE(in->read_image(0, 0, 0, -1, OIIO::TypeDesc::UINT8, bytes.data()));
    for (std::size_t i = 0; i < bytes.size(); ++i) pixels[i] = float(bytes[i]);
  } else {
    EXPECT_TRUE(in->read_image(0, 0, 0, -1, OIIO::TypeDesc::FLOAT, pixels.data()));
  }
  in->close();
  return pixels;
}

TEST(ImageOutput, LinearToSrgbClosedForm) {
  EXPECT_EQ(linearToSrgb8(0.0f), 0);
  EXPECT_EQ(linearToSrgb8(-1.0f), 0);
  EXPECT_EQ(linearToSrgb8(std::nanf("")), 0);
  EXPECT_EQ(linearToSrgb8(1.0f), 255);
  EXPECT_EQ(linearToSrgb8(7.0f), 255);
  EXPECT_EQ(linearToSrgb8(0.5f), 188);   // 1.055 * 0.5^(1/2.4) - 0.055 = 0.7354
  EXPECT_EQ(linearToSrgb8(0.18f), 118);  // middle grey: 0.4614
  EXPECT_EQ(linearToSrgb8(0.001f), 3);   // linear toe: 12.92 * 0.001 * 255 = 3.29
}

// The table lookup against the curve itself, on every 97th float of (0, 1] and around
// every code's first float.
TEST(ImageOutput, LinearToSrgbEqualsTheCurve) {
  const auto byCurve = [](float f) {
    return std::lround(std::clamp(linearToSrgb(std::min(double(f), 1.0)), 0.0, 1.0) * 255);
  };
  int mismatches = 0;
  for (std::uint32_t bits = 1; bits <= 0x3f800000u; bits += 97) {
    float f;
    std::memcpy(&f, &bits, sizeof f);
    mismatches += linearToSrgb8(f) != byCurve(f);
  }
  EXPECT_EQ(mismatches, 0);
  for (int code = 1; code <= 255; ++code) {
    // The smallest float of the code: the curve gives it there and not just below.
    float lo = 0, hi = 1;
    for (int i = 0; i < 60; ++i) {
      const float mid = lo + (hi - lo) / 2;
      if (!(mid > lo && mid < hi)) break;
      (byCurve(mid) >= code ? hi : lo) = mid;
    }
    for (const float f : {lo, hi, std::nextafter(hi, 2.0f)}) {
      EXPECT_EQ(linearToSrgb8(f), byCurve(f)) << "code " << code << " at " << f;
    }
  }
}

TEST_F(ImageOutputTest, PngHoldsSrgbOfStraightColourAndAlpha) {
  const RenderedImage im = sampleImage();
  const std::string file = path("frame.png");
  writeImageOiio(file, im);
  EXPECT_EQ(entries(), std::vector<std::string>{"frame.png"});  // no temporary left
  OIIO::ImageSpec spec;
  const std::vector<float> px = readBack(file, spec, true);
  ASSERT_EQ(spec.width, 4);
  ASSERT_EQ(spec.height, 3);
  ASSERT_EQ(spec.nchannels, 4);
  EXPECT_EQ(spec.format, OIIO::TypeDesc::UINT8);
  for (int i = 0; i < 12; ++i) {
    const float alpha = im.rgba[4 * i + 3];
    for (int c = 0; c < 3; ++c) {
      const double straight = alpha > 0 ? double(im.rgba[4 * i + c] / alpha) : 0.0;
      EXPECT_EQ(px[4 * i + c], float(srgb8(straight))) << "pixel " << i << " channel " << c;
    }
    EXPECT_EQ(px[4 * i + 3], std::round(alpha * 255)) << "pixel " << i;
  }
}

TEST_F(ImageOutputTest, OpaquePngAndJpegFlattenOverTheBackground) {
  const RenderedImage im = sampleImage();
  ImageWriteOptions opaque;
  opaque.opaque = true;
  writeImageOiio(path("flat.png"), im, opaque);
  OIIO::ImageSpec spec;
  std::vector<float> px = readBack(path("flat.png"), spec, true);
  ASSERT_EQ(spec.nchannels, 3);
  for (int i = 0; i < 12; ++i) {
    for (int c = 0; c < 3; ++c) {
      const double flat =
          double(im.rgba[4 * i + c]) + (1 - double(im.rgba[4 * i + 3])) * double(im.background[c]);
      EXPECT_EQ(px[3 * i + c], float(srgb8(flat))) << "pixel " << i << " channel " << c;
    }
  }
  // JPEG is lossy: a uniform image survives within a couple of codes.
  RenderedImage uniform;
  uniform.width = uniform.height = 16;
  for (int i = 0; i < 256; ++i) uniform.rgba.insert(uniform.rgba.end(), {0.5f, 0.18f, 0.05f, 1});
  writeImageOiio(path("flat.JPG"), uniform);
  px = readBack(path("flat.JPG"), spec, true);
  ASSERT_EQ(spec.nchannels, 3);
  EXPECT_NEAR(px[0], 188, 3);
  EXPECT_NEAR(px[1], 118, 3);
  EXPECT_NEAR(px[2], float(srgb8(0.05)), 3);
}

TEST_F(ImageOutputTest, ExrHasColourAndAovChannels) {
  const RenderedImage im = sampleImage();
  const std::string file = path("frame.exr");
  writeImageOiio(file, im);
  EXPECT_EQ(entries(), std::vector<std::string>{"frame.exr"});
  OIIO::ImageSpec spec;
  const std::vector<float> px = readBack(file, spec, false);
  // OpenEXR stores channels sorted by name and readers order them as they like: look
  // them up by name.
  ASSERT_EQ(spec.nchannels, 9);
  auto channel = [&](const std::string& name) {
    const int c = spec.channelindex(name);
    EXPECT_GE(c, 0) << "no channel " << name;
    return c;
  };
  const int r = channel("R"), a = channel("A"), z = channel("Z"), nx = channel("N.x"),
            id = channel("id");
  const int rgba[4] = {r, channel("G"), channel("B"), a};
  const int normal[3] = {nx, channel("N.y"), channel("N.z")};
  if (HasFailure()) return;
  EXPECT_EQ(spec.alpha_channel, a);
  EXPECT_EQ(spec.z_channel, z);
  EXPECT_EQ(spec.channelformat(r), OIIO::TypeDesc::HALF);
  EXPECT_EQ(spec.channelformat(nx), OIIO::TypeDesc::HALF);
  EXPECT_EQ(spec.channelformat(z), OIIO::TypeDesc::FLOAT);
  EXPECT_EQ(spec.channelformat(id), OIIO::TypeDesc::FLOAT);
  auto half = [](float v) { return float(Imath::half(v)); };
  for (int i = 0; i < 12; ++i) {
    const float* p = px.data() + 9 * i;
    for (int c = 0; c < 4; ++c) EXPECT_EQ(p[rgba[c]], half(im.rgba[4 * i + c])) << i << " " << c;
    EXPECT_EQ(p[z], im.depth[i]) << i;  // exact, +inf included
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(p[normal[c]], half(im.normal[3 * i + c])) << i << " " << c;
    }
    EXPECT_EQ(p[id], float(im.component[i])) << i;
  }
}

TEST_F(ImageOutputTest, FailuresThrowIoErrorAndLeaveNoFile) {
  const RenderedImage im = sampleImage();
  EXPECT_THROW(writeImageOiio(path("frame.tif"), im), IoError);
  EXPECT_THROW(writeImageOiio(path("missing-dir/frame.png"), im), IoError);
  EXPECT_THROW(writeImageOiio(path("empty.png"), RenderedImage{}), IoError);
  EXPECT_TRUE(entries().empty());
  // An existing file is replaced whole.
  writeImageOiio(path("frame.png"), im);
  writeImageOiio(path("frame.png"), im);
  EXPECT_EQ(entries(), std::vector<std::string>{"frame.png"});
}

// The plugin tests need libclay_image.so: the build passes its directory as
// CLAY_IMAGE_PLUGIN_TEST_DIR. They rely on running in this order (a loaded plugin stays).
#ifdef CLAY_IMAGE_PLUGIN_TEST_DIR
TEST_F(ImageOutputTest, PluginMissingIsAnIoError) {
  std::error_code ec;
  const fs::path exeDir = fs::read_symlink("/proc/self/exe", ec).parent_path();
  if (fs::exists(exeDir / kImagePluginName)) GTEST_SKIP() << "a plugin sits beside the test";
  ::setenv("CLAY_IMAGE_PLUGIN_DIR", dir_.c_str(), 1);  // an empty directory
  try {
    writeImage(path("frame.png"), sampleImage());
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("cannot load libclay_image.so"), std::string::npos) << what;
    EXPECT_NE(what.find(dir_.string()), std::string::npos) << what;
    EXPECT_NE(what.find("set CLAY_PLUGIN_DIR"), std::string::npos) << what;
  }
  EXPECT_TRUE(entries().empty());
  ::unsetenv("CLAY_IMAGE_PLUGIN_DIR");
}

TEST_F(ImageOutputTest, PluginFoundThroughEnvironmentWritesImages) {
  ::setenv("CLAY_IMAGE_PLUGIN_DIR", CLAY_IMAGE_PLUGIN_TEST_DIR, 1);
  const RenderedImage im = sampleImage();
  writeImage(path("plugin.png"), im);
  writeImageOiio(path("direct.png"), im);
  writeImage(path("plugin.exr"), im);
  ::unsetenv("CLAY_IMAGE_PLUGIN_DIR");
  OIIO::ImageSpec a, b;
  EXPECT_EQ(readBack(path("plugin.png"), a, true), readBack(path("direct.png"), b, true));
  std::vector<float> exr = readBack(path("plugin.exr"), a, false);
  EXPECT_EQ(a.nchannels, 9);
  ASSERT_EQ(exr.size(), 9u * 12u);
  EXPECT_EQ(exr[9 * 5 + std::size_t(a.channelindex("Z"))], im.depth[5]);
  // Errors inside the plugin come back as IoError with the plugin's message.
  try {
    writeImage(path("frame.bmp"), im);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("unsupported format"), std::string::npos) << e.what();
  }
}
#endif

}  // namespace
}  // namespace clay::render
