// SPDX-License-Identifier: Apache-2.0
// `clay`: the command line of the Clay pipeline. Data goes to stdout; diagnostics to
// stderr; the exit status says what happened (cli/exit_codes.h). The commands themselves
// live in the clay_cli library (cli/run.h), which the Python module runs in-process too.
#include <csignal>
#include <string>
#include <vector>

#include "cli/run.h"

int main(int argc, char** argv) {
  // Past a file-size limit (ulimit -f, as batch systems set) a write fails with EFBIG, like
  // a full disk: exit 3 naming the file, its temporary removed, instead of death by SIGXFSZ.
  std::signal(SIGXFSZ, SIG_IGN);
  return clay::cli::runClay(std::vector<std::string>(argv + 1, argv + argc));
}
