// SPDX-License-Identifier: Apache-2.0
// Preconditions and invariants. A failed check is a bug in Clay, not bad input: it throws
// InternalError, which the command line reports with the file and line as an internal error
// (exit 70) rather than as invalid input (exit 1).
#pragma once

#include <stdexcept>
#include <string>

namespace clay {

/// A broken precondition or invariant. Deliberately not a clay::Error: nothing that handles
/// bad input may swallow it.
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

namespace detail {
[[noreturn]] void checkFailed(const char* condition, const char* file, int line,
                              const std::string& message);
}  // namespace detail

}  // namespace clay

/// Checks a precondition or invariant; throws clay::InternalError with file:line if false.
#define CLAY_CHECK(condition)                                                   \
  ((condition) ? static_cast<void>(0)                                          \
               : ::clay::detail::checkFailed(#condition, __FILE__, __LINE__, {}))
/// CLAY_CHECK with a message saying what was expected.
#define CLAY_CHECK_MSG(condition, message)                                      \
  ((condition) ? static_cast<void>(0)                                          \
               : ::clay::detail::checkFailed(#condition, __FILE__, __LINE__, (message)))
