// SPDX-License-Identifier: Apache-2.0
#include "render/image_plugin.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "core/error.h"
#include "io/atomic_file.h"

namespace clay::render {

namespace {

namespace fs = std::filesystem;

// Where the plugin may be, in search order: beside the executable (the install layout),
// the directory named by the environment, then the bare name for the loader's own path.
std::vector<std::string> candidates() {
  std::vector<std::string> paths;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) paths.push_back((exe.parent_path() / kImagePluginName).string());
  if (const char* dir = std::getenv("CLAY_IMAGE_PLUGIN_DIR"); dir && *dir) {
    paths.push_back((fs::path(dir) / kImagePluginName).string());
  }
  paths.emplace_back(kImagePluginName);
  return paths;
}

std::mutex pluginMutex;
ClayEncodeImageFn pluginFunction = nullptr;  // guarded by pluginMutex; never unloaded

// The plugin's entry point, loading it on first use. Failures are not cached, so setting
// CLAY_IMAGE_PLUGIN_DIR later in the process still works.
ClayEncodeImageFn plugin() {
  std::lock_guard<std::mutex> lock(pluginMutex);
  if (pluginFunction) return pluginFunction;
  std::string tried;
  for (const std::string& path : candidates()) {
    // A missing file is the common case; say so plainly rather than with dlerror's text.
    std::error_code ec;
    if (path.find('/') != std::string::npos && !fs::exists(path, ec)) {
      tried += (tried.empty() ? "" : "; ") + path + ": not found";
      continue;
    }
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* why = ::dlerror();
      tried += (tried.empty() ? "" : "; ") + std::string(why ? why : path + ": cannot load");
      continue;
    }
    void* symbol = ::dlsym(handle, "clay_encode_image");
    if (!symbol) {
      tried += (tried.empty() ? "" : "; ") + path + ": no clay_encode_image";
      ::dlclose(handle);
      continue;
    }
    // POSIX guarantees object and function pointers convert through dlsym's void*.
    pluginFunction = reinterpret_cast<ClayEncodeImageFn>(symbol);
    return pluginFunction;
  }
  throw IoError(std::string("cannot load ") + kImagePluginName + " (" + tried +
                "): reinstall clay or set CLAY_IMAGE_PLUGIN_DIR");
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
