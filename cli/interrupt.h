// SPDX-License-Identifier: Apache-2.0
// Output files are written whole or not at all (io/atomic_file.h); if clay is interrupted
// (SIGINT, SIGTERM, SIGHUP) while one is being written, its temporary is removed so no
// partial output is left behind.
#pragma once

namespace clay::cli {

/// Installs the handlers (idempotent): remove open temporaries, then exit 128 + signal.
/// Does nothing in a run whose hooks say so (RunHooks::interruptHandlers).
void installInterruptHandlers();

}  // namespace clay::cli
