// SPDX-License-Identifier: Apache-2.0
#include "render/image_output.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/colour.h"
#include "core/error.h"

namespace clay::render {

namespace {

namespace fs = std::filesystem;

enum class Format { Png, Jpeg, Exr };

Format formatOf(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == ".png") return Format::Png;
  if (ext == ".jpg" || ext == ".jpeg") return Format::Jpeg;
  if (ext == ".exr") return Format::Exr;
  throw IoError("cannot write image " + path + ": unsupported format '" + ext +
                "' (use .png, .jpg or .exr)");
}

void validate(const std::string& path, const ClayImageView& view) {
  if (view.abiVersion != CLAY_IMAGE_ABI_VERSION) {
    throw IoError("cannot write image " + path + ": image plugin ABI " +
                  std::to_string(view.abiVersion) + " instead of " +
                  std::to_string(CLAY_IMAGE_ABI_VERSION) + " (mismatched libclay_image.so)");
  }
  if (view.width <= 0 || view.height <= 0 || !view.rgba ||
      static_cast<long long>(view.width) * view.height > kMaxRenderPixels) {
    throw IoError("cannot write image " + path + ": empty or oversized image");
  }
}

std::uint8_t unitToByte(double v) {
  return std::uint8_t(std::lround(std::clamp(v, 0.0, 1.0) * 255));
}

// 8-bit sRGB pixels, RGBA (straight alpha) or RGB flattened over the background.
std::vector<std::uint8_t> eightBit(const ClayImageView& view, bool opaque) {
  const auto pixels = std::size_t(view.width) * std::size_t(view.height);
  const int channels = opaque ? 3 : 4;
  std::vector<std::uint8_t> out(pixels * std::size_t(channels));
  for (std::size_t i = 0; i < pixels; ++i) {
    const float* p = view.rgba + 4 * i;
    const float alpha = std::clamp(p[3], 0.0f, 1.0f);
    for (int c = 0; c < 3; ++c) {
      float value;
      if (opaque) {
        value = p[c] + (1 - alpha) * view.background[c];
      } else {
        value = alpha > 0 ? p[c] / alpha : 0.0f;
      }
      out[i * std::size_t(channels) + std::size_t(c)] = linearToSrgb8(value);
    }
    if (!opaque) out[i * 4 + 3] = unitToByte(double(alpha));
  }
  return out;
}

// The EXR channels as floats, interleaved; OpenImageIO converts each to its file type.
std::vector<float> exrPixels(const ClayImageView& view) {
  const auto pixels = std::size_t(view.width) * std::size_t(view.height);
  std::vector<float> out(pixels * 9);
  const float inf = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < pixels; ++i) {
    float* o = out.data() + 9 * i;
    std::memcpy(o, view.rgba + 4 * i, 4 * sizeof(float));
    o[4] = view.depth ? view.depth[i] : inf;
    for (int a = 0; a < 3; ++a) o[5 + a] = view.normal ? view.normal[3 * i + std::size_t(a)] : 0.0f;
    o[8] = view.component ? float(view.component[i]) : -1.0f;
  }
  return out;
}

}  // namespace

namespace {

// The curve's code, as linearToSrgb8 defines it; monotone in `linear`.
std::uint8_t curveCode(float linear) {
  if (!(linear > 0)) return 0;  // also NaN
  return unitToByte(linearToSrgb(std::min(double(linear), 1.0)));
}

// first[b - 1] is the smallest float whose code is at least b (b = 1..255), found by
// bisection on the bit patterns of (0, 1]: one pow per pixel channel made the sRGB
// conversion a tenth of a frame's encoding.
const std::array<float, 255>& firstOfCode() {
  static const std::array<float, 255> table = [] {
    std::array<float, 255> first{};
    for (int b = 1; b <= 255; ++b) {
      std::uint32_t lo = 0, hi = 0x3f800000u;  // 0 has code 0, 1.0f code 255
      while (hi - lo > 1) {
        const std::uint32_t mid = lo + (hi - lo) / 2;
        float f;
        std::memcpy(&f, &mid, sizeof f);
        (curveCode(f) >= b ? hi : lo) = mid;
      }
      std::memcpy(&first[std::size_t(b - 1)], &hi, sizeof hi);
    }
    return first;
  }();
  return table;
}

// Buckets of the unit interval, each starting at the code of its lower end: the curve
// climbs at most 3.3 codes a 1024th, so under one code a bucket at 4096.
constexpr int kBuckets = 4096;

const std::array<std::uint8_t, kBuckets>& bucketStart() {
  static const std::array<std::uint8_t, kBuckets> table = [] {
    std::array<std::uint8_t, kBuckets> start{};
    for (int i = 0; i < kBuckets; ++i) start[std::size_t(i)] = curveCode(float(i) / kBuckets);
    return start;
  }();
  return table;
}

}  // namespace

