// bench_dem_throughput: particle-steps per second of the embedded DEM engine on
// a monodisperse chute (bumpy base + a layer `depth` d_S deep at rest, theta = 25 degrees,
// k_n = 2e5, dt = 1e-4, mu = 0.5, e_n = 0.88 through gran/hooke/history's convention
// gamma_n = 51.43, gamma_t = gamma_n / 2, skin as the engine's default), after a warm-up flow
// that reaches a sheared dense state. Each thread count is timed `reps` times over `steps` steps,
// the counts taking turns within each repetition, and the median is printed. With --lammps-data
// FILE the warmed-up state is also written as a LAMMPS data file (atom_style sphere; type 1
// mobile, type 2 the frozen base) for bench/dem_lammps/in.chute, so that LAMMPS runs the very
// same scene.
//
// A long run scrambles the grains' order in memory (spatial_order.hpp); 8 time units from the
// lattice do not. --scramble shuffles the grains at random (seeded) before the warm-up, to stand
// for a run hundreds of time units long, and --sort-every N sets SimulationSettings::sort_every
// (0: never sorted back), so the cost of disorder and what the sort recovers are measured side by
// side.
//
// The two processors of a shared virtual machine need not be equally fast: on the 2-core VM of
// bench/README.md one ran 1.28 times slower than the other for minutes at a time, so a one-thread
// time depended on the processor the scheduler happened to pick. With --pin-one 1 (the default
// when the process may use two processors or more) each repetition times one thread once on every
// allowed processor, pinned there, and prints one line per processor; more threads run unpinned.
//
// A run timed right after the other configuration ran is slower than in a long run: two threads
// after one thread's runs, with the second processor idle meanwhile, ran at 2.5e7 particle-steps/s
// where back-to-back two-thread runs gave 2.8-3.1e7 (bench/README.md), and an untimed run of
// 3,000 steps before did not remove it, one of 10,000 did. --prerun N runs N untimed steps in the
// same configuration (threads, pinning) before each timed run, so that each is timed in the state
// a long run of it is in.
//
// Usage: bench_dem_throughput [--lx L] [--lz L] [--depth D] [--warmup T] [--steps N] [--reps R]
//                             [--threads 1,2] [--lammps-data FILE] [--scramble 0|1]
//                             [--sort-every N] [--pin-one 0|1] [--prerun N]
// Output (stdout), one line per thread count (one thread: per processor if pinned):
//   segrheo,<particles>,<threads>,<steps>,<median seconds>,<particle-steps/s>,<cpu>
// where <cpu> is the processor a pinned one-thread run used, or "any".
#include <sched.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <numeric>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_common.hpp"
#include "segrheo/dem/engine/simulation.hpp"
#include "segrheo/dem/io/lammps_export.hpp"
#include "segrheo/dem/scene/chute_scene.hpp"

