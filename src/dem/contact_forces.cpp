#include "segrheo/dem/contact_forces.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace segrheo::dem {
namespace {

OverlapReport deeper(const OverlapReport& a, const OverlapReport& b) {
  OverlapReport r = a.deepest >= b.deepest ? a : b;
  r.contacts = a.contacts + b.contacts;
  return r;
}

// First row of block t of `blocks`, splitting the pairs (not the rows) evenly.
std::size_t block_start(const NeighbourList& list, int t, int blocks) {
  const auto offsets = list.offsets();
  const double target = static_cast<double>(list.pairs()) * t / blocks;
  const auto it = std::lower_bound(offsets.begin(), offsets.end() - 1, target,
                                   [](int o, double v) { return static_cast<double>(o) < v; });
  return static_cast<std::size_t>(it - offsets.begin());
}

}  // namespace

ContactForces::ContactForces(const HookeHistory& law, int threads) : law_(law), threads_(1) {
  set_threads(threads);
}

void ContactForces::set_threads(int threads) {
  if (threads < 1) {
    throw std::invalid_argument("ContactForces: threads = " + std::to_string(threads) +
                                ". Violated constraint: threads >= 1");
  }
#ifdef _OPENMP
  threads_ = threads;
#else
  threads_ = 1;
#endif
}

OverlapReport ContactForces::add_rows(ParticleStore& particles, const Box& box,
                                      const NeighbourList& list, ContactHistory& history, double dt,
                                      bool update_history, std::size_t row_begin,
                                      std::size_t row_end, Vec3* force, Vec3* torque) const {
  // Local copies: the force arrays are written through plain pointers, which could otherwise
  // alias the law's and the box's members and force the compiler to reload them every pair.
  const HookeHistory law = law_;
  const Box local_box = box;
  const Vec3* position = particles.position().data();
  const Vec3* velocity = particles.velocity().data();
  const Vec3* omega = particles.angular_velocity().data();
  const double* radius = particles.radius().data();
  const double* inverse_mass = particles.inverse_mass().data();
  const int* offsets = list.offsets().data();
  const int* partners = list.partners().data();
  Vec3* shear = history.shear().data();

  constexpr std::size_t kChunk = 32;
  Vec3 separation[kChunk];
  double distance2[kChunk];
  std::size_t entry[kChunk];
  OverlapReport report;
  for (std::size_t i = row_begin; i < row_end; ++i) {
    const auto k_begin = static_cast<std::size_t>(offsets[i]);
    const auto k_end = static_cast<std::size_t>(offsets[i + 1]);
    if (k_begin == k_end) continue;
    const Vec3 xi = position[i];
    const Vec3 vi = velocity[i];
    const Vec3 wi = omega[i];
    const double ri = radius[i];
    const double inv_mi = inverse_mass[i];
    Vec3 fi{}, ti{};
    // Two passes over each chunk of the row. Most listed pairs are not touching (the skin), and
    // which ones are is unpredictable: a branch on it mispredicts often. The first pass finds the
    // touching entries without branching (their separations go to a small buffer, the history of
    // the others is zeroed by multiplying it by 0); the second does the contacts.
    for (std::size_t chunk = k_begin; chunk < k_end; chunk += kChunk) {
      const std::size_t chunk_end = std::min(k_end, chunk + kChunk);
      std::size_t touching = 0;
      for (std::size_t k = chunk; k < chunk_end; ++k) {
        const auto j = static_cast<std::size_t>(partners[k]);
        const Vec3 d = local_box.minimum_image(xi - position[j]);
        const double rsq = norm2(d);
        const double radius_sum = ri + radius[j];
        const bool touches = rsq < radius_sum * radius_sum;
        // A lost contact (or one never made) starts afresh next time: s = 0.
        shear[k] *= touches ? 1.0 : 0.0;
        separation[touching] = d;
        distance2[touching] = rsq;
        entry[touching] = k;
        touching += touches ? 1 : 0;
      }
      for (std::size_t c = 0; c < touching; ++c) {
        const std::size_t k = entry[c];
        const auto j = static_cast<std::size_t>(partners[k]);
        const double rj = radius[j];
        const double radius_sum = ri + rj;
        // Reduced mass; against a frozen grain (mobility 0) the mobile grain's own mass (LAMMPS).
        // Two frozen grains are never listed, unless one was frozen since the last build.
        const double mobility = inv_mi + inverse_mass[j];
        if (mobility == 0.0) continue;
        const double m_eff = 1.0 / mobility;
        const PairForce pf =
            law.evaluate(separation[c], distance2[c], radius_sum, vi - velocity[j],
                         ri * wi + rj * omega[j], m_eff, dt, update_history, shear[k]);
        fi += pf.force;
        force[j] -= pf.force;
        ti -= ri * pf.n_cross_ft;
        torque[j] -= rj * pf.n_cross_ft;
        if (pf.overlap > report.deepest * radius_sum) {  // a division only for a new deepest
          report.deepest = pf.overlap / radius_sum;
          report.i = static_cast<int>(i);
          report.j = static_cast<int>(j);
        }
      }
      report.contacts += static_cast<int>(touching);
    }
    force[i] += fi;
    torque[i] += ti;
  }
  return report;
}

