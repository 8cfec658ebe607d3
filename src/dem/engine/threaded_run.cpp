#include "threaded_run.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <span>
#include <utility>

#include "segrheo/dem/engine/step_seam.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace segrheo::dem {
namespace {

// Grains [first, last) of thread t of nt: contiguous shares with equal numbers of mobile grains
// (the boundaries fall just after a mobile grain, so all threads agree on them).
std::pair<std::size_t, std::size_t> mobile_share(std::span<const std::uint8_t> frozen,
                                                 std::size_t t, std::size_t nt) {
  const std::size_t n = frozen.size();
  std::size_t mobile = 0;
  for (const auto f : frozen) mobile += f == 0 ? 1 : 0;
  // The first grain with `count` mobile grains before it.
  const auto boundary = [&](std::size_t count) {
    if (count == 0) return std::size_t{0};
    std::size_t seen = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (frozen[i] == 0 && ++seen == count) return i + 1;
    }
    return n;
  };
  const std::size_t first = t == 0 ? 0 : boundary(mobile * t / nt);
  const std::size_t last = t + 1 == nt ? n : boundary(mobile * (t + 1) / nt);
  return {first, last};
}

double seconds_since(std::chrono::steady_clock::time_point from) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - from).count();
}

}  // namespace

ThreadedRun::ThreadedRun(Simulation& simulation)
    : sim_(simulation),
      n_(simulation.particles_.size()),
      requested_(simulation.settings_.threads),
      force_(simulation.particles_.force().data()),
      torque_(simulation.particles_.torque().data()),
      reports_(static_cast<std::size_t>(requested_)),
      seconds_(static_cast<std::size_t>(requested_), 0.0),
      moved_rows_(2 * static_cast<std::size_t>(requested_), 0),
      shares_(static_cast<std::size_t>(requested_) + 1, 0),
      homes_(static_cast<std::size_t>(requested_) + 1, n_) {
  sim_.border_terms_.resize(static_cast<std::size_t>(requested_));
  sim_.row_buffers_.resize(static_cast<std::size_t>(requested_));
  share_out();
}

template <class What>
void ThreadedRun::on_thread_zero(int t, const What& what) {
  if (t != 0) return;
  try {
    what();
  } catch (...) {
    error_ = std::current_exception();
    stop_ = true;
  }
}

unsigned char& ThreadedRun::moved(std::int64_t step, std::size_t t) {
  return moved_rows_[static_cast<std::size_t>(step & 1) * moved_rows_.size() / 2 + t];
}

void ThreadedRun::share_out() {
  const std::size_t threads = shares_.size() - 1;
  for (std::size_t t = 0; t < threads; ++t) {
    shares_[t + 1] = mobile_share(sim_.particles_.frozen(), t, threads).second;
  }
}

// The next step's split: each thread's share of the work in proportion to its speed (work per
// second of its contact loop; on two threads of its whole step), smoothed over some tens of
// steps. The sums do not depend on it.
void ThreadedRun::update_speed(std::size_t k, double work, double busy_seconds) {
  if (work > 0.0 && busy_seconds > 0.0) {
    const double measured = work / busy_seconds;
    const double old = sim_.speeds_[k];
    // A step where the thread lost its processor counts as half speed at most.
    sim_.speeds_[k] =
        old > 0.0 ? 0.95 * old + 0.05 * std::clamp(measured, 0.5 * old, 2.0 * old) : measured;
  }
}

double ThreadedRun::block_work(int k) const {
  const auto [first, last] = sim_.blocks_.rows(k);
  return sim_.blocks_.work(first, last);
}

void ThreadedRun::update_split(std::size_t threads) {
  for (std::size_t k = 0; k < threads; ++k) {
    update_speed(k, block_work(static_cast<int>(k)), seconds_[k]);
  }
  sim_.split_blocks();
}

// The first half of a step for grains [b, e): kick and drift, their part of the rebuild test,
// forces cleared.
void ThreadedRun::first_half(std::size_t b, std::size_t e, unsigned char& any_moved) {
  sim_.integrator_.initial_integrate(sim_.particles_, b, e);
  if (any_moved == 0 && sim_.list_.needs_rebuild(sim_.particles_.position(), b, e)) any_moved = 1;
  sim_.particles_.clear_forces(b, e);
}

