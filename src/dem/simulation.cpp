#include "segrheo/dem/simulation.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>

#include "segrheo/dem/blow_up_error.hpp"
#include "segrheo/dem/spatial_order.hpp"
#include "segrheo/dem/spin_barrier.hpp"
#include "segrheo/dem/step_seam.hpp"
#include "segrheo/dem/work_claims.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace segrheo::dem {
namespace {

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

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

}  // namespace

Simulation::Simulation(ParticleStore particles, const Box& box, const SimulationSettings& settings,
                       Restored)
    : settings_(settings),
      particles_(std::move(particles)),
      box_(box),
      list_(settings.skin),
      spare_list_(settings.skin),
      forces_(HookeHistory(settings.contact)),
      gravity_(settings.incline, settings.g),
      integrator_(settings.dt) {
  if (settings.sort_every < 0) {
    throw std::invalid_argument("Simulation: sort_every = " + std::to_string(settings.sort_every) +
                                ". Violated constraint: sort_every >= 0");
  }
  if (!(settings.max_overlap_fraction > 0.0)) {
    throw std::invalid_argument(
        "Simulation: max_overlap_fraction = " + number(settings.max_overlap_fraction) +
        ". Violated constraint: max_overlap_fraction > 0");
  }
  set_threads(settings.threads);
}

void Simulation::set_threads(int threads) {
  if (threads < 1) {
    throw std::invalid_argument("Simulation: threads = " + std::to_string(threads) +
                                ". Violated constraint: threads >= 1");
  }
#ifdef _OPENMP
  settings_.threads = threads;
#else
  settings_.threads = 1;
#endif
}

Simulation::Simulation(ParticleStore particles, const Box& box, const SimulationSettings& settings)
    : Simulation(std::move(particles), box, settings, Restored{}) {
  check_finite();
  box_.wrap(particles_.position());
  list_.build(particles_, box_, cells_);
  history_.reset(list_);
  compute_forces(false);
}

bool Simulation::sort_due() const {
  // The build about to happen is number builds() + 1; builds() is saved in checkpoints, so a
  // resumed run sorts at the same steps.
  return settings_.sort_every > 0 && (list_.builds() + 1) % settings_.sort_every == 0;
}

void Simulation::sort_grains() {
  const auto radius = particles_.radius();
  const double smallest = *std::min_element(radius.begin(), radius.end());
  const auto order = spatial_order(particles_, 2.0 * smallest + settings_.skin);
  particles_.permute(order);
  renumber(list_, history_, order);
}

void Simulation::rebuild() {
  box_.wrap(particles_.position());
  if (sort_due()) sort_grains();
  spare_list_.build(particles_, box_, cells_, &list_);
  history_.carry_over(list_, spare_list_);
  std::swap(list_, spare_list_);
}

void Simulation::compute_forces(bool update_history) {
  particles_.clear_forces();
  overlap_ = forces_.add(particles_, box_, list_, history_, settings_.dt, update_history);
  gravity_.add(particles_);
  if (external_) external_(particles_, box_);
  check_overlap();
}

void Simulation::check_overlap() const {
  if (overlap_.deepest > settings_.max_overlap_fraction) {
    // Reported by id, which a sort does not change (the index may differ between runs).
    const auto i = static_cast<int>(particles_.id()[static_cast<std::size_t>(overlap_.i)]);
    const auto j = static_cast<int>(particles_.id()[static_cast<std::size_t>(overlap_.j)]);
    throw BlowUpError(step_, i, j,
                      "overlap of particles " + std::to_string(i) + " and " + std::to_string(j) +
                          " is " + number(overlap_.deepest) + " of r_i + r_j (limit " +
                          number(settings_.max_overlap_fraction) +
                          "): dt too long for k_n and the impact speed?");
  }
}

void Simulation::check_finite() const {
  const auto x = particles_.position();
  const auto v = particles_.velocity();
  const auto w = particles_.angular_velocity();
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    // One test per grain: a NaN or an infinity anywhere makes the sum non-finite.
    const double sum =
        x[i].x + x[i].y + x[i].z + v[i].x + v[i].y + v[i].z + w[i].x + w[i].y + w[i].z;
    if (!std::isfinite(sum)) {
      const auto id = static_cast<int>(particles_.id()[i]);
      throw BlowUpError(step_, id, -1,
                        "particle " + std::to_string(id) +
                            " has a non-finite position, velocity or angular velocity");
    }
  }
}

