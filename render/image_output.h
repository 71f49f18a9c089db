// SPDX-License-Identifier: Apache-2.0
// Rendered images encoded with OpenImageIO. Built into the plugin libclay_image.so, never
// into `clay` itself; the rest of Clay calls render/image_plugin.h's writeImage instead,
// which writes the bytes through the atomic writer.
//
// By extension (case-insensitive):
//   .png          8-bit sRGB RGBA with straight (unassociated) alpha, as PNG defines it;
//                 RGB composited over the background with ImageWriteOptions::opaque.
//   .jpg, .jpeg   8-bit sRGB RGB composited over the background (quality 95).
//   .exr          scene-linear, zip-compressed, channels R G B A (half, premultiplied),
//                 Z (float: world distance from the eye, +inf on the background),
//                 N.x N.y N.z (half: world normal), id (float: component, -1 background).
#pragma once

#include <cstdint>
#include <string>

#include "render/image_plugin.h"
#include "render/render.h"

namespace clay::render {

/// The bytes of `image` as the file `path` (formats above, by its extension), encoded in
/// memory by OpenImageIO. Throws IoError (path and reason) for an unknown extension, a bad
/// view or a failed encoding.
std::string encodeImageOiio(const std::string& path, const RenderedImage& image,
                            const ImageWriteOptions& options = {});

/// The same from a plugin view (the implementation of clay_encode_image).
std::string encodeImageOiio(const std::string& path, const ClayImageView& view);

/// Linear [0, 1] (clamped; NaN gives 0) to an 8-bit sRGB code, IEC 61966-2-1 curve.
std::uint8_t linearToSrgb8(float linear);

}  // namespace clay::render
