// Exceptions the library throws. Only the CLI turns them into exit codes; the library never exits.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace segrheo {

// One problem found in a case file: where it is (file, dotted key, line) and what is wrong.
struct ConfigIssue {
  std::string file;  // path of the case file as given by the user
  std::string key;   // dotted key, e.g. "segregation.k"; empty for file-level problems
  int line = 0;      // 1-based line from yaml-cpp, 0 when unknown
  std::string message;

  [[nodiscard]] std::string to_string() const;
};

// Every violation found in a case, reported at once (validation does not stop at the first).
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(std::vector<ConfigIssue> issues);
  [[nodiscard]] const std::vector<ConfigIssue>& issues() const { return issues_; }

 private:
  std::vector<ConfigIssue> issues_;
};

// A numerical method that could not produce an answer it can vouch for.
class SolverError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace segrheo
