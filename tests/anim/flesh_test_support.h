// SPDX-License-Identifier: Apache-2.0
// Shared scenes of the flesh tests.
#pragma once

#include <string>

#include "core/scene.h"
#include "tests/core/test_support.h"

namespace clay::test {

/// One sphere, POV 4 1 at iso 0.5, centred at `at` (a script vector, "(x,y,z)").
inline Scene loneSphere(const std::string& at = "(0,0,0)") {
  return sceneFromText(
      "iso 0.5\n"
      "object Ball\n"
      "  component ball r (0,0,0)\n"
      "    point (0,0,0) POV 4 1\n"
      "    blend SUM\n"
      "  joint ball\n"
      "  anchor ball " +
      at + "\nend\n");
}

}  // namespace clay::test
