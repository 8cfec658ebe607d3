#include "segrheo/dem/engine/work_claims.hpp"

#include <initializer_list>
#include <stdexcept>
#include <string>

namespace segrheo::dem {
namespace {

constexpr std::uint64_t kLow = 0xffffffffULL;

std::uint64_t pack(std::uint64_t front, std::uint64_t back) { return front | (back << 32); }

}  // namespace

void WorkClaims::reset(std::span<const std::size_t> starts, std::size_t chunk) {
  if (starts.size() < 2 || chunk < 1) {
    throw std::invalid_argument("WorkClaims::reset: " + std::to_string(starts.size()) +
                                " range starts, chunk " + std::to_string(chunk) +
                                ". Violated constraint: at least 2 starts and chunk >= 1");
  }
  for (std::size_t t = 0; t + 1 < starts.size(); ++t) {
    if (starts[t] > starts[t + 1] || starts[t + 1] > kLow) {
      throw std::invalid_argument("WorkClaims::reset: range " + std::to_string(t) + " is [" +
                                  std::to_string(starts[t]) + ", " + std::to_string(starts[t + 1]) +
                                  "). Violated constraint: ordered starts below 2^32");
    }
  }
  const int threads = static_cast<int>(starts.size()) - 1;
  if (threads != threads_) {
    ranges_ = std::make_unique<Range[]>(static_cast<std::size_t>(threads));
    threads_ = threads;
  }
  for (std::size_t t = 0; t + 1 < starts.size(); ++t) {
    ranges_[t].bounds.store(pack(starts[t], starts[t + 1]), std::memory_order_relaxed);
  }
  chunk_ = chunk;
}

bool WorkClaims::claim_front(Range& range, std::size_t& begin, std::size_t& end) const {
  std::uint64_t bounds = range.bounds.load(std::memory_order_relaxed);
  for (;;) {
    const std::uint64_t front = bounds & kLow;
    const std::uint64_t back = bounds >> 32;
    if (front >= back) return false;
    const std::uint64_t next = back - front > chunk_ ? front + chunk_ : back;
    // Relaxed: the claim only divides the work; the data it covers is ordered by the barriers.
    if (range.bounds.compare_exchange_weak(bounds, pack(next, back), std::memory_order_relaxed)) {
      begin = front;
      end = next;
      return true;
    }
  }
}

bool WorkClaims::claim_back(Range& range, std::size_t& begin, std::size_t& end) const {
  std::uint64_t bounds = range.bounds.load(std::memory_order_relaxed);
  for (;;) {
    const std::uint64_t front = bounds & kLow;
    const std::uint64_t back = bounds >> 32;
    if (front >= back) return false;
    const std::uint64_t next = back - front > chunk_ ? back - chunk_ : front;
    if (range.bounds.compare_exchange_weak(bounds, pack(front, next), std::memory_order_relaxed)) {
      begin = next;
      end = back;
      return true;
    }
  }
}

bool WorkClaims::claim(int thread, std::size_t& begin, std::size_t& end, int& owner) {
  if (thread < 0 || thread >= threads_) {
    throw std::out_of_range("WorkClaims::claim: thread " + std::to_string(thread) + " of " +
                            std::to_string(threads_));
  }
  owner = thread;
  if (claim_front(ranges_[static_cast<std::size_t>(thread)], begin, end)) return true;
  // Then the others, nearest first: t + 1, t - 1, t + 2, ... (modulo the number of threads).
  for (int distance = 1; distance < threads_; ++distance) {
    for (const int sign : {1, -1}) {
      const int other = ((thread + sign * distance) % threads_ + threads_) % threads_;
      owner = other;
      if (claim_back(ranges_[static_cast<std::size_t>(other)], begin, end)) return true;
      if (2 * distance == threads_) break;  // t + d and t - d are the same thread
    }
  }
  return false;
}

}  // namespace segrheo::dem
