// SPDX-License-Identifier: Apache-2.0
#include "pipeline/frame_selection.h"

#include <fmt/format.h>

#include <cstdio>

#include "core/error.h"

namespace clay::pipeline {

FrameSelection::FrameSelection(std::string text) : text_(std::move(text)) {
  if (text_.empty()) return;
  int a = 0, b = 0;
  char dash = 0, extra = 0;
  const int n = std::sscanf(text_.c_str(), "%d%c%d%c", &a, &dash, &b, &extra);
  FrameRange r;
  if (n == 1) {
    r = {a, a};
  } else if (n == 3 && dash == '-') {
    r = {a, b};
  } else {
    throw UsageError(
        fmt::format("--frames '{}': expected A-B (e.g. 1-48) or one frame number", text_));
  }
  if (r.last < r.first) throw UsageError(fmt::format("--frames {}: the range is backwards", text_));
  range_ = r;
}

FrameRange FrameSelection::within(const FrameRange& available) const {
  if (!range_) return available;
  if (!available.contains(range_->first) || !available.contains(range_->last)) {
    throw UsageError(fmt::format("--frames {}: the input has frames {} to {}", text_,
                                 available.first, available.last));
  }
  return *range_;
}

}  // namespace clay::pipeline
