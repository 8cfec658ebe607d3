// WorkClaims: per-grain work of a threaded step shared out in chunks. The grains [0, n) are split
// into one home range per thread; a thread takes chunks from the front of its own range and, once
// that is empty, from the back of the others' (the nearest thread first). Each grain is thus mostly
// handled by the same thread step after step (its data stays in that core's cache), while a thread
// that the machine slows down leaves the rest of its range to the others instead of holding them
// at the next barrier: on this project's shared virtual machines a core's speed changes by up to
// a third for seconds at a time (bench/README.md). Only for work whose result does not depend on
// which thread does it (each grain's update is independent of the others').
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>

namespace segrheo::dem {

class WorkClaims {
 public:
  // Home ranges [starts[t], starts[t + 1]) for threads t = 0 .. starts.size() - 2, handed out in
  // chunks of `chunk` (>= 1) grains; starts non-decreasing, below 2^32. Not thread-safe: call it
  // on one thread, with a barrier between it and any claim.
  void reset(std::span<const std::size_t> starts, std::size_t chunk);

  // The next chunk [begin, end) for `thread`, from the home range of thread `owner`; false once
  // every grain is claimed. Thread-safe.
  bool claim(int thread, std::size_t& begin, std::size_t& end, int& owner);
  bool claim(int thread, std::size_t& begin, std::size_t& end) {
    int owner = 0;
    return claim(thread, begin, end, owner);
  }

  [[nodiscard]] int threads() const { return threads_; }

 private:
  // A range's unclaimed part [front, back), packed front | back << 32 so that one compare-exchange
  // moves either end. Each on its own cache line: the owner claims from its range every chunk.
  struct alignas(64) Range {
    std::atomic<std::uint64_t> bounds{0};
  };
  bool claim_front(Range& range, std::size_t& begin, std::size_t& end) const;
  bool claim_back(Range& range, std::size_t& begin, std::size_t& end) const;

  std::unique_ptr<Range[]> ranges_;
  int threads_ = 0;
  std::uint64_t chunk_ = 1;
};

}  // namespace segrheo::dem
