// StagedOutput: a run's output directory is complete or absent. A commit moves the staged files in
// with the summary last, replaces the previous run's files and folders of the same names, leaves
// the user's other files alone, and a commit that fails half way leaves no summary beside stale
// files; an uncommitted run leaves the directory as it was.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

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

TEST_F(StagedOutputTest, CommitReplacesTheRunsFilesAndLeavesOthersAlone) {
  const fs::path dir = root_ / "out";
  write_text(dir / "profile.csv", "old profile");
  write_text(dir / "summary.yaml", "old summary");
  write_text(dir / "snapshots" / "old.lammpstrj", "old snapshot");
  write_text(dir / "notes.txt", "the user's");
  {
    StagedOutput out(dir);
    EXPECT_TRUE(fs::is_directory(root_ / "out.incomplete"));
    out.write("profile.csv", "new profile");
    out.write("summary.yaml", "new summary");
    write_text(out.staged("snapshots") / "new.lammpstrj", "new snapshot");
    EXPECT_EQ(read_text(dir / "summary.yaml"), "old summary");  // nothing moved before commit
    out.commit();
  }
  EXPECT_EQ(read_text(dir / "profile.csv"), "new profile");
  EXPECT_EQ(read_text(dir / "summary.yaml"), "new summary");
  EXPECT_TRUE(fs::exists(dir / "snapshots" / "new.lammpstrj"));
  EXPECT_FALSE(fs::exists(dir / "snapshots" / "old.lammpstrj"));  // the folder replaced whole
  EXPECT_EQ(read_text(dir / "notes.txt"), "the user's");
  EXPECT_FALSE(fs::exists(root_ / "out.incomplete"));
}

TEST_F(StagedOutputTest, AnUncommittedRunLeavesTheDirectoryAsItWas) {
  const fs::path dir = root_ / "out";
  write_text(dir / "summary.yaml", "old summary");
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

// A move that fails (here: a staged file whose name is a non-empty folder in the target) stops
// the commit. The previous calibration.yaml is gone by then, so no summary vouches for the mixed
// files; the staged files stay for another try.
TEST_F(StagedOutputTest, AFailedCommitLeavesNoStaleSummary) {
  const fs::path dir = root_ / "cal";
  write_text(dir / "calibration.yaml", "old calibration");
  write_text(dir / "points.csv" / "in the way", "a folder where a file goes");
  StagedOutput out(dir, Staging::keep);
  out.write("points.csv", "new points");
  out.write("calibration.yaml", "new calibration");
  EXPECT_THROW(out.commit(), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir / "calibration.yaml"));
  EXPECT_EQ(read_text(root_ / "cal.incomplete" / "calibration.yaml"), "new calibration");
}

}  // namespace
}  // namespace segrheo
