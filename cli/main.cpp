// SPDX-License-Identifier: Apache-2.0
// `clay`: the command line of the Clay pipeline. Data goes to stdout; diagnostics to
// stderr; the exit status says what happened (cli/exit_codes.h). The commands themselves
// live in the clay_cli library (cli/run.h), which the Python module runs in-process too.
#include <string>
#include <vector>

#include "cli/run.h"

int main(int argc, char** argv) {
  return clay::cli::runClay(std::vector<std::string>(argv + 1, argv + argc));
}
