// Text forms of a sweep (study/sweep.hpp): its plan (sweep.yaml, read back to resume or collect),
// the table of its points (sweep.csv: the swept values, the status, every summary quantity with
// its unit in the header, the error of a point that failed), the gnuplot script of chosen
// quantities against the first swept key (sweep.gp, its data inline), and a Slurm job-array
// script for an emitted sweep.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "segrheo/study/sweep.hpp"

namespace segrheo {

struct SweepRecord {
  std::string case_path;  // as given on the command line
  CaseOverrides settings;
  SweepPlan plan;
};

std::string sweep_plan_yaml(const SweepRecord& record, std::size_t points);
// Throws std::runtime_error naming `path` when it is not a plan sweep_plan_yaml wrote.
SweepRecord read_sweep_plan(const std::string& path);

std::string sweep_csv(const SweepReport& report, const std::string& case_path);

// Empty when no plot can be drawn (the first axis is not numeric, or none of `quantities` is in
// the summaries); the PNGs are sweep_<quantity>.png.
std::string sweep_plot_script(const SweepReport& report, const std::vector<std::string>& quantities,
                              const std::string& title);

std::string job_array_script(const std::string& case_path, std::size_t points);

}  // namespace segrheo
