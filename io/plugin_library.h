// SPDX-License-Identifier: Apache-2.0
// Shared libraries clay loads only when a command needs them: the image plugin (OpenImageIO,
// render/image_plugin.h) and the viewer plugin (VTK, viewer/viewer_api.h). Linking either
// into clay would make every command start slowly: the dynamic loader relocates hundreds
// of libraries before main (docs/decisions.md, Command line 13).
#pragma once

#include <string>

namespace clay::io {

/// Looks `symbol` up in the plugin `fileName`, loading it on first use (kept for the
/// process). Searched beside the running executable (the build layout), in
/// ../<libdir>/clay from it (`cmake --install`'s and pip's layout: PREFIX/bin/clay), then in
/// $CLAY_PLUGIN_DIR and in `legacyDirVariable`'s directory when set (null: none), then by
/// name through the dynamic loader's path. Throws IoError naming every place tried when
/// none has the symbol; failures are not cached. Thread-safe.
void* pluginSymbol(const std::string& fileName, const std::string& symbol,
                   const char* legacyDirVariable = nullptr);

}  // namespace clay::io
