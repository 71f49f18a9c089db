// SPDX-License-Identifier: Apache-2.0
#include "frames/vocabulary.h"

namespace clay::frames {

const GridSpec* findGrid(std::string_view name) {
  for (const GridSpec& g : kGrids) {
    if (name == g.name) return &g;
  }
  return nullptr;
}

}  // namespace clay::frames
