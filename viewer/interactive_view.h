// SPDX-License-Identifier: Apache-2.0
// `clay view`: an interactive VTK window on a frame or a sequence. The surface (meshed
// from the frame, in component colours), a slice plane to drag that shows the same
// cross-section as `clay slice`, primitives as spheres and capsules (toggle), the flesh
// layer (toggle), frame stepping with keys and a slider, and a key that saves a
// screenshot. Key presses can also be scripted, which is how the tests drive it. With a
// watch (`clay view --watch`), the view asks for an updated frame whenever the scripts are
// saved, redraws the surface's pieces that changed, and shows a script's error in the window.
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
  /// The surface, with colours and components, in pieces: a piece whose pointer is the
  /// previous frame's is not drawn again (an edit's update changes only some).
  std::vector<std::shared_ptr<const TriangleMesh>> pieces;
  std::shared_ptr<const Scene> scene;  ///< The model's frame; null for .vdb frames.
  /// The grids (slices of .vdb frames come from them) and metadata (component names).
  frames::Frame grids;
};

/// What a watch found when it was polled: nothing (neither set), a new version of the
/// current frame, or the error the scripts gave (the picture then stays).
struct WatchResult {
  std::optional<ViewFrame> frame;
  std::string error;    ///< As the terminal shows it: file:line:column, the line, a caret.
  std::string summary;  ///< What the update did, for the status message.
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
  /// Polled about every 20 ms with the current frame while the window is open, if set.
  std::function<WatchResult(int frame)> watch;
  /// With a watch: close after this many results (updates and errors); 0: never.
  int exitAfterUpdates = 0;
  /// With a watch: save a screenshot (as the i key does) after each result is drawn.
  bool screenshotUpdates = false;
};

/// Opens the window on frame options.firstFrame and runs until it is closed (q, e or the
/// window manager) or, with exitAfterKeys, until the scripted keys are done. frameAt(f)
/// gives frame f; its exceptions propagate. After each update a watch brings, once the
/// window has drawn it, `message` gets the summary and the wall-clock time it was drawn. Throws
/// IoError without an X display, and when a screenshot cannot be written.
void runView(const std::function<ViewFrame(int)>& frameAt, const ViewOptions& options);

}  // namespace clay::viewer
