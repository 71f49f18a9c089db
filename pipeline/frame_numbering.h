// SPDX-License-Identifier: Apache-2.0
// A frame's two numbers, kept apart: the animation's frame t (what the animation script and
// the motion cache count) and the file number t + K under a --frame-offset K (what names
// the file and its `frame` metadata; 1001 is the studio convention). One rule, here; the
// Python package asks it through clay._core.file_number.
#pragma once

namespace clay::pipeline {

/// The file number of animation frame `animationFrame` under `frameOffset`. Throws
/// UsageError naming --frame-offset when the sum does not fit an int.
int fileNumber(int animationFrame, int frameOffset);

}  // namespace clay::pipeline
