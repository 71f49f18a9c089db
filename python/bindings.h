// SPDX-License-Identifier: Apache-2.0
// The `clay._core` extension module (nanobind): each file binds one concept over Clay's own
// libraries, the same ones the clay command runs. python/clay/ is the package around it.
#pragma once

#include <nanobind/nanobind.h>

#include <exception>
#include <memory>

#include "cli/run.h"
#include "core/scene.h"

namespace clay::python {

namespace nb = nanobind;

/// Errors (errors.cpp): clay.Error and its subclasses are Python classes (clay/errors.py)
/// registered by clay/__init__.py; C++ exceptions become them with the CLI's messages.
void bindErrors(nb::module_& m);
/// Sets the Python error for a failed run or a thrown Clay exception: the clay.Error
/// subclass for its exit status (clay.ScriptError with path, line and column), str() the
/// CLI's message. Precondition: the GIL is held.
void setPythonError(const cli::RunError& error);

/// Scene, Component, Primitives, load_model (scene_bindings.cpp).
void bindScene(nb::module_& m);
/// Wraps a scene for Python (shared, immutable).
nb::object wrapScene(std::shared_ptr<const Scene> scene);
/// The scene of a `model` argument: a clay.Scene's own, or a modelling script's at a path
/// (str or os.PathLike) loaded as load_model does. Precondition: the GIL is held.
std::shared_ptr<const Scene> sceneArgument(nb::handle model);

/// Animation and MotionCache (animation_bindings.cpp).
void bindAnimation(nb::module_& m);

/// read_vdb_header (vdb_bindings.cpp).
void bindVdb(nb::module_& m);

/// run (the clay command line in-process), commands (its options), FramePattern
/// (run_bindings.cpp).
void bindRun(nb::module_& m);

/// clay._core.file_number, temporary_stem, EXIT_STATUS, FRAME_PROGRESS_PATTERN, GRIDS,
/// METADATA_KEYS.
void bindVocabulary(nb::module_& m);

}  // namespace clay::python
