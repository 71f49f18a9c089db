// SPDX-License-Identifier: Apache-2.0
// NB_MODULE for `clay._core`; python/clay/__init__.py re-exports what users call.
#include "python/bindings.h"

NB_MODULE(_core, m) {
  m.doc() =
      "Clay's C++ libraries for Python: scenes and their ABC field, animations, motion caches, "
      "and the clay command line run in-process. Import the `clay` package, not this module.";
  m.attr("__version__") = CLAY_VERSION;
  clay::python::bindErrors(m);
  clay::python::bindScene(m);
  clay::python::bindAnimation(m);
  clay::python::bindRun(m);
  clay::python::bindVdb(m);
  clay::python::bindVocabulary(m);
}
