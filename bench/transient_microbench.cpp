// Google Benchmark of the default method on the Fig. 2(a) case: the transient solver with the
// library's default settings (segrheo::SolverSettings: sg_logmean, uniform grid, 100 cells, rtol,
// atol, steady_tolerance), from the well-mixed start to the detected steady state, one
// segrheo::solve_case per iteration; and the same at rtol 1e-5 (the default before 09a0c4e). Run
// with repetitions to get the median, e.g.
//
//   build-bench/bench/bench_transient --benchmark_repetitions=15
//                                     --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "bench_common.hpp"
#include "segrheo/study/case_runner.hpp"

namespace {

void BM_DefaultMethodFig2a(benchmark::State& state, double rtol) {
  bench::TransientSettings s;
  if (rtol > 0.0) s.rtol = rtol;
  const segrheo::Case c = bench::fig2a_case(s);
  double max_error = 0.0, steps = 0.0;
  for (auto _ : state) {
    const segrheo::SolverResult r = segrheo::solve_case(c);
    max_error = bench::summary_or_nan(r, "max_error_vs_closed_form");
    steps = r.summary_value("steps");
    benchmark::DoNotOptimize(max_error);
  }
  state.counters["max_error"] = max_error;
  state.counters["ida_steps"] = steps;
}

}  // namespace

BENCHMARK_CAPTURE(BM_DefaultMethodFig2a, default_settings, 0.0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_DefaultMethodFig2a, rtol_1e_minus_5, 1e-5)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK_MAIN();
