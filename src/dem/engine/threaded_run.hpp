// ThreadedRun: Simulation::run on settings.threads > 1 OpenMP threads (simulation.hpp says what a
// step does and how the threads share it). One object per run: it holds what the threads share
// for the run's steps (the barrier, the step flags, the per-thread reports), opens one parallel
// region, and gives each phase of a step its own member function, which every thread of the team
// calls with its number:
//   rebuild_list     a list rebuild (the binning on one thread, the rows on all);
//   two_thread_step  two threads, no external force, grains sorted in space: one barrier a step;
//   chunked_step     any other case: the per-grain work in claimed chunks after a barrier.
// Internal to the DEM library (a friend of Simulation); without OpenMP, run() is the serial run.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <optional>
#include <vector>

#include "segrheo/dem/engine/contact_forces.hpp"
#include "segrheo/dem/engine/simulation.hpp"
#include "segrheo/dem/engine/spin_barrier.hpp"
#include "segrheo/dem/engine/vec3.hpp"
#include "segrheo/dem/engine/work_claims.hpp"

namespace segrheo::dem {

class ThreadedRun {
 public:
  explicit ThreadedRun(Simulation& simulation);
  // steps > 0. Throws what a serial run would throw, after every thread has stopped.
  void run(std::int64_t steps);

 private:
  // Thread 0, at the start of the region: the barrier, and the shares and split for the `nt`
  // threads OpenMP granted.
  void start_team(int nt);
  // A list rebuild, by thread t of nt; false if the run stops (an error on thread 0).
  bool rebuild_list(int t, int nt);
  // Step s on two threads, one barrier (at its end, in run()); r1 and d1: block 1's first row and
  // the first grain block 0 does not reach.
  void two_thread_step(int t, std::int64_t s, bool last_step, std::size_t r1, std::size_t d1);
  // Step s in chunks, by thread t of nt; false if the run stops.
  bool chunked_step(int t, int nt, std::int64_t s, bool last_step);

  // Runs `what` on thread 0, turning an exception into a stop of every thread.
  template <class What>
  void on_thread_zero(int t, const What& what);
  // Whether a grain of thread t moved beyond skin/2 in step `step` (a row per step parity).
  unsigned char& moved(std::int64_t step, std::size_t t);
  void share_out();
  void update_speed(std::size_t k, double work, double busy_seconds);
  [[nodiscard]] double block_work(int k) const;
  void update_split(std::size_t threads);
  void first_half(std::size_t b, std::size_t e, unsigned char& any_moved);
  // lines_elsewhere: close_and_open_step's (the grains' lines are in the other thread's cache).
  void close_step(std::size_t b, std::size_t e, bool last_step, unsigned char& any_moved,
                  bool lines_elsewhere = false);

  static constexpr std::size_t kGrainChunk = 64;  // a few microseconds of per-grain work

  Simulation& sim_;
  std::size_t n_;
  int requested_;
  Vec3* force_;
  Vec3* torque_;
  std::vector<OverlapReport> reports_;
  std::vector<double> seconds_;  // contact loop times (chunked step)
  // Step s writes row s % 2 of the move flags and the next step reads it, so a thread that runs
  // ahead into the next step does not clear what another still reads (the two-thread step has no
  // barrier between the two).
  std::vector<unsigned char> moved_rows_;
  // The two-thread step: the first thread's work and busy time of step s, in slot s % 2, read by
  // the second during step s + 1.
  std::array<double, 2> first_work_{0.0, 0.0};
  std::array<double, 2> first_seconds_{0.0, 0.0};
  std::atomic<std::int64_t> contacts_done_{-1};  // the last step whose first block is done
  // The two-thread step: the first thread's partial sums on the border grains [r1, d1), grain r1
  // first (contact_forces.hpp), written by it and read by the second.
  std::vector<Vec3> border_force_;
  std::vector<Vec3> border_torque_;
  std::vector<unsigned char> border_seen_;
  // Fixed shares of the per-grain work where it is not claimed (the first half of a run's first
  // step, gravity before an external force): equal numbers of mobile grains (the frozen base
  // comes first in a chute and costs nothing to integrate); recounted after a sort.
  std::vector<std::size_t> shares_;
  WorkClaims claims_;
  std::vector<std::size_t> homes_;
  std::atomic<std::int64_t> border_added_{-1};  // the last step whose border terms are added
  std::optional<SpinBarrier> barrier_;          // for the threads OpenMP grants
  std::exception_ptr error_;
  bool stop_ = false;  // written by thread 0 only, read by all after a barrier
  // Written by thread 1 of two only, before the barrier that starts the next step, and read by all
  // after it: the two-thread step has no barrier of its own where `stop_` could be read.
  bool step_failed_ = false;
};

}  // namespace segrheo::dem
