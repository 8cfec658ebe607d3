// StagedOutput: a run's output directory is complete or absent and holds one run's files. A
// commit replaces the previous output whole; a directory holding files segrheo did not write is
// refused before the run; a commit stopped between its renames is repaired by the next run; an
// uncommitted run leaves the directory as it was.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "segrheo/io/staged_output.hpp"
#include "test_files.hpp"

namespace fs = std::filesystem;

namespace segrheo {
namespace {

using testing::read_text;
using testing::write_text;

class StagedOutputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("segrheo_test_staged_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }
  fs::path root_;
};

TEST_F(StagedOutputTest, ASecondWriterOfTheSameDirectoryIsRefusedByName) {
  // Two runs given the same --out used to share the staging directory (one summary beside the
  // other's profile). flock(2) locks conflict between open files even within one process, so
  // a second StagedOutput here stands for a second process.
  const fs::path dir = root_ / "out";
  {
    StagedOutput first(dir);
    first.write("profile.csv", "first");
    EXPECT_TRUE(fs::exists(root_ / "out.lock"));
    EXPECT_EQ(read_text(root_ / "out.lock"), std::to_string(::getpid()) + "\n");
    try {
      StagedOutput second(dir);
      ADD_FAILURE() << "a second writer got the directory";
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("is in use by process " + std::to_string(::getpid())), std::string::npos)
          << what;
    }
    // The refused writer left the first one's files alone.
    EXPECT_EQ(read_text(first.staged("profile.csv")), "first");
    first.commit();
  }
  EXPECT_FALSE(fs::exists(root_ / "out.lock"));  // a finished run leaves no lock file
  StagedOutput third(dir, Staging::keep);        // and the directory is free again
  EXPECT_EQ(read_text(dir / "profile.csv"), "first");
}

// Writes a complete output of one run into `dir` through StagedOutput (so that it carries the
// marker of segrheo's own files).
void committed_run(const fs::path& dir,
                   const std::vector<std::pair<std::string, std::string>>& files) {
  StagedOutput out(dir);
  for (const auto& [name, text] : files) {
    fs::create_directories(out.staged(name).parent_path());
    write_text(out.staged(name), text);
  }
  out.commit();
}

TEST_F(StagedOutputTest, CommitReplacesTheDirectoryWhole) {
  // A transient run's output, then a closed-form run's into the same directory: none of the
  // transient's files may stay beside the new summary.
  const fs::path dir = root_ / "out";
  committed_run(dir, {{"profile.csv", "old profile"},
                      {"summary.yaml", "old summary"},
                      {"timeseries.csv", "old series"},
                      {"snapshots/t_100.csv", "old snapshot"}});
  EXPECT_TRUE(fs::exists(dir / "timeseries.csv"));
  {
    StagedOutput out(dir);
    EXPECT_TRUE(fs::is_directory(root_ / "out.incomplete"));
    out.write("profile.csv", "new profile");
    out.write("summary.yaml", "new summary");
    EXPECT_EQ(read_text(dir / "summary.yaml"), "old summary");  // nothing moved before commit
    out.commit();
  }
  EXPECT_EQ(read_text(dir / "profile.csv"), "new profile");
  EXPECT_EQ(read_text(dir / "summary.yaml"), "new summary");
  EXPECT_FALSE(fs::exists(dir / "timeseries.csv"));
  EXPECT_FALSE(fs::exists(dir / "snapshots"));
  EXPECT_FALSE(fs::exists(root_ / "out.incomplete"));
  EXPECT_FALSE(fs::exists(root_ / "out.segrheo-old"));
}

TEST_F(StagedOutputTest, ADirectoryHoldingSomebodyElsesFilesIsRefusedBeforeTheRun) {
  // Never ours: a user's folder, or a folder of an older segrheo without the marker.
  const fs::path theirs = root_ / "theirs";
  write_text(theirs / "notes.txt", "the user's");
  write_text(theirs / "summary.yaml", "some summary");
  try {
    StagedOutput out(theirs);
    ADD_FAILURE() << "a directory of somebody else's files was taken";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("holds files segrheo did not write (notes.txt, summary.yaml)"),
              std::string::npos)
        << what;
  }
  EXPECT_EQ(read_text(theirs / "notes.txt"), "the user's");
  EXPECT_FALSE(fs::exists(root_ / "theirs.incomplete"));
  // Ours, with a file added since (a LAMMPS run's log in an exported directory): refused too.
  const fs::path ours = root_ / "ours";
  committed_run(ours, {{"in.segrheo", "input"}});
  write_text(ours / "log.lammps", "LAMMPS");
  EXPECT_THROW(StagedOutput{ours}, std::runtime_error);
  EXPECT_EQ(read_text(ours / "log.lammps"), "LAMMPS");
  // Not a name of its own: "." would be replaced with the working directory's files.
  EXPECT_THROW(StagedOutput{root_ / "."}, std::runtime_error);
}

TEST_F(StagedOutputTest, ACommitStoppedBetweenItsRenamesIsRepairedByTheNextRun) {
  const fs::path dir = root_ / "out";
  committed_run(dir, {{"summary.yaml", "previous"}});
  // Killed after moving the previous output aside and before moving the new one in.
  fs::rename(dir, root_ / "out.segrheo-old");
  { StagedOutput next(dir); }  // not committed
  EXPECT_EQ(read_text(dir / "summary.yaml"), "previous");
  EXPECT_FALSE(fs::exists(root_ / "out.segrheo-old"));
  // Killed after the new output was in place, before the old one was removed.
  committed_run(root_ / "older", {{"summary.yaml", "older"}});
  fs::rename(root_ / "older", root_ / "out.segrheo-old");
  { StagedOutput next(dir); }
  EXPECT_EQ(read_text(dir / "summary.yaml"), "previous");
  EXPECT_FALSE(fs::exists(root_ / "out.segrheo-old"));
  // A folder of that name that is not a segrheo output is nobody's to remove: left alone, and
  // a commit that would need the name refuses.
  write_text(root_ / "out.segrheo-old" / "mine.txt", "the user's");
  {
    StagedOutput next(dir);
    next.write("summary.yaml", "next");
    EXPECT_THROW(next.commit(), std::runtime_error);
  }
  EXPECT_EQ(read_text(root_ / "out.segrheo-old" / "mine.txt"), "the user's");
  EXPECT_EQ(read_text(dir / "summary.yaml"), "previous");
}

TEST_F(StagedOutputTest, AnUncommittedRunLeavesTheDirectoryAsItWas) {
  const fs::path dir = root_ / "out";
  committed_run(dir, {{"summary.yaml", "old summary"}});
  {
    StagedOutput out(dir);
    out.write("summary.yaml", "new summary");
  }
  EXPECT_EQ(read_text(dir / "summary.yaml"), "old summary");
  EXPECT_FALSE(fs::exists(root_ / "out.incomplete"));
  {
    StagedOutput kept(root_ / "long", Staging::keep);
    kept.write("checkpoint.bin", "state");
  }
  EXPECT_TRUE(fs::exists(root_ / "long.incomplete" / "checkpoint.bin"));  // for --resume
  EXPECT_FALSE(fs::exists(root_ / "long"));
}

}  // namespace
}  // namespace segrheo