void Simulation::serial_run(std::int64_t steps) {
  // The first half of the first step; the rest of each step and the first half of the next one
  // go in one pass (step_seam.hpp) unless the step needs every sum first.
  integrator_.initial_integrate(particles_);
  bool moved = list_.needs_rebuild(particles_.position());
  particles_.clear_forces();
  for (std::int64_t s = 0; s < steps; ++s) {
    ++step_;
    if (moved) {
      check_finite();
      rebuild();
    }
    overlap_ = forces_.add(particles_, box_, list_, history_, settings_.dt, true);
    const bool last_step = s + 1 == steps;
    if (last_step || external_ || overlap_.deepest > settings_.max_overlap_fraction) {
      gravity_.add(particles_);
      if (external_) external_(particles_, box_);
      check_overlap();
      integrator_.final_integrate(particles_);
      if (last_step) break;
      integrator_.initial_integrate(particles_);
      moved = list_.needs_rebuild(particles_.position());
      particles_.clear_forces();
    } else {
      moved = close_and_open_step(particles_, 0, particles_.size(), gravity_, integrator_, list_);
    }
  }
}

void Simulation::split_blocks() {
  const bool measured =
      std::all_of(speeds_.begin(), speeds_.end(), [](double v) { return v > 0.0; });
  if (measured) {
    blocks_.split(speeds_);
  } else {
    blocks_.split(std::vector<double>(speeds_.size(), 1.0));
  }
}