OverlapReport ContactForces::add(ParticleStore& particles, const Box& box,
                                 const NeighbourList& list, ContactHistory& history, double dt,
                                 bool update_history) {
  if (list.rows() != particles.size() || history.shear().size() != list.pairs()) {
    throw std::logic_error("ContactForces: list or history does not match the particles");
  }
  Vec3* force = particles.force().data();
  Vec3* torque = particles.torque().data();
  const std::size_t n = particles.size();
  threads_used_ = 1;
  if (threads_ == 1 || list.pairs() == 0) {
    return add_rows(particles, box, list, history, dt, update_history, 0, n, force, torque);
  }
#ifdef _OPENMP
  const auto extra = static_cast<std::size_t>(threads_ - 1);
  force_buffers_.resize(extra);
  torque_buffers_.resize(extra);
  std::vector<OverlapReport> reports(static_cast<std::size_t>(threads_));
  int used = 1;
#pragma omp parallel num_threads(threads_)
  {
    // Two synchronisations a step besides the fork: the barrier before the reduction, and the
    // join (a loaded machine makes each one expensive: see tests/dem/CMakeLists.txt).
    const int t = omp_get_thread_num();
    const int nt = omp_get_num_threads();
    if (t == 0) used = nt;
    const std::size_t begin = block_start(list, t, nt);
    const std::size_t end = t + 1 == nt ? n : block_start(list, t + 1, nt);
    Vec3* f = force;
    Vec3* tq = torque;
    if (t > 0) {
      auto& fb = force_buffers_[static_cast<std::size_t>(t - 1)];
      auto& tb = torque_buffers_[static_cast<std::size_t>(t - 1)];
      fb.assign(n, Vec3{});
      tb.assign(n, Vec3{});
      f = fb.data();
      tq = tb.data();
    }
    reports[static_cast<std::size_t>(t)] =
        add_rows(particles, box, list, history, dt, update_history, begin, end, f, tq);
#pragma omp barrier
    // Reduction into the store, grain by grain, adding the buffers in thread order.
#pragma omp for schedule(static) nowait
    for (std::size_t i = 0; i < n; ++i) {
      for (int b = 1; b < nt; ++b) {
        force[i] += force_buffers_[static_cast<std::size_t>(b - 1)][i];
        torque[i] += torque_buffers_[static_cast<std::size_t>(b - 1)][i];
      }
    }
  }
  threads_used_ = used;
  OverlapReport total;
  for (int t = 0; t < used; ++t) total = deeper(total, reports[static_cast<std::size_t>(t)]);
  return total;
#else
  return add_rows(particles, box, list, history, dt, update_history, 0, n, force, torque);
#endif
}

}  // namespace segrheo::dem
