#include "segrheo/dem/engine/contact_forces.hpp"

#include <algorithm>
#include <stdexcept>

namespace segrheo::dem {

OverlapReport merge(const OverlapReport& a, const OverlapReport& b) {
  OverlapReport r = a.deepest >= b.deepest ? a : b;
  r.contacts = a.contacts + b.contacts;
  return r;
}

void add_border_terms(std::span<const BorderTerm> terms, Vec3* force, Vec3* torque) {
  for (const BorderTerm& term : terms) {
    force[term.grain] += term.force;
    torque[term.grain] += term.torque;
  }
}

namespace {

// Aligned to a cache line: placed 16 bytes off one, where the linker happened to put it, one
// thread ran at 1.45-1.55e7 particle-steps/s instead of 1.59-1.61e7 (bench/README.md); aligned,
// it runs alike wherever it lands.
template <bool kSums>
[[gnu::aligned(64)]] OverlapReport add_rows_to(const HookeHistory& contact_law,
                                               ParticleStore& particles, const Box& box,
                                               const NeighbourList& list, ContactHistory& history,
                                               double dt, bool update_history,
                                               std::size_t row_begin, std::size_t row_end,
                                               const ForceTarget& target) {
  // Local copies: the force arrays are written through plain pointers, which could otherwise
  // alias the law's and the box's members and force the compiler to reload them every pair.
  const HookeHistory law = contact_law;
  const Box local_box = box;
  const Vec3* position = particles.position().data();
  const Vec3* velocity = particles.velocity().data();
  const Vec3* omega = particles.angular_velocity().data();
  const double* radius = particles.radius().data();
  const double* inverse_mass = particles.inverse_mass().data();
  const int* offsets = list.offsets().data();
  const int* partners = list.partners().data();
  Vec3* shear = history.shear().data();
  Vec3* const force = target.force;
  Vec3* const torque = target.torque;
  const std::size_t direct_from = target.direct_from;
  std::vector<BorderTerm>* const border = target.border;
  const PartialSums sums = kSums ? *target.sums : PartialSums{};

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
        ti -= ri * pf.n_cross_ft;
        if (kSums && j >= sums.from) {
          const std::size_t slot = j - sums.from;
          if (sums.seen[slot] == 0) {
            sums.seen[slot] = 1;
            sums.force[slot] = Vec3{} - pf.force;
            sums.torque[slot] = Vec3{} - rj * pf.n_cross_ft;
          } else {
            sums.force[slot] -= pf.force;
            sums.torque[slot] -= rj * pf.n_cross_ft;
          }
        } else if (j >= direct_from) [[likely]] {
          force[j] -= pf.force;
          torque[j] -= rj * pf.n_cross_ft;
        } else {
          // x - y and x + (-y) round alike: the later sum gives the serial loop's bits.
          border->push_back(BorderTerm{j, -pf.force, -(rj * pf.n_cross_ft)});
        }
        if (pf.overlap > report.deepest * radius_sum) {  // a division only for a new deepest
          report.deepest = pf.overlap / radius_sum;
          report.i = static_cast<int>(i);
          report.j = static_cast<int>(j);
        }
      }
      report.contacts += static_cast<int>(touching);
    }
    if (i >= direct_from) [[likely]] {
      force[i] += fi;
      torque[i] += ti;
    } else {
      border->push_back(BorderTerm{i, fi, ti});
    }
  }
  return report;
}

}  // namespace

void store_partial_sums(const PartialSums& sums, std::size_t count, Vec3* force, Vec3* torque) {
  for (std::size_t k = 0; k < count; ++k) {
    if (sums.seen[k] != 0) {
      force[sums.from + k] = sums.force[k];
      torque[sums.from + k] = sums.torque[k];
    }
  }
}

OverlapReport ContactForces::add_rows(ParticleStore& particles, const Box& box,
                                      const NeighbourList& list, ContactHistory& history, double dt,
                                      bool update_history, std::size_t row_begin,
                                      std::size_t row_end, const ForceTarget& target) const {
  if (target.sums != nullptr) {
    return add_rows_to<true>(law_, particles, box, list, history, dt, update_history, row_begin,
                             row_end, target);
  }
  return add_rows_to<false>(law_, particles, box, list, history, dt, update_history, row_begin,
                            row_end, target);
}

OverlapReport ContactForces::add(ParticleStore& particles, const Box& box,
                                 const NeighbourList& list, ContactHistory& history, double dt,
                                 bool update_history) const {
  if (list.rows() != particles.size() || history.shear().size() != list.pairs()) {
    throw std::logic_error("ContactForces: list or history does not match the particles");
  }
  Vec3* const force = particles.force().data();
  Vec3* const torque = particles.torque().data();
  return add_rows(particles, box, list, history, dt, update_history, 0, particles.size(),
                  ForceTarget{force, torque, 0, nullptr});
}

}  // namespace segrheo::dem
