// for_each_grain: body(i) for every grain i < n, split among `threads` OpenMP threads (static
// schedule) when threads > 1, and a plain loop otherwise. The plain loop matters: an OpenMP
// region with if(false) still outlines the body into a function, which cost the one-thread
// engine a third of its speed on 2,430 grains (bench/README.md). Each body must touch grain i
// only, so the result does not depend on the thread count.
#pragma once

#include <cstddef>

namespace segrheo::dem {

template <class Body>
inline void for_each_grain(std::size_t n, int threads, const Body& body) {
  if (threads <= 1) {
    for (std::size_t i = 0; i < n; ++i) body(i);
    return;
  }
#ifdef _OPENMP
#pragma omp parallel for num_threads(threads) schedule(static)
#endif
  for (std::size_t i = 0; i < n; ++i) body(i);
}

}  // namespace segrheo::dem
