// OutputLock: one process at a time writes an output directory. The lock is flock(2) on the
// sibling file "<dir>.lock", which holds the owner's process id; a second run of the same output
// gets "output directory <dir> is in use by process N" instead of sharing its staging directory.
// The lock goes with the process (a killed run leaves no lock behind, only the file, which the
// next run takes over); a finished run removes the file. The owner unlinks it before releasing,
// so a process that opened the old file re-checks after locking that the path still names the
// file it locked, and takes the new one if not.
#pragma once

#include <filesystem>

namespace segrheo {

class OutputLock {
 public:
  // Throws std::runtime_error when another process holds the lock, or the file cannot be made.
  explicit OutputLock(const std::filesystem::path& directory);
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  ~OutputLock();

  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

}  // namespace segrheo