std::uint8_t linearToSrgb8(float linear) {
  if (!(linear > 0)) return 0;  // also NaN
  if (!(linear < 1)) return 255;
  const auto& first = firstOfCode();
  // The bucket's first code, then up past every code whose first float is at most linear.
  int code = bucketStart()[std::size_t(linear * kBuckets)];
  while (code < 255 && linear >= first[std::size_t(code)]) ++code;
  return std::uint8_t(code);
}

std::string encodeImageOiio(const std::string& path, const RenderedImage& image,
                            const ImageWriteOptions& options) {
  return encodeImageOiio(path, imageView(image, options));
}

std::string encodeImageOiio(const std::string& path, const ClayImageView& view) {
  validate(path, view);
  const Format format = formatOf(path);
  const char* formatName = format == Format::Png    ? "png"
                           : format == Format::Jpeg ? "jpeg"
                                                    : "openexr";

  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(formatName);
  if (!out) {
    throw IoError("cannot write image " + path + ": OpenImageIO has no " + formatName +
                  " writer (" + OIIO::geterror() + ")");
  }
  // Encoded in memory: the caller writes the file whole or not at all.
  std::vector<unsigned char> bytes;
  OIIO::Filesystem::IOVecOutput memory(bytes);
  if (!out->supports("ioproxy") || !out->set_ioproxy(&memory)) {
    throw IoError("cannot write image " + path + ": OpenImageIO's " + formatName +
                  " writer cannot encode to memory");
  }
  bool ok = false;
  if (format == Format::Exr) {
    OIIO::ImageSpec spec(view.width, view.height, 9, OIIO::TypeDesc::HALF);
    spec.channelnames = {"R", "G", "B", "A", "Z", "N.x", "N.y", "N.z", "id"};
    spec.channelformats = {OIIO::TypeDesc::HALF, OIIO::TypeDesc::HALF,  OIIO::TypeDesc::HALF,
                           OIIO::TypeDesc::HALF, OIIO::TypeDesc::FLOAT, OIIO::TypeDesc::HALF,
                           OIIO::TypeDesc::HALF, OIIO::TypeDesc::HALF,  OIIO::TypeDesc::FLOAT};
    spec.alpha_channel = 3;
    spec.z_channel = 4;
    spec.attribute("compression", "zip");
    spec.attribute("oiio:ColorSpace", "Linear");
    spec.attribute("Software", "clay");
    const std::vector<float> pixels = exrPixels(view);
    ok = out->open(path, spec) && out->write_image(OIIO::TypeDesc::FLOAT, pixels.data());
  } else {
    const bool opaque = format == Format::Jpeg || (view.flags & CLAY_IMAGE_OPAQUE) != 0;
    OIIO::ImageSpec spec(view.width, view.height, opaque ? 3 : 4, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:ColorSpace", "sRGB");
    spec.attribute("Software", "clay");
    // The pixels are already straight alpha: stop the PNG writer from dividing again.
    if (!opaque) spec.attribute("oiio:UnassociatedAlpha", 1);
    if (format == Format::Jpeg) spec.attribute("Compression", "jpeg:95");
    const std::vector<std::uint8_t> pixels = eightBit(view, opaque);
    ok = out->open(path, spec) && out->write_image(OIIO::TypeDesc::UINT8, pixels.data());
  }
  ok = out->close() && ok;
  if (!ok) {
    const std::string reason = out->geterror();
    throw IoError("cannot write image " + path + ": " + (reason.empty() ? "write failed" : reason));
  }
  return std::string(bytes.begin(), bytes.end());
}

}  // namespace clay::render

extern "C" CLAY_IMAGE_EXPORT int clay_encode_image(const ClayImageView* image, const char* path,
                                                   ClayImageSink sink, void* context, char* error,
                                                   std::size_t errorSize) {
  std::string message;
  try {
    if (!image || !path || !sink) throw clay::IoError("clay_encode_image: null argument");
    const std::string bytes = clay::render::encodeImageOiio(path, *image);
    sink(context, bytes.data(), bytes.size());
    return 0;
  } catch (const std::exception& e) {  // nothing may cross the C boundary
    message = e.what();
  } catch (...) {
    message = "unknown error";
  }
  if (error && errorSize > 0) {
    const std::size_t n = std::min(message.size(), errorSize - 1);
    std::memcpy(error, message.data(), n);
    error[n] = '\0';
  }
  return 1;
}
