// SPDX-License-Identifier: Apache-2.0
// Writing rendered images through the OpenImageIO plugin. OpenImageIO loads some 260
// shared libraries, which would make every `clay` command start slowly (docs/decisions.md,
// Command line 13), so it lives in libclay_image.so (render/image_output.cpp), loaded with
// dlopen() the first time an image is written. The plugin's interface is one C function
// taking a plain view of the pixels, so it does not depend on the C++ ABI of the caller.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>

#include "render/render.h"

extern "C" {

/// Bumped whenever ClayImageView or the meaning of its fields changes.
#define CLAY_IMAGE_ABI_VERSION 2

/// What libclay_image.so exports (it is built with hidden visibility).
#define CLAY_IMAGE_EXPORT __attribute__((visibility("default")))

/// Composite the colour over `background` and write no alpha channel (JPEG always is).
#define CLAY_IMAGE_OPAQUE 1u

/// A borrowed view of a RenderedImage (render/render.h): row-major, row 0 at the top.
typedef struct ClayImageView {
  int32_t abiVersion;  ///< CLAY_IMAGE_ABI_VERSION
  int32_t width, height;
  uint32_t flags;            ///< CLAY_IMAGE_* bits
  const float* rgba;         ///< 4 per pixel, linear, premultiplied alpha; required
  const float* depth;        ///< 1 per pixel (world distance, +inf background) or null
  const float* normal;       ///< 3 per pixel (world unit normal) or null
  const int32_t* component;  ///< 1 per pixel (-1 background) or null
  float background[3];       ///< linear RGB, used when flattening alpha
} ClayImageView;

/// Receives the encoded file's bytes (possibly in several calls, in order).
typedef void (*ClayImageSink)(void* context, const void* bytes, std::size_t size);

/// The plugin's entry point: encodes `image` in the format of `path`'s extension (.png,
/// .jpg/.jpeg, .exr) and hands the bytes to `sink`; the caller writes the file. Returns 0 on
/// success; otherwise non-zero with a NUL-terminated message in `error` (truncated to
/// errorSize).
CLAY_IMAGE_EXPORT int clay_encode_image(const ClayImageView* image, const char* path,
                                        ClayImageSink sink, void* context, char* error,
                                        std::size_t errorSize);
typedef int (*ClayEncodeImageFn)(const ClayImageView*, const char*, ClayImageSink, void*, char*,
                                 std::size_t);
}

namespace clay::render {

/// The plugin's file name, looked up by writeImage.
inline constexpr const char* kImagePluginName = "libclay_image.so";

struct ImageWriteOptions {
  /// Composite over RenderedImage::background and drop alpha (PNG; JPEG always is).
  bool opaque = false;
};

/// The view of `image` passed to the plugin (borrows its arrays; AOVs whose size does not
/// match the image are left out).
inline ClayImageView imageView(const RenderedImage& image, const ImageWriteOptions& options = {}) {
  const auto pixels =
      std::size_t(std::max(image.width, 0)) * std::size_t(std::max(image.height, 0));
  ClayImageView view{};
  view.abiVersion = CLAY_IMAGE_ABI_VERSION;
  view.width = image.width;
  view.height = image.height;
  view.flags = options.opaque ? CLAY_IMAGE_OPAQUE : 0u;
  view.rgba = image.rgba.size() == 4 * pixels ? image.rgba.data() : nullptr;
  view.depth = image.depth.size() == pixels ? image.depth.data() : nullptr;
  view.normal = image.normal.size() == 3 * pixels ? image.normal.data() : nullptr;
  view.component = image.component.size() == pixels ? image.component.data() : nullptr;
  for (int a = 0; a < 3; ++a) view.background[a] = image.background[std::size_t(a)];
  return view;
}

/// Writes `image` to `path`, encoded by libclay_image.so (PNG and JPEG as 8-bit sRGB, EXR
/// with the AOVs; see render/image_output.h) and written whole or not at all
/// (io/atomic_file.h). The plugin is searched as io::pluginSymbol says (beside the running
/// executable, $CLAY_PLUGIN_DIR, $CLAY_IMAGE_PLUGIN_DIR, the loader's path) and kept. Throws IoError when the plugin cannot be loaded
/// (naming every place tried) or the file cannot be written. Thread-safe.
void writeImage(const std::string& path, const RenderedImage& image,
                const ImageWriteOptions& options = {});

}  // namespace clay::render
