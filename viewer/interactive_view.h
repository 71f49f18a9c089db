// SPDX-License-Identifier: Apache-2.0
// `clay view`: an interactive VTK window on a frame or a sequence. The surface (meshed
// from the frame, in component colours), a slice plane to drag that shows the same
// cross-section as `clay slice`, primitives as spheres and capsules (toggle), the flesh
// layer (toggle), frame stepping with keys and a slider, and a key that saves a
// screenshot. Key presses can also be scripted, which is how the tests drive it.
#pragma once

#include <openvdb/openvdb.h>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/field.h"
#include "core/scene.h"
#include "core/triangle_mesh.h"
#include "frames/frame.h"
#include "viewer/view_keys.h"

namespace clay::viewer {

/// One frame as the view shows it.
struct ViewFrame {
  TriangleMesh mesh;                   ///< With colours and components.
  std::shared_ptr<const Scene> scene;  ///< The model's frame; null for .vdb frames.
  /// The grids (slices of .vdb frames come from them) and metadata (component names).
  frames::Frame grids;
};

struct ViewOptions {
  int width = 1280, height = 800;
  int firstFrame = 1, lastFrame = 1;
  /// Where the screenshot key writes: a pattern with #### (numbered from 1) or a path.
  std::string screenshot = "clay-view.####.png";
  /// Key symbols sent, in order, once the window has been drawn ("Right", "p", "i", ...).
  std::vector<std::string> keys;
  bool exitAfterKeys = false;  ///< Close once `keys` are sent instead of waiting for the user.
  FieldOptions field;
  /// Status lines (frame loaded, screenshot written) for the caller to print.
  std::function<void(const std::string&)> message;
};

/// Opens the window on frame options.firstFrame and runs until it is closed (q, e or the
/// window manager) or, with exitAfterKeys, until the scripted keys are done. frameAt(f)
/// gives frame f; its exceptions propagate. Throws IoError without an X display, and when
/// a screenshot cannot be written.
void runView(const std::function<ViewFrame(int)>& frameAt, const ViewOptions& options);

}  // namespace clay::viewer