namespace {

using namespace segrheo::dem;
using bench::allowed_processors;
using bench::median;
using bench::now_seconds;
using bench::pin_calling_thread;

struct Options {
  double lx = 20.0, lz = 20.0, depth = 20.0;
  double warmup = 8.0;  // sqrt(d_S / g): the loose lattice needs ~6 to settle into a dense flow
  std::int64_t steps = 5000;
  int reps = 3;
  std::vector<int> threads{1, 2};
  std::string lammps_data;
  bool scramble = false;
  int sort_every = SimulationSettings{}.sort_every;
  int pin_one = -1;         // -1: pin when two processors or more are allowed
  std::int64_t prerun = 0;  // untimed steps before each timed run, in the same configuration
};

std::vector<int> parse_list(const std::string& s) {
  std::vector<int> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(std::stoi(item));
  if (out.empty()) throw std::invalid_argument("empty --threads list");
  return out;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) throw std::invalid_argument("missing value after " + a);
    const std::string v = argv[++i];
    if (a == "--lx") {
      o.lx = std::stod(v);
    } else if (a == "--lz") {
      o.lz = std::stod(v);
    } else if (a == "--depth") {
      o.depth = std::stod(v);
    } else if (a == "--warmup") {
      o.warmup = std::stod(v);
    } else if (a == "--steps") {
      o.steps = std::stoll(v);
    } else if (a == "--reps") {
      o.reps = std::stoi(v);
    } else if (a == "--threads") {
      o.threads = parse_list(v);
    } else if (a == "--lammps-data") {
      o.lammps_data = v;
    } else if (a == "--scramble") {
      o.scramble = std::stoi(v) != 0;
    } else if (a == "--sort-every") {
      o.sort_every = std::stoi(v);
    } else if (a == "--prerun") {
      o.prerun = std::stoll(v);
    } else if (a == "--pin-one") {
      o.pin_one = std::stoi(v) != 0 ? 1 : 0;
    } else {
      throw std::invalid_argument("unknown option " + a);
    }
  }
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse(argc, argv);
    ChuteSceneSettings s;
    s.lx = o.lx;
    s.lz = o.lz;
    s.depth = o.depth;
    s.incline_degrees = 25.0;
    s.simulation.contact = HookeHistoryParameters::lammps(2.0e5, 51.43, 0.5 * 51.43, 0.5);
    s.simulation.threads = 1;
    s.simulation.sort_every = o.sort_every;
    ChuteSceneResult scene = make_chute_scene(s);
    Simulation sim = std::move(scene.simulation);
    const std::size_t n = sim.particles().size();
    std::cerr << "bench_dem_throughput: " << o.lx << " x " << o.lz << " d_S, depth " << o.depth
              << ": " << n << " grains (" << sim.particles().mobile_count() << " mobile), skin "
              << sim.settings().skin << ", warm-up " << o.warmup << '\n';

    if (o.scramble) {
      // A random order before the warm-up, as after a long sheared run: with sort_every > 0 the
      // warm-up sorts it back (as a long run keeps it sorted), with 0 it stays. A new Simulation
      // builds its list for the order.
      ParticleStore shuffled = sim.particles();
      std::vector<std::size_t> order(n);
      std::iota(order.begin(), order.end(), std::size_t{0});
      std::mt19937_64 rng(12345);
      std::shuffle(order.begin(), order.end(), rng);
      shuffled.permute(order);
      sim = Simulation(std::move(shuffled), sim.box(), sim.settings());
      std::cerr << "  scrambled the grains' order in memory; sort_every " << o.sort_every << '\n';
    }
    const auto warmup_steps = static_cast<std::int64_t>(std::llround(o.warmup / sim.settings().dt));
    const int warm_threads = *std::max_element(o.threads.begin(), o.threads.end());
    sim.set_threads(warm_threads);
    sim.run(warmup_steps);
    double ux = 0.0;
    for (std::size_t i = 0; i < n; ++i)
      if (sim.particles().frozen()[i] == 0) ux += sim.particles().velocity()[i].x;
    ux /= static_cast<double>(sim.particles().mobile_count());
    std::cerr << "  after warm-up: mean u_x " << ux << ", " << sim.neighbours().pairs()
              << " listed pairs\n";
    // The warmed-up state for bench/dem_lammps/in.chute (lammps_export.hpp): LAMMPS type = ours
    // + 1, so the small grains are type 1 and the frozen base type 2.
    if (!o.lammps_data.empty()) {
      write_lammps_data(o.lammps_data, sim.particles(), sim.box(),
                        "segrheo bench_dem_throughput: warmed-up chute (type 1 mobile, type 2 "
                        "frozen base)");
    }

    // The thread counts take turns within each repetition, so that a slow spell of the shared
    // machine falls on all of them alike (the ratios are measured side by side). A pinned
    // one-thread run is one "slot" per processor; the OpenMP threads of the warm-up (on the most
    // threads asked for) were started with the whole mask, and the calling thread gets it back
    // after each pinned run.
    cpu_set_t whole;
    CPU_ZERO(&whole);
    const std::vector<int> cpus = allowed_processors(whole);
    const bool pin = o.pin_one == 1 || (o.pin_one == -1 && cpus.size() >= 2);
    struct Slot {
      int threads;
      int cpu;  // -1: unpinned
    };
    std::vector<Slot> slots;
    for (int t : o.threads) {
      if (t == 1 && pin) {
        for (int c : cpus) slots.push_back({1, c});
      } else {
        slots.push_back({t, -1});
      }
    }
    std::vector<std::vector<double>> times(slots.size());
    for (int r = 0; r < o.reps; ++r) {
      for (std::size_t k = 0; k < slots.size(); ++k) {
        // Every repetition starts from the same state, so the timings see the same flow.
        Simulation copy = sim;
        copy.set_threads(slots[k].threads);
        const bool pinned = slots[k].cpu >= 0;
        if (pinned) pin_calling_thread(slots[k].cpu, whole);
        if (o.prerun > 0) copy.run(o.prerun);
        const double t0 = now_seconds();
        copy.run(o.steps);
        times[k].push_back(now_seconds() - t0);
        if (pinned) pin_calling_thread(-1, whole);
        std::cerr << "  threads " << slots[k].threads << " (used " << copy.threads_used();
        if (slots[k].cpu >= 0) std::cerr << ", processor " << slots[k].cpu;
        std::cerr << ") rep " << r << ": " << times[k].back() << " s\n";
      }
    }
    for (std::size_t k = 0; k < slots.size(); ++k) {
      const double sec = median(times[k]);
      const std::string cpu = slots[k].cpu >= 0 ? std::to_string(slots[k].cpu) : "any";
      std::printf("segrheo,%zu,%d,%lld,%.4f,%.4g,%s\n", n, slots[k].threads,
                  static_cast<long long>(o.steps), sec,
                  static_cast<double>(n) * static_cast<double>(o.steps) / sec, cpu.c_str());
    }
    std::fflush(stdout);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "bench_dem_throughput: " << e.what() << '\n';
    return 1;
  }
}
