// How much of each processor this (virtual) machine takes away: a thread pinned to a processor
// reads the clock in a tight loop, and every gap of more than 5 microseconds between two reads is
// time the thread did not run (an interrupt, or the hypervisor running something else). Each
// processor is measured alone, then all at once.
//
// Why: a two-thread DEM step waits for both threads (bench_dem_throughput, threaded_run.hpp), so
// it loses the gaps of both processors, where one thread loses only its own. If processor k loses
// the fraction p_k of its time in gaps, two threads in lock step can reach about
// 2 (1 - p_0 - p_1) / (1 - mean p) times one thread's throughput, not 2 (the row lockstep_ceiling:
// an estimate; it counts gaps of both processors at once twice, and neither the slack a thread may
// have at a barrier nor what a gap costs after it, in cache lines lost).
//
// Usage: bench_machine_jitter [--seconds S]   (default 2 s per measurement)
// Output (stdout), CSV, one row per processor and mode (alone / together):
//   mode,cpu,seconds,gaps_over_5us_per_s,gaps_over_20us_per_s,gaps_over_50us_per_s,
//   median_gap_us,lost_percent
// then one row "lockstep_ceiling,<value>" from the "together" rows of the first two processors.
#include <sched.h>

#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "bench_common.hpp"

namespace {

using Clock = std::chrono::steady_clock;

struct Gaps {
  int cpu = -1;
  double seconds = 0.0;
  long over5 = 0;
  long over20 = 0;
  long over50 = 0;
  double lost_seconds = 0.0;
  std::vector<double> lengths_us;  // every gap over 5 us
};

void measure(Gaps& g, double seconds, const cpu_set_t& whole) {
  bench::pin_calling_thread(g.cpu, whole);
  const auto start = Clock::now();
  const auto end =
      start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  auto previous = start;
  for (;;) {
    const auto now = Clock::now();
    const double gap_us = std::chrono::duration<double, std::micro>(now - previous).count();
    if (gap_us > 5.0) {
      ++g.over5;
      if (gap_us > 20.0) ++g.over20;
      if (gap_us > 50.0) ++g.over50;
      g.lost_seconds += 1e-6 * gap_us;
      g.lengths_us.push_back(gap_us);
    }
    previous = now;
    if (now >= end) break;
  }
  g.seconds = std::chrono::duration<double>(previous - start).count();
}

double lost_fraction(const Gaps& g) { return g.seconds > 0.0 ? g.lost_seconds / g.seconds : 0.0; }

void print(const char* mode, const Gaps& g) {
  std::printf("%s,%d,%.3f,%.1f,%.1f,%.1f,%.1f,%.2f\n", mode, g.cpu, g.seconds, g.over5 / g.seconds,
              g.over20 / g.seconds, g.over50 / g.seconds, bench::median(g.lengths_us),
              100.0 * lost_fraction(g));
}

}  // namespace

int main(int argc, char** argv) {
  try {
    double seconds = 2.0;
    for (int a = 1; a < argc; ++a) {
      const std::string arg = argv[a];
      if (arg == "--seconds" && a + 1 < argc) {
        seconds = std::stod(argv[++a]);
      } else {
        std::fprintf(stderr, "usage: bench_machine_jitter [--seconds S]\n");
        return 64;
      }
    }
    if (!(seconds > 0.0)) throw std::invalid_argument("--seconds must be > 0");
    cpu_set_t whole;
    CPU_ZERO(&whole);
    const std::vector<int> cpus = bench::allowed_processors(whole);
    if (cpus.empty()) throw std::runtime_error("no processor in the affinity mask");
    std::printf(
        "mode,cpu,seconds,gaps_over_5us_per_s,gaps_over_20us_per_s,gaps_over_50us_per_s,"
        "median_gap_us,lost_percent\n");
    for (const int cpu : cpus) {
      Gaps g;
      g.cpu = cpu;
      std::thread([&] { measure(g, seconds, whole); }).join();
      print("alone", g);
    }
    std::vector<Gaps> together(cpus.size());
    std::vector<std::thread> threads;
    for (std::size_t k = 0; k < cpus.size(); ++k) {
      together[k].cpu = cpus[k];
      threads.emplace_back([&, k] { measure(together[k], seconds, whole); });
    }
    for (auto& t : threads) t.join();
    for (const Gaps& g : together) print("together", g);
    if (together.size() >= 2) {
      const double p0 = lost_fraction(together[0]);
      const double p1 = lost_fraction(together[1]);
      std::printf("lockstep_ceiling,%.3f\n", 2.0 * (1.0 - p0 - p1) / (1.0 - 0.5 * (p0 + p1)));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_machine_jitter: %s\n", e.what());
    return 1;
  }
  return 0;
}
