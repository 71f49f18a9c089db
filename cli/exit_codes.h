// SPDX-License-Identifier: Apache-2.0
// What `clay`'s exit status means; documented in `clay --help` and the README.
#pragma once

namespace clay::cli {

enum ExitCode : int {
  kExitOk = 0,
  kExitInputError = 1,     ///< The input is wrong: a script error, an invalid model or data.
  kExitUsage = 2,          ///< The command line is wrong: unknown option, bad value.
  kExitIoError = 3,        ///< A file could not be read or written.
  kExitResourceLimit = 4,  ///< Refused: the work would exceed a memory or size limit.
  kExitInternal = 70,      ///< A bug in clay (EX_SOFTWARE).
};

/// The exit-status paragraph shown at the end of `clay --help`.
inline constexpr const char* kExitStatusHelp =
    "Exit status: 0 success; 1 invalid input (script, model or data); 2 bad command line;\n"
    "3 file could not be read or written; 4 refused, over a size limit; 70 internal error.";

}  // namespace clay::cli
