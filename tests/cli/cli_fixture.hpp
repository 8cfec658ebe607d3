// What the CLI tests share: the segrheo executable run through the shell (std::system) inside a
// fresh directory under the system temp directory, with its exit status, stdout and stderr.
#pragma once

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace segrheo_cli_test {

namespace fs = std::filesystem;

inline const fs::path kCli = SEGRHEO_CLI;
inline const fs::path kCases = fs::path(SEGRHEO_SOURCE_DIR) / "cases";

inline std::string quote(const std::string& s) {
  std::string out = "'";
  for (char ch : s) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return out + "'";
}

inline std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << path;
}

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Names of the entries of `dir`, sorted.
inline std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

inline std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : ", ") + w;
  return "[" + out + "]";
}

inline std::optional<fs::path> gnuplot_on_path() {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return std::nullopt;
  std::istringstream dirs(path);
  for (std::string dir; std::getline(dirs, dir, ':');) {
    if (dir.empty()) continue;
    const fs::path candidate = fs::path(dir) / "gnuplot";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return std::nullopt;
}

struct Result {
  int status = -1;  // exit status; -1 when the program did not exit normally
  std::string out, err;
};

// A fresh working directory, and a separate one for captured stdout/stderr (so that the working
// directory holds only what the program and the test put there).
class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    const fs::path base = fs::temp_directory_path();
    for (int i = 0;; ++i) {
      root_ = base / ("segrheo_test_cli_" + std::to_string(::getpid()) + "_" + name + "_" +
                      std::to_string(i));
      if (fs::create_directory(root_)) break;
    }
    work_ = root_ / "work";
    fs::create_directory(work_);
    fs::create_directory(root_ / "capture");
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }

  // Runs `segrheo ARGS` in work(); `env` (e.g. "PATH=/nonexistent") goes through env(1).
  Result segrheo(const std::string& args, const std::string& env = "") const {
    const fs::path out = root_ / "capture" / "stdout";
    const fs::path err = root_ / "capture" / "stderr";
    std::string command = "cd " + quote(work_.string()) + " && ";
    if (!env.empty()) command += "env " + env + " ";
    command += quote(kCli.string()) + " " + args + " >" + quote(out.string()) + " 2>" +
               quote(err.string()) + " </dev/null";
    const int raw = std::system(command.c_str());
    Result r;
    if (raw != -1 && WIFEXITED(raw)) r.status = WEXITSTATUS(raw);
    r.out = read_text(out);
    r.err = read_text(err);
    return r;
  }

  [[nodiscard]] const fs::path& work() const { return work_; }

 private:
  fs::path root_, work_;
};

inline std::string shown(const Result& r) {
  return "exit " + std::to_string(r.status) + "\n--- stdout\n" + r.out + "--- stderr\n" + r.err;
}

}  // namespace segrheo_cli_test
