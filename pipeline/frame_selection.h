// SPDX-License-Identifier: Apache-2.0
// A `--frames` value: which frames of an input a command works on.
#pragma once

#include <optional>
#include <string>

#include "anim/frame_source.h"

namespace clay::pipeline {

using anim::FrameRange;

/// A `--frames` value, parsed once: "A-B", "N", or nothing given.
class FrameSelection {
 public:
  /// Parses `text` ("" for none). Throws UsageError naming --frames for bad syntax or a
  /// backwards range.
  explicit FrameSelection(std::string text = "");
  bool given() const { return range_.has_value(); }
  /// The range given, or nullopt.
  const std::optional<FrameRange>& range() const { return range_; }
  /// The range given, checked to lie in `available`; `available` itself when none was
  /// given. Throws UsageError naming --frames and the available frames.
  FrameRange within(const FrameRange& available) const;

 private:
  std::string text_;
  std::optional<FrameRange> range_;
};

}  // namespace clay::pipeline
