// SPDX-License-Identifier: Apache-2.0
#include "viewer/view_keys.h"

namespace clay::viewer {

std::string viewKeyHelp() {
  return "Right/n, Left/b, Home, End: frames   p: primitives   f: flesh   k: slice plane   "
         "x/y/z: slice normal   c: cutaway\ni: screenshot   mouse: rotate (left), pan (middle), "
         "zoom "
         "(right, wheel); drag the plane's arrow or outline to move the slice   q: quit";
}

}  // namespace clay::viewer
