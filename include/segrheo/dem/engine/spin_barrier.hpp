// SpinBarrier: the barrier of the threaded step (Simulation::run). libgomp's `omp barrier` ends
// every wait with a futex wake-up, a system call, which on this project's virtual machines costs
// about 1.3 us even when no thread sleeps (bench/README.md); the 2,400-grain chute takes 0.1 ms a
// step on two threads, with two barriers. This one spins on a shared counter first and sleeps
// (std::atomic::wait, a futex) only after that; the last thread to arrive wakes sleepers only
// when there are any. How long it spins follows OMP_WAIT_POLICY as libgomp does: PASSIVE sleeps
// at once (the tests run so, on machines shared with other work), ACTIVE spins on, and unset
// spins about a millisecond, longer than the serial part of a list build, the longest wait of a
// step. With more threads than processors it sleeps almost at once: a spinning thread would keep
// the one it waits for off the processor.
#pragma once

#include <atomic>
#include <cstdint>

namespace segrheo::dem {

// One pause of a spin loop: x86's PAUSE, which tells the core (and a hypervisor) that the thread
// is waiting; nothing on other processors.
inline void spin_pause() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

class SpinBarrier {
 public:
  // threads >= 1 take part; each calls arrive_and_wait() the same number of times.
  explicit SpinBarrier(int threads);

  // Returns once every thread has arrived. Whatever a thread wrote before arriving is visible to
  // every thread after it returns (release on arrival, acquire on leaving).
  void arrive_and_wait();

  // Pause instructions spun before sleeping (from OMP_WAIT_POLICY and the processor count).
  [[nodiscard]] std::int64_t spins_before_sleep() const { return spins_before_sleep_; }

 private:
  alignas(64) std::atomic<int> arrived_{0};
  alignas(64) std::atomic<std::uint32_t> generation_{0};
  int threads_;
  std::int64_t spins_before_sleep_;
};

}  // namespace segrheo::dem
