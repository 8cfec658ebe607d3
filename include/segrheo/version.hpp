// The program's version and the source commit it was built from (git describe, with "-dirty"
// for uncommitted changes; "unknown" outside a git checkout), for --version and the provenance
// lines of every output file.
#pragma once

#include <string>

namespace segrheo {

const char* version();
const char* source_commit();

// "segrheo 0.1.0 (commit 3271354abcde)", for the header comments of output files.
inline std::string provenance() {
  return std::string("segrheo ") + version() + " (commit " + source_commit() + ")";
}

}  // namespace segrheo
