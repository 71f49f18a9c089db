// SPDX-License-Identifier: Apache-2.0
// Output files go where their names say, directories included.
#pragma once

#include <string>

namespace clay::io {

/// Creates the directories the file `path` will go in (nothing for a bare name). A failure
/// is not reported here: it shows when the file itself is written.
void createParentDirectories(const std::string& path);

/// Makes the directories of the output `path` and checks that a file can be made there,
/// before any work: a command that would fail to write after minutes of work fails at
/// once. Throws IoError "cannot write PATH: REASON" otherwise. "-" (stdout) and existing
/// devices pass.
void prepareOutput(const std::string& path);

}  // namespace clay::io
