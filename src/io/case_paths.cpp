#include "segrheo/io/case_paths.hpp"

#include <filesystem>

namespace segrheo {

std::string case_relative_path(const std::string& case_source, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute()) return p.lexically_normal().string();
  const auto resolved = (std::filesystem::path(case_source).parent_path() / p).lexically_normal();
  return resolved.empty() ? std::string(".") : resolved.string();
}

}  // namespace segrheo