// Gravity and the second half kick for grains [b, e), and unless it is the run's last step the
// first half of the next one, in one pass (step_seam.hpp).
void ThreadedRun::close_step(std::size_t b, std::size_t e, bool last_step, unsigned char& any_moved,
                             bool lines_elsewhere) {
  if (last_step) {
    sim_.gravity_.add(sim_.particles_, b, e);
    sim_.integrator_.final_integrate(sim_.particles_, b, e);
  } else if (close_and_open_step(sim_.particles_, b, e, sim_.gravity_, sim_.integrator_, sim_.list_,
                                 lines_elsewhere)) {
    any_moved = 1;
  }
}

void ThreadedRun::start_team(int nt) {
  const auto unt = static_cast<std::size_t>(nt);
  barrier_.emplace(nt);
  if (nt != requested_) {
    shares_.resize(unt + 1);  // OpenMP granted fewer threads
    homes_.resize(unt + 1);
    share_out();
  }
  if (!sim_.blocks_.planned_for(sim_.list_, nt)) {
    sim_.blocks_.plan(sim_.list_, sim_.particles_.radius(), sim_.box_, nt);
  }
  if (sim_.speeds_.size() != unt) sim_.speeds_.assign(unt, 0.0);  // not measured yet
  sim_.split_blocks();
}

void ThreadedRun::run(std::int64_t steps) {
#ifdef _OPENMP
  int used = 1;
#pragma omp parallel num_threads(requested_)
  {
    const int t = omp_get_thread_num();
    const int nt = omp_get_num_threads();
    const auto ut = static_cast<std::size_t>(t);
    on_thread_zero(t, [&] { start_team(nt); });
#pragma omp barrier
    // The first half of the first step, on the home ranges.
    moved(-1, ut) = 0;
    if (!stop_) first_half(shares_[ut], shares_[ut + 1], moved(-1, ut));
    for (std::int64_t s = 0; s < steps && !stop_; ++s) {
      barrier_->arrive_and_wait();
      if (step_failed_) break;
      if (t == 0) ++sim_.step_;
      bool rebuild_now = false;
      for (std::size_t b = 0; b < static_cast<std::size_t>(nt); ++b) {
        rebuild_now = rebuild_now || moved(s - 1, b) != 0;
      }
      if (rebuild_now && !rebuild_list(t, nt)) break;
      const bool last_step = s + 1 == steps;
      // The border grains are a thin layer when the grains are sorted in space (a fifth of the
      // second block at 2,443 grains); unsorted, block 0's pairs reach nearly every grain, the
      // second thread would integrate its grains only after the first's contacts, and the
      // chunked step shares them instead.
      const std::size_t r1 = sim_.blocks_.rows(1 % nt).first;
      const std::size_t d1 = sim_.blocks_.direct_from(1 % nt);
      if (nt == 2 && !sim_.external_ && 2 * (d1 - r1) <= n_ - r1) {
        two_thread_step(t, s, last_step, r1, d1);
      } else if (!chunked_step(t, nt, s, last_step)) {
        break;
      }
    }
    if (t == 0) used = nt;
  }
  sim_.threads_used_ = used;
  if (error_) std::rethrow_exception(error_);
#else
  sim_.serial_run(steps);
#endif
}

bool ThreadedRun::rebuild_list(int t, int nt) {
  const auto ut = static_cast<std::size_t>(t);
  const auto unt = static_cast<std::size_t>(nt);
  // Rows of the list build: equal numbers.
  const std::size_t row_first = n_ * ut / unt;
  const std::size_t row_last = n_ * (ut + 1) / unt;
  // The blow-up check and the binning on one thread; rows found, copied and their history
  // carried over by each thread for its own grains.
  on_thread_zero(t, [&] {
    sim_.check_finite();
    sim_.box_.wrap(sim_.particles_.position());
    if (sim_.sort_due()) {
      sim_.sort_grains();
      share_out();  // a sort moves the frozen grains too
    }
    sim_.spare_list_.begin_build(sim_.particles_, sim_.box_, sim_.cells_, &sim_.list_);
  });
  barrier_->arrive_and_wait();
  if (stop_) return false;
  sim_.spare_list_.build_rows(sim_.particles_, sim_.box_, sim_.cells_, row_first, row_last,
                              sim_.row_buffers_[ut]);
  barrier_->arrive_and_wait();
  on_thread_zero(t, [&] {
    sim_.spare_list_.count_rows();
    sim_.history_.begin_carry_over(sim_.list_, sim_.spare_list_);
  });
  barrier_->arrive_and_wait();
  if (stop_) return false;
  sim_.spare_list_.copy_rows(row_first, sim_.row_buffers_[ut]);
  sim_.history_.carry_over_rows(sim_.list_, sim_.spare_list_, row_first, row_last);
  barrier_->arrive_and_wait();
  on_thread_zero(t, [&] {
    sim_.history_.end_carry_over();
    std::swap(sim_.list_, sim_.spare_list_);
    sim_.blocks_.plan(sim_.list_, sim_.particles_.radius(), sim_.box_, nt);
    sim_.split_blocks();
  });
  barrier_->arrive_and_wait();
  return !stop_;
}

