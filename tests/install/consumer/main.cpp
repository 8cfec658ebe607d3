// Loads a case file with the installed library, changes one value, solves it, and prints f_0L
// and the depth average of f_L (which must equal the case's f_T). Exit 1 when it does not.
#include <cmath>
#include <cstdio>

#include "segrheo/io/case_loader.hpp"
#include "segrheo/study/case_runner.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer CASE.yaml\n");
    return 64;
  }
  const auto loaded = segrheo::load_case_file(argv[1], {{"mixture.large_fraction", "0.3"}});
  const auto result = segrheo::solve_case(loaded.value);
  const double f0 = result.summary_value("f_0L");
  const double mean = result.summary_value("mean_f_L");
  std::printf("f_0L = %.6g, mean f_L = %.6g (f_T = 0.3)\n", f0, mean);
  return std::abs(mean - 0.3) < 1e-6 && f0 > 0.0 && f0 < 0.3 ? 0 : 1;
}
