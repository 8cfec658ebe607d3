#include "bench_common.hpp"

#include <yaml-cpp/yaml.h>

#include <sys/utsname.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "segrheo/io/case_loader.hpp"

namespace bench {

std::string fig2a_label() { return "cases/fig2a_quadratic.yaml"; }

std::string fig2a_path() { return std::string(SEGRHEO_SOURCE_DIR) + "/" + fig2a_label(); }

segrheo::Case fig2a_case(const TransientSettings& s, double b) {
  // As --set overrides of the file (its calibration files stay relative to it).
  auto number = [](double v) { return format("%.17g", v); };
  segrheo::CaseOverrides o{{"solver.method", "transient"},
                           {"solver.cells", std::to_string(s.cells)},
                           {"solver.grid", s.grid},
                           {"solver.scheme", s.scheme},
                           {"solver.rtol", number(s.rtol)},
                           {"solver.atol", number(s.atol)},
                           {"solver.steady_tolerance", number(s.steady_tolerance)},
                           {"initial.composition", "well_mixed"}};
  if (s.grid == "clustered") o.push_back({"solver.stretching", number(s.stretching)});
  if (b > 0.0) o.push_back({"diffusion.b", number(b)});
  return segrheo::load_case_file(fig2a_path(), o).value;
}

std::string results_dir() { return std::string(SEGRHEO_SOURCE_DIR) + "/bench/results"; }

std::string quick_output_dir() {
  const auto dir = std::filesystem::temp_directory_path() / "segrheo-bench-quick";
  std::filesystem::create_directories(dir);
  return dir.string();
}

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 == 1 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

std::vector<int> allowed_processors(cpu_set_t& mask) {
  if (sched_getaffinity(0, sizeof(mask), &mask) != 0) return {};
  std::vector<int> out;
  for (int c = 0; c < CPU_SETSIZE; ++c) {
    if (CPU_ISSET(c, &mask)) out.push_back(c);
  }
  return out;
}

void pin_calling_thread(int cpu, const cpu_set_t& whole) {
  cpu_set_t one;
  CPU_ZERO(&one);
  if (cpu >= 0) CPU_SET(cpu, &one);
  if (sched_setaffinity(0, sizeof(cpu_set_t), cpu >= 0 ? &one : &whole) != 0) {
    throw std::runtime_error("sched_setaffinity failed for processor " + std::to_string(cpu));
  }
}

std::string format(const char* fmt, ...) {
  va_list args;
  va_start(args, fmt);
  va_list copy;
  va_copy(copy, args);
  const int n = std::vsnprintf(nullptr, 0, fmt, copy);
  va_end(copy);
  std::string s(static_cast<std::size_t>(std::max(n, 0)) + 1, '\0');
  std::vsnprintf(s.data(), s.size(), fmt, args);
  va_end(args);
  s.resize(static_cast<std::size_t>(std::max(n, 0)));
  return s;
}

std::string command_line(int argc, char** argv) {
  std::string cmd;
  for (int i = 0; i < argc; ++i) {
    if (i > 0) cmd += ' ';
    cmd += argv[i];
  }
  return cmd;
}

double summary_or_nan(const segrheo::SolverResult& r, const std::string& key) {
  for (const auto& item : r.summary)
    if (item.key == key) return item.value;
  return std::numeric_limits<double>::quiet_NaN();
}

namespace {

// First line of the output of a shell command, "" on failure.
std::string first_line_of(const std::string& command) {
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return "";
  char buffer[256] = "";
  const bool got = std::fgets(buffer, sizeof buffer, pipe) != nullptr;
  pclose(pipe);
  std::string line = got ? buffer : "";
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
  return line;
}

std::string source_revision() {
  const std::string git = "git -C '" + std::string(SEGRHEO_SOURCE_DIR) + "' ";
  const std::string commit = first_line_of(git + "rev-parse --short=12 HEAD 2>/dev/null");
  if (commit.empty()) return "unknown (not a git checkout)";
  const std::string dirty =
      first_line_of(git + "status --porcelain --untracked-files=no 2>/dev/null");
  return "git commit " + commit + (dirty.empty() ? "" : " with uncommitted changes");
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) {
        auto start = line.find_first_not_of(' ', colon + 1);
        return start == std::string::npos ? "" : line.substr(start);
      }
    }
  }
  return "unknown";
}

}  // namespace

std::string provenance_header(int argc, char** argv) {
  char date[64] = "";
  const std::time_t t = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&t, &utc);
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", &utc);
  utsname u{};
  const std::string machine = uname(&u) == 0 ? u.machine : "unknown";
  std::string out;
  out += "# command: " + command_line(argc, argv) + "\n";
  out += "# regenerate all results: bench/run.sh (from the repository root)\n";
  out += std::string("# date: ") + date + "\n";
  out += "# source: " + source_revision() + "\n";
  out += format("# machine: nproc %ld, %s, %s\n", sysconf(_SC_NPROCESSORS_ONLN), machine.c_str(),
                cpu_model().c_str());
  out += load_average_line("start");
  return out;
}

std::string load_average_line(const std::string& when) {
  double load[3] = {0.0, 0.0, 0.0};
  if (getloadavg(load, 3) != 3) return "";
  return format("# load average at %s: %.2f %.2f %.2f (1, 5, 15 min)\n", when.c_str(), load[0],
                load[1], load[2]);
}

void write_file(const std::string& path, const std::string& text) {
  const std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  std::ofstream out(p);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path);
}

std::optional<StudyOptions> parse_study_options(int argc, char** argv, int default_reps) {
  StudyOptions o;
  o.reps = default_reps;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--reps" && i + 1 < argc) {
      o.reps = std::atoi(argv[++i]);
      if (o.reps < 1) break;
    } else if (a == "--out" && i + 1 < argc) {
      o.out = argv[++i];
    } else if (a == "--quick") {
      o.quick = true;
    } else {
      o.reps = 0;
      break;
    }
  }
  if (o.reps < 1) {
    std::fprintf(stderr, "usage: %s [--reps R] [--out FILE] [--quick]\n", argv[0]);
    return std::nullopt;
  }
  return o;
}

}  // namespace bench
