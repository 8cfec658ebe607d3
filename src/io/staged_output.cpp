#include "segrheo/io/staged_output.hpp"

#include <algorithm>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "segrheo/io/text_file.hpp"

namespace segrheo {

namespace fs = std::filesystem;

namespace {

// Names the directory's entries, written by commit(): what is listed there is segrheo's to
// replace; anything else in the directory is somebody else's and is never removed.
constexpr const char* kMarker = ".segrheo-output";

fs::path sibling(const fs::path& directory, const char* suffix) {
  fs::path p = directory;
  p += suffix;
  return p;
}

// Entries of `directory` that the marker of its last commit does not list (all of them when it
// has no marker).
std::vector<std::string> foreign_entries(const fs::path& directory) {
  std::vector<std::string> ours, foreign;
  std::ifstream marker(directory / kMarker);
  std::string line;
  std::getline(marker, line);  // the header line
  while (std::getline(marker, line))
    if (!line.empty()) ours.push_back(line);
  for (const auto& entry : fs::directory_iterator(directory)) {
    const std::string name = entry.path().filename().string();
    if (name != kMarker && std::find(ours.begin(), ours.end(), name) == ours.end())
      foreign.push_back(name);
  }
  std::sort(foreign.begin(), foreign.end());
  return foreign;
}

// The previous output while a commit replaces it; a name of segrheo's own, and only removed or
// put back when it is a segrheo output (marked, or empty).
fs::path aside(const fs::path& directory) { return sibling(directory, ".segrheo-old"); }

bool marked_or_empty(const fs::path& directory) {
  std::error_code ec;
  return fs::is_directory(directory, ec) &&
         (fs::exists(directory / kMarker, ec) || fs::is_empty(directory, ec));
}

}  // namespace

StagedOutput::StagedOutput(fs::path directory, Staging mode)
    : lock_(std::make_unique<OutputLock>(directory)),
      directory_(std::move(directory)),
      mode_(mode) {
  if (directory_.filename().empty()) directory_ = directory_.parent_path();
  const std::string leaf = directory_.filename().string();
  if (leaf.empty() || leaf == "." || leaf == "..")
    throw std::runtime_error("output directory '" + directory_.string() +
                             "': name a directory of its own (a finished run replaces it whole)");
  staging_ = sibling(directory_, ".incomplete");
  std::error_code ec;
  // A commit stopped between its renames: the previous output waits beside the directory.
  const fs::path old = aside(directory_);
  if (marked_or_empty(old)) {
    if (fs::exists(directory_, ec))
      fs::remove_all(old, ec);  // stopped after the new output was in place
    else
      fs::rename(old, directory_, ec);  // stopped before: the previous output comes back
  }
  // A run replaces its directory whole, so it must not hold anything segrheo did not write.
  if (fs::is_directory(directory_, ec)) {
    const auto foreign = foreign_entries(directory_);
    if (!foreign.empty()) {
      std::string names;
      for (std::size_t k = 0; k < foreign.size() && k < 5; ++k)
        names += (names.empty() ? "" : ", ") + foreign[k];
      if (foreign.size() > 5) names += ", ... (" + std::to_string(foreign.size()) + " in all)";
      throw std::runtime_error(
          "output directory " + directory_.string() + " holds files segrheo did not write (" +
          names +
          "); a finished run replaces the directory whole, so move them, remove the "
          "directory, or choose another --out");
    }
  } else if (fs::exists(directory_, ec)) {
    throw std::runtime_error("output directory " + directory_.string() +
                             " exists and is not a directory");
  }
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
  write_text_file(staged(name), text);
}

void StagedOutput::commit() {
  // The marker lists what this run wrote, for the next run into the directory.
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(staging_))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  std::string marker = "written by segrheo; a later run replaces these entries:\n";
  for (const auto& n : names) marker += n + "\n";
  write(kMarker, marker);

  // Old moved aside, new moved in, old removed: the directory holds one run's files at every
  // moment (between the renames it is absent, and the constructor of the next run puts the
  // previous output back from <dir>.old).
  std::error_code ec;
  const fs::path old = aside(directory_);
  if (fs::exists(old, ec)) {
    if (!marked_or_empty(old))
      throw std::runtime_error(old.string() +
                               " is in the way and is not a segrheo output; this "
                               "run's output stays in " +
                               staging_.string());
    fs::remove_all(old, ec);
  }
  const bool replacing = fs::exists(directory_, ec);
  if (replacing && !foreign_entries(directory_).empty())  // added while this run ran
    throw std::runtime_error("output directory " + directory_.string() +
                             " now holds files segrheo did not write; this run's output stays "
                             "in " +
                             staging_.string());
  if (replacing) {
    fs::rename(directory_, old, ec);
    if (ec)
      throw std::runtime_error("cannot move the previous output " + directory_.string() +
                               " aside: " + ec.message());
  }
  if (directory_.has_parent_path()) fs::create_directories(directory_.parent_path(), ec);
  fs::rename(staging_, directory_, ec);
  if (ec) {
    const std::string why = ec.message();
    if (replacing) fs::rename(old, directory_, ec);
    throw std::runtime_error("cannot move " + staging_.string() + " to " + directory_.string() +
                             ": " + why);
  }
  if (replacing) fs::remove_all(old, ec);
  committed_ = true;
}

}  // namespace segrheo
