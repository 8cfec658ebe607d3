// StagedOutput: an output directory that is complete or absent, and holds one run's files. Files
// are written into a sibling staging directory "<dir>.incomplete"; commit() replaces <dir> whole:
// the previous output is moved aside to "<dir>.segrheo-old", the staging directory is renamed to
// <dir>, and the old one removed. A commit stopped between the renames is repaired by the next
// run's constructor (the previous output comes back). Destroyed without commit(), it
// removes the staging directory: a failed run leaves <dir> as it was.
//
// Nothing of anybody else is lost: commit() writes a marker (.segrheo-output) naming the entries
// it moved in, and a directory holding anything the marker does not list (a user's notes, a
// LAMMPS run's dumps, an output of a segrheo older than the marker) is refused at construction,
// before any work, with the names of those files.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "segrheo/io/output_lock.hpp"

namespace segrheo {

// discard: a staging directory left by a killed run is removed at construction, and this run's
//   is removed if it is destroyed without commit() (a short run is simply run again);
// keep: both are kept, so that a long run (DEM calibration) can resume from what it staged.
enum class Staging { discard, keep };

class StagedOutput {
 public:
  // Takes the directory's OutputLock first (held until destruction). Throws std::runtime_error
  // when another process is writing the directory, or the staging directory cannot be created.
  explicit StagedOutput(std::filesystem::path directory, Staging mode = Staging::discard);
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;
  ~StagedOutput();

  // Where to write file `name` before commit.
  [[nodiscard]] std::filesystem::path staged(const std::string& name) const;
  [[nodiscard]] const std::filesystem::path& directory() const { return directory_; }
  [[nodiscard]] const std::filesystem::path& staging() const { return staging_; }
  // Writes `text` whole to staged(name) (through name.tmp and a rename, so a reader or a resumed
  // run never sees half a file); throws std::runtime_error on failure.
  void write(const std::string& name, const std::string& text) const;
  void commit();

 private:
  std::unique_ptr<OutputLock> lock_;
  std::filesystem::path directory_;
  std::filesystem::path staging_;
  Staging mode_;
  bool committed_ = false;
};

}  // namespace segrheo
