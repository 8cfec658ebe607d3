// StagedOutput: an output directory that is complete or absent. Files are written into a sibling
// staging directory "<dir>.incomplete"; commit() moves each into <dir> (replacing earlier versions
// of the same files, leaving any other files there alone) and removes the staging directory.
// Destroyed without commit(), it removes the staging directory: a failed run leaves <dir> as it
// was.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace segrheo {

class StagedOutput {
 public:
  explicit StagedOutput(std::filesystem::path directory);  // throws std::runtime_error
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;
  ~StagedOutput();

  // Where to write file `name` before commit.
  [[nodiscard]] std::filesystem::path staged(const std::string& name) const;
  [[nodiscard]] const std::filesystem::path& directory() const { return directory_; }
  // Writes `text` whole to staged(name); throws std::runtime_error on failure.
  void write(const std::string& name, const std::string& text) const;
  void commit();

 private:
  std::filesystem::path directory_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

}  // namespace segrheo
