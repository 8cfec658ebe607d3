#include "segrheo/dem/engine/spin_barrier.hpp"

#include <cctype>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>

namespace segrheo::dem {
namespace {

// OMP_WAIT_POLICY, upper-cased ("" when unset).
std::string wait_policy() {
  const char* value = std::getenv("OMP_WAIT_POLICY");
  std::string policy = value == nullptr ? "" : value;
  for (char& c : policy) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return policy;
}

}  // namespace

SpinBarrier::SpinBarrier(int threads) : threads_(threads) {
  if (threads < 1) {
    throw std::invalid_argument("SpinBarrier: threads = " + std::to_string(threads) +
                                ". Violated constraint: threads >= 1");
  }
  const unsigned processors = std::thread::hardware_concurrency();
  const bool crowded = processors != 0 && static_cast<unsigned>(threads) > processors;
  const std::string policy = wait_policy();
  if (policy == "PASSIVE") {
    spins_before_sleep_ = 0;
  } else if (crowded) {
    spins_before_sleep_ = 100;
  } else if (policy == "ACTIVE") {
    spins_before_sleep_ = std::numeric_limits<std::int64_t>::max();
  } else {
    spins_before_sleep_ = 50000;  // a pause takes about 21 ns here: about 1 ms
  }
}

void SpinBarrier::arrive_and_wait() {
  // The generation is read before arriving: it cannot advance until this thread has arrived.
  const std::uint32_t generation = generation_.load(std::memory_order_relaxed);
  if (arrived_.fetch_add(1, std::memory_order_acq_rel) + 1 == threads_) {
    // The last one: reset the count for the next use, then let the others go. The release makes
    // the reset (and all the threads' writes, acquired through the count) visible to them.
    arrived_.store(0, std::memory_order_relaxed);
    generation_.store(generation + 1, std::memory_order_release);
    generation_.notify_all();  // no system call unless a thread sleeps (libstdc++)
    return;
  }
  for (std::int64_t spins = 0; spins < spins_before_sleep_; ++spins) {
    if (generation_.load(std::memory_order_acquire) != generation) return;
    spin_pause();
  }
  // wait() returns when the value differs from `generation` (it may also wake spuriously).
  while (generation_.load(std::memory_order_acquire) == generation) {
    generation_.wait(generation, std::memory_order_acquire);
  }
}

}  // namespace segrheo::dem
