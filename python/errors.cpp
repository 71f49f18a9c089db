// SPDX-License-Identifier: Apache-2.0
// C++ exceptions as clay.Error subclasses. The classes are Python (clay/errors.py, so they
// subclass OSError and carry docstrings naturally); clay/__init__.py hands them over with
// _register_errors. The exit status decides the class, by the CLI's own rule
// (cli::describeError), so a Python user sees exactly the CLI's message.
#include <nanobind/stl/string.h>

#include <map>
#include <new>
#include <string>

#include "cli/exit_codes.h"
#include "core/check.h"
#include "core/error.h"
#include "python/bindings.h"

using namespace nanobind::literals;

namespace clay::python {
namespace {

// Owned forever: the classes must outlive every exception raised, even at interpreter exit.
std::map<int, PyObject*> errorClasses;  // exit status -> class
PyObject* scriptErrorClass = nullptr;

void registerErrors(nb::dict classes) {
  auto keep = [](nb::handle h) {
    h.inc_ref();
    return h.ptr();
  };
  errorClasses[cli::kExitInputError] = keep(classes["InputError"]);
  errorClasses[cli::kExitUsage] = keep(classes["UsageError"]);
  errorClasses[cli::kExitIoError] = keep(classes["IoError"]);
  errorClasses[cli::kExitResourceLimit] = keep(classes["RefusedError"]);
  errorClasses[cli::kExitInternal] = keep(classes["InternalError"]);
  scriptErrorClass = keep(classes["ScriptError"]);
}

}  // namespace

void setPythonError(const cli::RunError& error) {
  const auto it = errorClasses.find(error.exitCode);
  if (it == errorClasses.end()) {
    PyErr_SetString(PyExc_RuntimeError, error.text.c_str());
    return;
  }
  PyObject* cls = it->second;
  nb::dict extra;
  try {
    if (error.cause) std::rethrow_exception(error.cause);
  } catch (const ScriptError& e) {
    cls = scriptErrorClass;
    extra["path"] = e.location().file;
    extra["line"] = e.location().line;
    extra["column"] = e.location().column;
  } catch (...) {
  }
  nb::object exc = nb::handle(cls)(error.text, "message"_a = error.message,
                                   "exit_code"_a = error.exitCode, **extra);
  PyErr_SetObject(cls, exc.ptr());
}

void bindErrors(nb::module_& m) {
  m.def("_register_errors", &registerErrors, nb::arg("classes"),
        "Called once by clay/__init__.py with the exception classes of clay.errors.");
  nb::register_exception_translator([](const std::exception_ptr& p, void*) {
    try {
      std::rethrow_exception(p);
    } catch (const Error&) {
      setPythonError(cli::describeError(p, ""));
    } catch (const InternalError&) {
      setPythonError(cli::describeError(p, ""));
    } catch (const std::bad_alloc&) {
      setPythonError(cli::describeError(p, ""));
    }
  });
}

}  // namespace clay::python