void Simulation::threaded_run(std::int64_t steps) {
#ifdef _OPENMP
  const std::size_t n = particles_.size();
  const int requested = settings_.threads;
  border_terms_.resize(static_cast<std::size_t>(requested));
  row_buffers_.resize(static_cast<std::size_t>(requested));
  std::vector<OverlapReport> reports(static_cast<std::size_t>(requested));
  std::vector<double> seconds(static_cast<std::size_t>(requested), 0.0);  // contact loop times
  // Whether a grain of thread t moved beyond skin/2: step s writes row s % 2 and the next step
  // reads it, so a thread that runs ahead into the next step does not clear what another still
  // reads (the two-thread step has no barrier between the two).
  std::vector<unsigned char> moved_rows(2 * static_cast<std::size_t>(requested), 0);
  const auto moved = [&](std::int64_t step, std::size_t t) -> unsigned char& {
    return moved_rows[static_cast<std::size_t>(step & 1) * moved_rows.size() / 2 + t];
  };
  // The two-thread step: the first thread's work and busy time of step s, in slot s % 2, read by
  // the second during step s + 1.
  std::array<double, 2> first_work{0.0, 0.0};
  std::array<double, 2> first_seconds{0.0, 0.0};
  std::atomic<std::int64_t> contacts_done{-1};  // the last step whose first block is done
  // Fixed shares of the per-grain work where it is not claimed (the first half of a run's first
  // step, gravity before an external force): equal numbers of mobile grains (the frozen base
  // comes first in a chute and costs nothing to integrate); recounted after a sort.
  std::vector<std::size_t> shares(static_cast<std::size_t>(requested) + 1, 0);
  const auto share_out = [&] {
    const std::size_t threads = shares.size() - 1;
    for (std::size_t t = 0; t < threads; ++t) {
      shares[t + 1] = mobile_share(particles_.frozen(), t, threads).second;
    }
  };
  share_out();
  constexpr std::size_t kGrainChunk = 64;  // a few microseconds of per-grain work
  WorkClaims claims;
  std::vector<std::size_t> homes(static_cast<std::size_t>(requested) + 1, n);
  std::atomic<std::int64_t> border_added{-1};  // the last step whose border terms are added
  std::optional<SpinBarrier> barrier;          // for the threads OpenMP grants
  std::exception_ptr error;
  bool stop = false;  // written by thread 0 only, read by all after a barrier
  // Written by thread 1 of two only, before the barrier that starts the next step, and read by all
  // after it: the two-thread step has no barrier of its own where `stop` could be read.
  bool step_failed = false;
  int used = 1;
  // Runs `what` on thread 0, turning an exception into a stop of every thread.
  const auto on_thread_zero = [&](int t, const auto& what) {
    if (t != 0) return;
    try {
      what();
    } catch (...) {
      error = std::current_exception();
      stop = true;
    }
  };
  Vec3* const force = particles_.force().data();
  Vec3* const torque = particles_.torque().data();
  // The next step's split: each thread's share of the work in proportion to its speed (work per
  // second of its contact loop; on two threads of its whole step), smoothed over some tens of
  // steps. The sums do not depend on it.
  const auto update_speed = [&](std::size_t k, double work, double busy_seconds) {
    if (work > 0.0 && busy_seconds > 0.0) {
      const double measured = work / busy_seconds;
      const double old = speeds_[k];
      // A step where the thread lost its processor counts as half speed at most.
      speeds_[k] =
          old > 0.0 ? 0.95 * old + 0.05 * std::clamp(measured, 0.5 * old, 2.0 * old) : measured;
    }
  };
  const auto block_work = [&](int k) {
    const auto [first, last] = blocks_.rows(k);
    return blocks_.work(first, last);
  };
  const auto update_split = [&](std::size_t threads, const std::vector<double>& loop_seconds) {
    for (std::size_t k = 0; k < threads; ++k) {
      update_speed(k, block_work(static_cast<int>(k)), loop_seconds[k]);
    }
    split_blocks();
  };
  // The first half of a step for grains [b, e): kick and drift, their part of the rebuild test,
  // forces cleared.
  const auto first_half = [&](std::size_t b, std::size_t e, unsigned char& any_moved) {
    integrator_.initial_integrate(particles_, b, e);
    if (any_moved == 0 && list_.needs_rebuild(particles_.position(), b, e)) any_moved = 1;
    particles_.clear_forces(b, e);
  };
  // Gravity and the second half kick for grains [b, e), and unless it is the run's last step the
  // first half of the next one, in one pass (step_seam.hpp).
  const auto close_step = [&](std::size_t b, std::size_t e, bool last_step,
                              unsigned char& any_moved) {
    if (last_step) {
      gravity_.add(particles_, b, e);
      integrator_.final_integrate(particles_, b, e);
    } else if (close_and_open_step(particles_, b, e, gravity_, integrator_, list_)) {
      any_moved = 1;
    }
  };
#pragma omp parallel num_threads(requested)
  {
    const int t = omp_get_thread_num();
    const int nt = omp_get_num_threads();
    const auto ut = static_cast<std::size_t>(t);
    const auto unt = static_cast<std::size_t>(nt);
    // Rows of the list build: equal numbers.
    const std::size_t row_first = n * ut / unt;
    const std::size_t row_last = n * (ut + 1) / unt;
    ForceTarget target{force, torque, 0, &border_terms_[ut]};
    on_thread_zero(t, [&] {
      barrier.emplace(nt);
      if (nt != requested) {
        shares.resize(unt + 1);  // OpenMP granted fewer threads
        homes.resize(unt + 1);
        share_out();
      }
      if (!blocks_.planned_for(list_, nt)) blocks_.plan(list_, particles_.radius(), box_, nt);
      if (speeds_.size() != unt) speeds_.assign(unt, 0.0);  // not measured yet
      split_blocks();
    });
#pragma omp barrier
    // The first half of the first step, on the home ranges.
    moved(-1, ut) = 0;
    if (!stop) first_half(shares[ut], shares[ut + 1], moved(-1, ut));
    for (std::int64_t s = 0; s < steps && !stop; ++s) {
      barrier->arrive_and_wait();
      if (step_failed) break;
      if (t == 0) ++step_;
      bool rebuild_now = false;
      for (std::size_t b = 0; b < unt; ++b) rebuild_now = rebuild_now || moved(s - 1, b) != 0;
      if (rebuild_now) {
        // The blow-up check and the binning on one thread; rows found, copied and their history
        // carried over by each thread for its own grains.
        on_thread_zero(t, [&] {
          check_finite();
          box_.wrap(particles_.position());
          if (sort_due()) {
            sort_grains();
            share_out();  // a sort moves the frozen grains too
          }
          spare_list_.begin_build(particles_, box_, cells_, &list_);
        });
        barrier->arrive_and_wait();
        if (stop) break;
        spare_list_.build_rows(particles_, box_, cells_, row_first, row_last, row_buffers_[ut]);
        barrier->arrive_and_wait();
        on_thread_zero(t, [&] {
          spare_list_.count_rows();
          history_.begin_carry_over(list_, spare_list_);
        });
        barrier->arrive_and_wait();
        if (stop) break;
        spare_list_.copy_rows(row_first, row_buffers_[ut]);
        history_.carry_over_rows(list_, spare_list_, row_first, row_last);
        barrier->arrive_and_wait();
        on_thread_zero(t, [&] {
          history_.end_carry_over();
          std::swap(list_, spare_list_);
          blocks_.plan(list_, particles_.radius(), box_, nt);
          split_blocks();
        });
        barrier->arrive_and_wait();
        if (stop) break;
      }
      const bool last_step = s + 1 == steps;
      // The border grains are a thin layer when the grains are sorted in space (a fifth of the
      // second block at 2,443 grains); unsorted, block 0's pairs reach nearly every grain, the
      // second thread would integrate its grains only after the first's contacts, and the
      // chunked step below shares them instead.
      const std::size_t r1 = blocks_.rows(1 % nt).first;
      const std::size_t d1 = blocks_.direct_from(1 % nt);
      if (nt == 2 && !external_ && 2 * (d1 - r1) <= n - r1) {
        // Two threads, no external force: each thread's own grains as soon as its contacts are
        // done, no barrier in between. Block 0's pairs reach the grains [0, d1), block 1's the
        // grains [r1, n) (r1 <= d1: ForceBlocks). So the first thread alone writes and reads the
        // grains [0, r1), the second the grains [d1, n). The border grains [r1, d1) get the
        // first's terms directly and the second's listed; the second adds those and integrates
        // the border grains once the first's contacts are done: every grain gets the serial order
        // of terms. The border grains stay with the thread whose rows they are (the first only
        // reads them as partners, which the processor overlaps; rows read from the other's cache
        // cost 12% more contact time), and no grain changes thread (a grain integrated by the
        // other thread cost 8 times as much: bench/README.md). The split balances the threads'
        // whole busy time (contacts and grains), measured.
        const auto [row_begin, row_end] = blocks_.rows(t);
        const double work = block_work(t);
        target.direct_from = blocks_.direct_from(t);
        border_terms_[ut].clear();
        const auto started = std::chrono::steady_clock::now();
        const auto since = [](std::chrono::steady_clock::time_point from) {
          return std::chrono::duration<double>(std::chrono::steady_clock::now() - from).count();
        };
        reports[ut] = forces_.add_rows(particles_, box_, list_, history_, settings_.dt, true,
                                       row_begin, row_end, target);
        const double limit = settings_.max_overlap_fraction;
        if (t == 0) contacts_done.store(s, std::memory_order_release);
        moved(s, ut) = 0;
        // Past the overlap limit the run stops at this step (below): nothing more is integrated.
        if (reports[ut].deepest <= limit) {
          close_step(t == 0 ? 0 : d1, t == 0 ? r1 : n, last_step, moved(s, ut));
        }
        if (t == 0) {
          first_work[static_cast<std::size_t>(s & 1)] = work;
          first_seconds[static_cast<std::size_t>(s & 1)] = since(started);
          continue;
        }
        // The wait is not work: the split must not see it as a slow thread.
        const double before_wait = since(started);
        while (contacts_done.load(std::memory_order_acquire) != s) spin_pause();
        const auto resumed = std::chrono::steady_clock::now();
        overlap_ = merge(reports[0], reports[1]);
        if (overlap_.deepest > limit) {
          // The run stops at this step; the first thread learns it after the next barrier.
          try {
            check_overlap();
          } catch (...) {
            error = std::current_exception();
          }
          step_failed = true;
          continue;
        }
        add_border_terms(border_terms_[1], force, torque);
        close_step(r1, d1, last_step, moved(s, 1));
        // The first thread has read this step's blocks (before its contacts were done), so the
        // split may move; its busy time is that of the step before (that slot is not written
        // again before the next barrier).
        update_speed(1, work, before_wait + since(resumed));
        if (s > 0) {
          const auto previous = static_cast<std::size_t>((s - 1) & 1);
          update_speed(0, first_work[previous], first_seconds[previous]);
        }
        split_blocks();
        continue;
      }
      // More than two threads, an external force, or two threads on grains unsorted in space.
      // Every claim of the last step was made before the barrier above. Each thread's home range
      // for the per-grain work is its block of rows: the grains whose contacts it has just
      // computed (in its cache).
      if (t == 0) {
        for (int k = 0; k < nt; ++k) homes[static_cast<std::size_t>(k)] = blocks_.rows(k).first;
        homes[unt] = n;
        claims.reset(homes, kGrainChunk);
      }
      // The contacts of the own block of rows, timed for the next split.
      const auto [row_begin, row_end] = blocks_.rows(t);
      target.direct_from = blocks_.direct_from(t);
      border_terms_[ut].clear();
      const auto started = std::chrono::steady_clock::now();
      reports[ut] = forces_.add_rows(particles_, box_, list_, history_, settings_.dt, true,
                                     row_begin, row_end, target);
      seconds[ut] =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      barrier->arrive_and_wait();
      OverlapReport total;
      for (std::size_t b = 0; b < unt; ++b) total = merge(total, reports[b]);
      if (t == 0) overlap_ = total;
      const bool check_all = external_ || total.deepest > settings_.max_overlap_fraction;
      moved(s, ut) = 0;
      std::size_t b = 0;
      std::size_t e = 0;
      int owner = 0;
      // The border terms go after all direct ones, in thread order: the serial loop's order.
      if (nt == 2 && !check_all) {
        // Two threads with grains unsorted in space: the second adds its own terms (they are in
        // its cache, and nearly all of its terms are border terms then) and marks them added; the
        // first updates the split meanwhile and takes chunks of the second's grains only after
        // the mark.
        if (t == 1) {
          add_border_terms(border_terms_[1], force, torque);
          border_added.store(s, std::memory_order_release);
        } else {
          update_split(unt, seconds);
        }
        while (claims.claim(t, b, e, owner)) {
          if (owner != t && t == 0) {
            while (border_added.load(std::memory_order_acquire) != s) spin_pause();
          }
          close_step(b, e, last_step, moved(s, ut));
        }
        continue;
      }
      if (t == 0) {
        for (std::size_t k = 1; k < unt; ++k) add_border_terms(border_terms_[k], force, torque);
        update_split(unt, seconds);
      }
      barrier->arrive_and_wait();
      if (check_all) {
        // The external force and the overlap check, by one thread, need every sum first.
        gravity_.add(particles_, shares[ut], shares[ut + 1]);
        barrier->arrive_and_wait();
        on_thread_zero(t, [&] {
          if (external_) external_(particles_, box_);
          check_overlap();
        });
        barrier->arrive_and_wait();
        if (stop) break;
        // The second half kick, and the first half of the next step, claimed in chunks.
        while (claims.claim(t, b, e)) {
          integrator_.final_integrate(particles_, b, e);
          if (!last_step) first_half(b, e, moved(s, ut));
        }
      } else {
        // Sums, second half kick and the first half of the next step, grain by grain: the
        // chunks are claimed, so that a thread done early takes over the rest of another's.
        while (claims.claim(t, b, e)) close_step(b, e, last_step, moved(s, ut));
      }
    }
    if (t == 0) used = nt;
  }
  threads_used_ = used;
  if (error) std::rethrow_exception(error);
#else
  serial_run(steps);
#endif
}