void ThreadedRun::two_thread_step(int t, std::int64_t s, bool last_step, std::size_t r1,
                                  std::size_t d1) {
  // Each thread's own grains as soon as its contacts are done, no barrier in between. Block 0's
  // pairs reach the grains [0, d1), block 1's the grains [r1, n) (r1 <= d1: ForceBlocks). So the
  // first thread alone writes and reads the grains [0, r1), the second the grains [d1, n). The
  // first thread sums its terms on the border grains [r1, d1) in partial sums of its own
  // (PartialSums: their force lines stay with the second thread), the second lists its terms on
  // them; once the first's contacts are done, the second takes the sums, adds its terms and
  // integrates the border grains: every grain gets the serial order of terms. The border grains
  // stay with the thread whose rows they are (the first only reads them as partners, which the
  // processor overlaps; rows read from the other's cache cost 12% more contact time), and no
  // grain changes thread (a grain integrated by the other thread cost 8 times as much:
  // bench/README.md). The split balances the threads' whole busy time (contacts and grains),
  // measured.
  const auto ut = static_cast<std::size_t>(t);
  const auto [row_begin, row_end] = sim_.blocks_.rows(t);
  const double work = block_work(t);
  ForceTarget target{force_, torque_, sim_.blocks_.direct_from(t), &sim_.border_terms_[ut]};
  sim_.border_terms_[ut].clear();
  const auto started = std::chrono::steady_clock::now();
  PartialSums sums;
  if (t == 0) {
    // Only the marks are cleared: clearing the sums, whose lines the second thread read last,
    // cost the first thread 0.8-4.2k cycles a step (bench/README.md).
    if (border_force_.size() < d1 - r1) {
      border_force_.resize(d1 - r1);
      border_torque_.resize(d1 - r1);
      border_seen_.resize(d1 - r1);
    }
    std::fill_n(border_seen_.begin(), d1 - r1, 0);
    sums = PartialSums{r1, border_force_.data(), border_torque_.data(), border_seen_.data()};
    target.sums = &sums;
  }
  reports_[ut] = sim_.forces_.add_rows(sim_.particles_, sim_.box_, sim_.list_, sim_.history_,
                                       sim_.settings_.dt, true, row_begin, row_end, target);
  const double limit = sim_.settings_.max_overlap_fraction;
  if (t == 0) contacts_done_.store(s, std::memory_order_release);
  moved(s, ut) = 0;
  // Past the overlap limit the run stops at this step (below): nothing more is integrated.
  if (reports_[ut].deepest <= limit) {
    close_step(t == 0 ? 0 : d1, t == 0 ? r1 : n_, last_step, moved(s, ut));
  }
  if (t == 0) {
    first_work_[static_cast<std::size_t>(s & 1)] = work;
    first_seconds_[static_cast<std::size_t>(s & 1)] = seconds_since(started);
    return;
  }
  // The wait is not work: the split must not see it as a slow thread.
  const double before_wait = seconds_since(started);
  while (contacts_done_.load(std::memory_order_acquire) != s) spin_pause();
  const auto resumed = std::chrono::steady_clock::now();
  sim_.overlap_ = merge(reports_[0], reports_[1]);
  if (sim_.overlap_.deepest > limit) {
    // The run stops at this step; the first thread learns it after the next barrier.
    try {
      sim_.check_overlap();
    } catch (...) {
      error_ = std::current_exception();
    }
    step_failed_ = true;
    return;
  }
  // The first thread's sums, then the second's terms: the serial loop's order. The border grains'
  // forces were cleared (close_step), and nothing else was added to them.
  store_partial_sums(
      PartialSums{r1, border_force_.data(), border_torque_.data(), border_seen_.data()}, d1 - r1,
      force_, torque_);
  add_border_terms(sim_.border_terms_[1], force_, torque_);
  // The first thread has read these grains.
  close_step(r1, d1, last_step, moved(s, 1), true);
  // The first thread has read this step's blocks (before its contacts were done), so the split
  // may move; its busy time is that of the step before (that slot is not written again before
  // the next barrier).
  update_speed(1, work, before_wait + seconds_since(resumed));
  if (s > 0) {
    const auto previous = static_cast<std::size_t>((s - 1) & 1);
    update_speed(0, first_work_[previous], first_seconds_[previous]);
  }
  sim_.split_blocks();
}

