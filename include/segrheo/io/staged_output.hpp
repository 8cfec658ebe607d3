// StagedOutput: an output directory that is complete or absent. Files are written into a sibling
// staging directory "<dir>.incomplete"; commit() moves each into <dir> (replacing earlier versions
// of the same files, leaving any other files there alone) and removes the staging directory.
// Destroyed without commit(), it removes the staging directory: a failed run leaves <dir> as it
// was.
//
// A reused <dir> cannot be replaced in one rename without deleting the user's other files, so the
// set is marked instead: the summary file (summary.yaml of `run`, calibration.yaml of
// `calibrate`, comparison.yaml and fit.yaml of `compare` and `fit`) says the files beside it belong
// to it. commit() first removes the previous run's summary, then moves the other files, and the new
// summary last: a commit that stops half way (killed, a failed move) leaves files without a
// summary, never a summary with stale files.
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