void Simulation::set_incline(double incline_radians) {
  gravity_ = Gravity(incline_radians, settings_.g);
  settings_.incline = incline_radians;
}

void Simulation::run(std::int64_t steps) {
  if (settings_.threads > 1 && steps > 0) {
    threaded_run(steps);
    return;
  }
  threads_used_ = 1;
  if (steps > 0) serial_run(steps);
}

EnergyBreakdown Simulation::energy() const {
  EnergyBreakdown e;
  const auto x = particles_.position();
  const auto v = particles_.velocity();
  const auto w = particles_.angular_velocity();
  const auto m = particles_.mass();
  const auto inertia = particles_.inertia();
  const auto radius = particles_.radius();
  const auto frozen = particles_.frozen();
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    if (frozen[i] != 0) continue;
    e.translational += 0.5 * m[i] * norm2(v[i]);
    e.rotational += 0.5 * inertia[i] * norm2(w[i]);
    e.gravitational -= m[i] * dot(gravity_.acceleration(), x[i]);
  }
  const auto offsets = list_.offsets();
  const auto partners = list_.partners();
  const auto shear = history_.shear();
  for (std::size_t i = 0; i < list_.rows(); ++i) {
    for (auto k = static_cast<std::size_t>(offsets[i]);
         k < static_cast<std::size_t>(offsets[i + 1]); ++k) {
      const auto j = static_cast<std::size_t>(partners[k]);
      const double r = norm(box_.minimum_image(x[i] - x[j]));
      const double overlap = radius[i] + radius[j] - r;
      if (overlap > 0.0) e.elastic += forces_.law().elastic_energy(overlap, shear[k]);
    }
  }
  return e;
}

}  // namespace segrheo::dem
