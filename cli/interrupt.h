// Output files are written to a temporary name and renamed; if clay is interrupted
// (SIGINT, SIGTERM, SIGHUP) while one is open, the temporary is removed so no partial
// output is left behind.
#pragma once

#include <string>

namespace clay::cli {

/// Installs the handlers (idempotent).
void installInterruptHandlers();
/// The temporary file to remove if interrupted from now on ("" for none).
void guardTemporary(const std::string& path);

}  // namespace clay::cli