bool ThreadedRun::chunked_step(int t, int nt, std::int64_t s, bool last_step) {
  // More than two threads, an external force, or two threads on grains unsorted in space. Every
  // claim of the last step was made before the barrier at the top of the step. Each thread's home
  // range for the per-grain work is its block of rows: the grains whose contacts it has just
  // computed (in its cache).
  const auto ut = static_cast<std::size_t>(t);
  const auto unt = static_cast<std::size_t>(nt);
  if (t == 0) {
    for (int k = 0; k < nt; ++k) {
      homes_[static_cast<std::size_t>(k)] = sim_.blocks_.rows(k).first;
    }
    homes_[unt] = n_;
    claims_.reset(homes_, kGrainChunk);
  }
  // The contacts of the own block of rows, timed for the next split.
  const auto [row_begin, row_end] = sim_.blocks_.rows(t);
  const ForceTarget target{force_, torque_, sim_.blocks_.direct_from(t), &sim_.border_terms_[ut]};
  sim_.border_terms_[ut].clear();
  const auto started = std::chrono::steady_clock::now();
  reports_[ut] = sim_.forces_.add_rows(sim_.particles_, sim_.box_, sim_.list_, sim_.history_,
                                       sim_.settings_.dt, true, row_begin, row_end, target);
  seconds_[ut] = seconds_since(started);
  barrier_->arrive_and_wait();
  OverlapReport total;
  for (std::size_t b = 0; b < unt; ++b) total = merge(total, reports_[b]);
  if (t == 0) sim_.overlap_ = total;
  const bool check_all = sim_.external_ || total.deepest > sim_.settings_.max_overlap_fraction;
  moved(s, ut) = 0;
  std::size_t b = 0;
  std::size_t e = 0;
  int owner = 0;
  // The border terms go after all direct ones, in thread order: the serial loop's order.
  if (nt == 2 && !check_all) {
    // Two threads with grains unsorted in space: the second adds its own terms (they are in its
    // cache, and nearly all of its terms are border terms then) and marks them added; the first
    // updates the split meanwhile and takes chunks of the second's grains only after the mark.
    if (t == 1) {
      add_border_terms(sim_.border_terms_[1], force_, torque_);
      border_added_.store(s, std::memory_order_release);
    } else {
      update_split(unt);
    }
    while (claims_.claim(t, b, e, owner)) {
      if (owner != t && t == 0) {
        while (border_added_.load(std::memory_order_acquire) != s) spin_pause();
      }
      close_step(b, e, last_step, moved(s, ut));
    }
    return true;
  }
  if (t == 0) {
    for (std::size_t k = 1; k < unt; ++k) {
      add_border_terms(sim_.border_terms_[k], force_, torque_);
    }
    update_split(unt);
  }
  barrier_->arrive_and_wait();
  if (check_all) {
    // The external force and the overlap check, by one thread, need every sum first.
    sim_.gravity_.add(sim_.particles_, shares_[ut], shares_[ut + 1]);
    barrier_->arrive_and_wait();
    on_thread_zero(t, [&] {
      if (sim_.external_) sim_.external_(sim_.particles_, sim_.box_);
      sim_.check_overlap();
    });
    barrier_->arrive_and_wait();
    if (stop_) return false;
    // The second half kick, and the first half of the next step, claimed in chunks.
    while (claims_.claim(t, b, e)) {
      sim_.integrator_.final_integrate(sim_.particles_, b, e);
      if (!last_step) first_half(b, e, moved(s, ut));
    }
  } else {
    // Sums, second half kick and the first half of the next step, grain by grain: the chunks are
    // claimed, so that a thread done early takes over the rest of another's.
    while (claims_.claim(t, b, e)) close_step(b, e, last_step, moved(s, ut));
  }
  return true;
}

}  // namespace segrheo::dem
