// Files written whole (internal to src/dem): the content goes to PATH.tmp, which is renamed to
// PATH only once it is complete and closed, so a reader (or a run killed while writing) never
// sees half a file. rename() within one directory replaces the old file atomically on POSIX.
#pragma once

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

namespace segrheo::dem::detail {

// Calls write(std::ostream&) on PATH.tmp, then renames it to PATH; std::runtime_error (prefixed
// with `what`) when the file cannot be opened, written or renamed.
template <class Write>
void write_whole_file(const std::string& path, const std::string& what, Write&& write) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::trunc);
    if (!out) throw std::runtime_error(what + ": cannot open " + temporary);
    write(out);
    out.close();
    if (!out) throw std::runtime_error(what + ": write failed: " + temporary);
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    throw std::runtime_error(what + ": cannot rename " + temporary + " to " + path);
  }
}

}  // namespace segrheo::dem::detail
