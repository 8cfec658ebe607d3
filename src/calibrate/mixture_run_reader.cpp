#include "segrheo/calibrate/mixture_run_reader.hpp"

#include <cstdio>
#include <filesystem>

#include "segrheo/calibrate/cycle_record_io.hpp"
#include "segrheo/calibrate/dem_case_loader.hpp"
#include "segrheo/errors.hpp"
#include "segrheo/io/text_file.hpp"

namespace segrheo {
namespace fs = std::filesystem;
namespace {

bool holds_run(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "case.yaml", ec) && fs::is_directory(dir / "cycles", ec);
}

fs::path run_directory(const std::string& path) {
  const fs::path given(path);
  if (holds_run(given)) return given;
  fs::path staging = given;
  staging += ".incomplete";
  if (holds_run(staging)) return staging;
  return {};
}

}  // namespace

bool is_dem_run_directory(const std::string& path) { return !run_directory(path).empty(); }

MixtureRunRecords read_mixture_run(const std::string& path) {
  const fs::path dir = run_directory(path);
  if (dir.empty()) {
    throw ConfigError({{path, "", 0,
                        "not a DEM run directory (no case.yaml and cycles/ in it or in " + path +
                            ".incomplete)"}});
  }
  MixtureRunRecords out;
  out.directory = dir.string();
  out.dem_case = load_dem_case_file((dir / "case.yaml").string());
  if (out.dem_case.kind != DemScene::mixture) {
    throw ConfigError({{(dir / "case.yaml").string(), "mixture", 0,
                        "this DEM run is not of a mixture (no mixture: section); only mixture "
                        "runs give reference profiles"}});
  }
  for (int k = 0;; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "cycle_%04d.txt", k);
    const fs::path file = dir / "cycles" / name;
    if (!fs::exists(file)) break;
    out.windows.push_back(parse_cycle_record(read_text_file(file), file.string()));
  }
  if (out.windows.empty()) {
    throw ConfigError({{out.directory, "", 0, "the run has no finished window yet"}});
  }
  out.complete = static_cast<int>(out.windows.size()) >= out.dem_case.cycles;
  return out;
}

}  // namespace segrheo
