#include "segrheo/dem/engine/step_seam.hpp"

#if defined(__x86_64__) || defined(__i386__)
#include <cpuid.h>
#define SEGRHEO_HAVE_PREFETCHW 1
#endif

namespace segrheo::dem {
namespace {

// Grains a prefetch is ahead of the loop: a few lines of each array (bench/README.md: 6 to 24
// gave the same).
constexpr std::size_t kPrefetchAhead = 8;

template <bool kPrefetch>
[[gnu::always_inline]] inline bool close_and_open(ParticleStore& particles, std::size_t begin,
                                                  std::size_t end, const Gravity& gravity,
                                                  const VelocityVerlet& integrator,
                                                  const NeighbourList& list) {
  const double dt = integrator.dt();
  const double half = 0.5 * dt;
  const auto x = particles.position();
  const auto v = particles.velocity();
  const auto w = particles.angular_velocity();
  const auto f = particles.force();
  const auto t = particles.torque();
  const auto mass = particles.mass();
  const auto inv_m = particles.inverse_mass();
  const auto inv_inertia = particles.inverse_inertia();
  const auto frozen = particles.frozen();
  const auto reference = list.reference_positions();
  const Vec3 g = gravity.acceleration();
  const double limit2 = list.rebuild_distance2();
  bool moved = reference.size() != x.size();
  for (std::size_t i = begin; i < end; ++i) {
    if constexpr (kPrefetch) {
      if (i + kPrefetchAhead < end) {
        for (const Vec3* a : {x.data(), v.data(), w.data()}) {
          __builtin_prefetch(a + i + kPrefetchAhead, 1, 3);
        }
      }
    }
    if (frozen[i] == 0) {
      // Locals, so that the compiler keeps them in registers (the arrays may alias, as far as it
      // knows); the operations are those of the separate passes, in their order.
      Vec3 fi = f[i];
      fi += mass[i] * g;  // Gravity::add
      const double kick = half * inv_m[i];
      const double spin = half * inv_inertia[i];
      const Vec3 ti = t[i];
      Vec3 vi = v[i];
      Vec3 wi = w[i];
      vi += kick * fi;  // VV2
      wi += spin * ti;
      vi += kick * fi;  // VV1 of the next step
      wi += spin * ti;
      const Vec3 xi = x[i] + dt * vi;
      v[i] = vi;
      w[i] = wi;
      x[i] = xi;
    }
    // Written as !(d2 <= limit) so that a NaN position also asks for the rebuild (and the check).
    if (!moved && !(norm2(x[i] - reference[i]) <= limit2)) moved = true;
    f[i] = Vec3{};
    t[i] = Vec3{};
  }
  return moved;
}

#ifdef SEGRHEO_HAVE_PREFETCHW
bool has_prefetchw() {
  unsigned a = 0, b = 0, c = 0, d = 0;
  return __get_cpuid(0x80000001U, &a, &b, &c, &d) != 0 && (c & bit_PRFCHW) != 0;
}

// Compiled for PREFETCHW: without it GCC turns a prefetch for write into a read prefetch, which
// leaves the line shared and the store still waiting.
__attribute__((target("prfchw"))) bool close_and_open_prefetching(
    ParticleStore& particles, std::size_t begin, std::size_t end, const Gravity& gravity,
    const VelocityVerlet& integrator, const NeighbourList& list) {
  return close_and_open<true>(particles, begin, end, gravity, integrator, list);
}
#endif

}  // namespace

bool close_and_open_step(ParticleStore& particles, std::size_t begin, std::size_t end,
                         const Gravity& gravity, const VelocityVerlet& integrator,
                         const NeighbourList& list, bool lines_elsewhere) {
#ifdef SEGRHEO_HAVE_PREFETCHW
  static const bool prefetchw = has_prefetchw();
  if (lines_elsewhere && prefetchw) {
    return close_and_open_prefetching(particles, begin, end, gravity, integrator, list);
  }
#else
  (void)lines_elsewhere;
#endif
  return close_and_open<false>(particles, begin, end, gravity, integrator, list);
}

}  // namespace segrheo::dem
