// SPDX-License-Identifier: Apache-2.0
// Running TetGen in a child process. Debian's TetGen 1.5.0 frees its memory twice when it
// reports an error (terminatetetgen frees it, then the unwinding destructor again), so an
// error (self-intersection, nearly touching facets, out of memory) would crash clay instead
// of throwing the documented int; in a child, a crash becomes a ModelError. The child also
// keeps TetGen's unconditional printf off clay's stdout. Private to tet/tet_mesh.cpp.
#pragma once

#include <tetgen.h>

#include "tet/tet_mesh.h"

namespace clay::tet {

/// Tetrahedralises `in` with `behaviour` in a forked child and returns its mesh. Throws
/// ModelError when TetGen fails or crashes, or makes no tets; IoError if the child cannot
/// be started. `quiet` sends TetGen's output to /dev/null.
TetMesh runTetGen(tetgenio& in, tetgenbehavior& behaviour, bool quiet);

}  // namespace clay::tet
