#include "segrheo/io/staged_output.hpp"

#include <algorithm>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace segrheo {

namespace fs = std::filesystem;

StagedOutput::StagedOutput(fs::path directory, Staging mode)
    : lock_(std::make_unique<OutputLock>(directory)),
      directory_(std::move(directory)),
      mode_(mode) {
  if (directory_.filename().empty()) directory_ = directory_.parent_path();
  staging_ = directory_;
  staging_ += ".incomplete";
  std::error_code ec;
  if (mode_ == Staging::discard) fs::remove_all(staging_, ec);  // left by a run that was killed
  fs::create_directories(staging_, ec);
  if (ec)
    throw std::runtime_error("cannot create output directory " + staging_.string() + ": " +
                             ec.message());
}

StagedOutput::~StagedOutput() {
  if (!committed_ && mode_ == Staging::discard) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
}

fs::path StagedOutput::staged(const std::string& name) const { return staging_ / name; }

void StagedOutput::write(const std::string& name, const std::string& text) const {
  fs::path temporary = staged(name);
  temporary += ".tmp";
  std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  std::error_code ec;
  if (out) fs::rename(temporary, staged(name), ec);
  if (!out || ec) throw std::runtime_error("cannot write " + staged(name).string());
}

void StagedOutput::commit() {
  std::error_code ec;
  fs::create_directories(directory_, ec);
  if (ec)
    throw std::runtime_error("cannot create output directory " + directory_.string() + ": " +
                             ec.message());
  // The summary moves last: its presence marks a complete set. The previous one goes first.
  const auto is_summary = [](const fs::path& f) {
    const auto name = f.filename();
    return name == "summary.yaml" || name == "calibration.yaml" || name == "comparison.yaml" ||
           name == "fit.yaml";
  };
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(staging_)) files.push_back(entry.path());
  std::stable_partition(files.begin(), files.end(),
                        [&](const fs::path& f) { return !is_summary(f); });
  for (const auto& file : files) {
    if (!is_summary(file)) continue;
    fs::remove(directory_ / file.filename(), ec);
    if (ec)
      throw std::runtime_error("cannot replace " + (directory_ / file.filename()).string() + ": " +
                               ec.message());
  }
  for (const auto& file : files) {
    // A folder of ours (snapshots/) replaces the previous run's whole, so that no stale
    // snapshot survives next to new ones.
    const fs::path target = directory_ / file.filename();
    if (fs::is_directory(file) && fs::is_directory(target)) fs::remove_all(target, ec);
    fs::rename(file, target, ec);
    if (ec)
      throw std::runtime_error("cannot move " + file.string() + " into " + directory_.string() +
                               ": " + ec.message());
  }
  fs::remove_all(staging_, ec);
  committed_ = true;
}

}  // namespace segrheo
