// SPDX-License-Identifier: Apache-2.0
#include "render/image_plugin.h"

#include <string>

#include "core/error.h"
#include "io/atomic_file.h"
#include "io/plugin_library.h"

namespace clay::render {

namespace {

// The plugin's entry point, loaded on first use (io/plugin_library.h).
ClayEncodeImageFn plugin() {
  // POSIX guarantees object and function pointers convert through dlsym's void*.
  return reinterpret_cast<ClayEncodeImageFn>(
      io::pluginSymbol(kImagePluginName, "clay_encode_image", "CLAY_IMAGE_PLUGIN_DIR"));
}

}  // namespace

void writeImage(const std::string& path, const RenderedImage& image,
                const ImageWriteOptions& options) {
  const ClayEncodeImageFn encode = plugin();
  const ClayImageView view = imageView(image, options);
  std::string bytes;
  const auto append = [](void* context, const void* data, std::size_t size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), size);
  };
  char error[1024] = "";
  if (encode(&view, path.c_str(), append, &bytes, error, sizeof error) != 0) {
    throw IoError(error[0] ? std::string(error) : "cannot write image " + path);
  }
  io::writeFileAtomically(path, bytes);
}

}  // namespace clay::render
