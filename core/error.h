// SPDX-License-Identifier: Apache-2.0
// Typed exceptions of the Clay library. Library code throws these; only cli/ and viewer/
// catch them, print them and choose exit codes.
#pragma once

#include <stdexcept>
#include <string>

#include "core/source.h"

namespace clay {

/// Base of every error Clay throws on purpose.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A model that cannot be evaluated: a degenerate primitive, an inconsistent graph, an
/// unknown name in a programmatic query. The message names the offending part.
class ModelError : public Error {
 public:
  using Error::Error;
};

/// A file that cannot be read or written (missing, unreadable, disk full).
class IoError : public Error {
 public:
  using Error::Error;
};

/// A file whose contents are not valid input: malformed or truncated, inconsistent, or
/// holding invalid values (NaN voxels, out-of-range indices). The message names the file
/// and where in it. Distinct from IoError: the file was read, but what it holds is wrong.
class DataError : public Error {
 public:
  using Error::Error;
};

/// Work refused before it starts because it would exceed a limit (memory, voxel count).
/// The message says what to change.
class RefusedError : public Error {
 public:
  using Error::Error;
};

/// A bad request: an option value (--frames, -o, --grids, --voxel, ...) or an argument
/// that the caller chose badly. The command line's exit 2, whatever layer noticed it.
class UsageError : public Error {
 public:
  using Error::Error;
};

/// An error located in a script: `what()` is the complete diagnostic,
/// `file:line:column: message`, then the offending line and a caret under the column.
class ScriptError : public Error {
 public:
  /// `lineText` is the whole source line the location points into (without newline).
  ScriptError(SourceLocation location, std::string message, const std::string& lineText);

  const SourceLocation& location() const { return location_; }
  /// The message alone, without location or source excerpt.
  const std::string& message() const { return message_; }

 private:
  SourceLocation location_;
  std::string message_;
};

/// Runs f, turning any clay::Error it throws into a UsageError.
template <class F>
auto asUsage(F&& f) {
  try {
    return f();
  } catch (const UsageError&) {
    throw;
  } catch (const Error& e) {
    throw UsageError(e.what());
  }
}

}  // namespace clay
