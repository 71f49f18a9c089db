// SPDX-License-Identifier: Apache-2.0
// The keys of `clay view` (viewer/interactive_view.h), apart from the window: the command's
// --help shows them without loading VTK (viewer/viewer_api.h).
#pragma once

#include <string>

namespace clay::viewer {

/// The keys the view understands, one group per line, for --help and the window's help line.
std::string viewKeyHelp();

}  // namespace clay::viewer
