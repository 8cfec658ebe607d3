// Whole-file text helpers of the unit tests that read and write files (binary mode: the bytes as
// they are).
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace segrheo::testing {

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Creates the parent folders when needed.
inline void write_text(const std::filesystem::path& path, const std::string& text) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out << text;
}

}  // namespace segrheo::testing
