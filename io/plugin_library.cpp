// SPDX-License-Identifier: Apache-2.0
#include "io/plugin_library.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <vector>

#include "core/error.h"

namespace clay::io {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> candidates(const std::string& fileName, const char* legacyDirVariable) {
  std::vector<std::string> paths;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    paths.push_back((exe.parent_path() / fileName).string());
    // An install: PREFIX/bin/clay with its plugins in PREFIX/<libdir>/clay.
    paths.push_back((exe.parent_path().parent_path() / CLAY_INSTALL_PLUGIN_DIR / fileName).string());
  }
  for (const char* variable : {"CLAY_PLUGIN_DIR", legacyDirVariable}) {
    if (!variable) continue;
    if (const char* dir = std::getenv(variable); dir && *dir) {
      paths.push_back((fs::path(dir) / fileName).string());
    }
  }
  paths.push_back(fileName);
  return paths;
}

std::mutex pluginMutex;
std::map<std::pair<std::string, std::string>, void*> loaded;  // guarded; never unloaded

}  // namespace

void* pluginSymbol(const std::string& fileName, const std::string& symbol,
                   const char* legacyDirVariable) {
  std::lock_guard<std::mutex> lock(pluginMutex);
  const auto key = std::make_pair(fileName, symbol);
  if (const auto it = loaded.find(key); it != loaded.end()) return it->second;
  std::string tried;
  const auto note = [&](const std::string& why) { tried += (tried.empty() ? "" : "; ") + why; };
  for (const std::string& path : candidates(fileName, legacyDirVariable)) {
    // A missing file is the common case; say so plainly rather than with dlerror's text.
    std::error_code ec;
    if (path.find('/') != std::string::npos && !fs::exists(path, ec)) {
      note(path + ": not found");
      continue;
    }
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* why = ::dlerror();
      note(why ? std::string(why) : path + ": cannot load");
      continue;
    }
    void* address = ::dlsym(handle, symbol.c_str());
    if (!address) {
      note(path + ": no " + symbol);
      ::dlclose(handle);
      continue;
    }
    loaded[key] = address;
    return address;
  }
  throw IoError("cannot load " + fileName + " (" + tried +
                "): reinstall clay or set CLAY_PLUGIN_DIR to its directory");
}

}  // namespace clay::io
