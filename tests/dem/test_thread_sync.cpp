// The threaded step's synchronisation (Simulation::run): WorkClaims hands out every grain exactly
// once, own range first, and SpinBarrier holds every thread until all have arrived, with their
// writes visible afterwards. Run on std::threads, so also without OpenMP.
#include <gtest/gtest.h>

#include <stdlib.h>  // setenv, unsetenv (POSIX)

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "segrheo/dem/engine/spin_barrier.hpp"
#include "segrheo/dem/engine/work_claims.hpp"

namespace segrheo::dem {
namespace {

std::vector<std::pair<std::size_t, std::size_t>> claim_all(WorkClaims& claims, int thread) {
  std::vector<std::pair<std::size_t, std::size_t>> chunks;
  std::size_t b = 0, e = 0;
  while (claims.claim(thread, b, e)) chunks.emplace_back(b, e);
  return chunks;
}

TEST(WorkClaims, OneThreadTakesItsOwnRangeFrontFirstThenTheOthersFromTheBack) {
  WorkClaims claims;
  const std::vector<std::size_t> starts{0, 10, 25};
  claims.reset(starts, 4);
  EXPECT_EQ(claims.threads(), 2);
  const auto chunks = claim_all(claims, 1);
  const std::vector<std::pair<std::size_t, std::size_t>> expected{
      {10, 14}, {14, 18}, {18, 22}, {22, 25},  // its own range, from the front
      {6, 10},  {2, 6},   {0, 2}};             // thread 0's, from the back
  EXPECT_EQ(chunks, expected);
  std::size_t b = 0, e = 0;
  EXPECT_FALSE(claims.claim(0, b, e));
  // Each chunk names the range it came from.
  claims.reset(starts, 4);
  int owner = -1;
  ASSERT_TRUE(claims.claim(0, b, e, owner));
  EXPECT_EQ(owner, 0);
  for (int k = 0; k < 2; ++k) ASSERT_TRUE(claims.claim(0, b, e, owner));
  EXPECT_EQ(b, 8u);  // the last of its own: [8, 10)
  ASSERT_TRUE(claims.claim(0, b, e, owner));
  EXPECT_EQ(owner, 1);
  EXPECT_EQ(b, 21u);  // thread 1's, from the back
  EXPECT_EQ(e, 25u);
  // A reset hands everything out again.
  claims.reset(starts, 100);
  EXPECT_EQ(claim_all(claims, 0),
            (std::vector<std::pair<std::size_t, std::size_t>>{{0, 10}, {10, 25}}));
}

TEST(WorkClaims, NearerThreadsAreRobbedFirstAndEmptyRangesAreSkipped) {
  WorkClaims claims;
  // Four threads; thread 2's range is empty.
  claims.reset(std::vector<std::size_t>{0, 3, 6, 6, 9}, 3);
  const auto chunks = claim_all(claims, 1);
  // Own [3, 6), then thread 2 (empty), thread 0, thread 3.
  const std::vector<std::pair<std::size_t, std::size_t>> expected{{3, 6}, {0, 3}, {6, 9}};
  EXPECT_EQ(chunks, expected);
}

TEST(WorkClaims, ThreadsRacingForChunksClaimEveryGrainOnce) {
  constexpr std::size_t n = 200003;
  constexpr int threads = 4;
  std::vector<std::size_t> starts{0, 1000, 150000, 150001, n};  // very uneven home ranges
  WorkClaims claims;
  claims.reset(starts, 7);
  std::vector<std::atomic<int>> count(n);
  std::vector<std::size_t> grains(threads, 0);
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) {
    pool.emplace_back([&, t] {
      std::size_t b = 0, e = 0;
      while (claims.claim(t, b, e)) {
        for (std::size_t i = b; i < e; ++i) count[i].fetch_add(1, std::memory_order_relaxed);
        grains[static_cast<std::size_t>(t)] += e - b;
      }
    });
  }
  for (auto& th : pool) th.join();
  std::size_t wrong = 0;
  for (const auto& c : count) wrong += c.load() == 1 ? 0 : 1;
  EXPECT_EQ(wrong, 0u);
  std::size_t total = 0;
  for (const std::size_t g : grains) total += g;
  EXPECT_EQ(total, n);
}

TEST(WorkClaims, RejectsBadRangesAndThreads) {
  WorkClaims claims;
  EXPECT_THROW(claims.reset(std::vector<std::size_t>{0}, 4), std::invalid_argument);
  EXPECT_THROW(claims.reset(std::vector<std::size_t>{0, 5}, 0), std::invalid_argument);
  EXPECT_THROW(claims.reset(std::vector<std::size_t>{0, 5, 3}, 1), std::invalid_argument);
  EXPECT_THROW(claims.reset(std::vector<std::size_t>{0, std::size_t{1} << 33}, 1),
               std::invalid_argument);
  claims.reset(std::vector<std::size_t>{0, 5, 9}, 2);
  std::size_t b = 0, e = 0;
  EXPECT_THROW(claims.claim(2, b, e), std::out_of_range);
  EXPECT_THROW(claims.claim(-1, b, e), std::out_of_range);
}

// Each round every thread writes its slot, passes the barrier, checks that every slot holds this
// round, and passes it again before the next round's writes. A barrier that lets a thread through
// early (or loses a write) fails the check.
void check_rounds(int threads, int rounds) {
  SpinBarrier barrier(threads);
  std::vector<int> slot(static_cast<std::size_t>(threads), -1);
  std::atomic<int> wrong{0};
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) {
    pool.emplace_back([&, t] {
      for (int r = 0; r < rounds; ++r) {
        slot[static_cast<std::size_t>(t)] = r;  // plain writes: the barrier orders them
        barrier.arrive_and_wait();
        for (const int s : slot) wrong.fetch_add(s == r ? 0 : 1, std::memory_order_relaxed);
        barrier.arrive_and_wait();
      }
    });
  }
  for (auto& th : pool) th.join();
  EXPECT_EQ(wrong.load(), 0) << threads << " threads";
}

TEST(SpinBarrier, NoThreadPassesBeforeAllHaveArrived) {
  check_rounds(1, 100);
  check_rounds(2, 20000);
  check_rounds(3, 2000);
  // More threads than processors: the barrier sleeps almost at once.
  check_rounds(static_cast<int>(std::thread::hardware_concurrency()) + 3, 300);
}

// Sets OMP_WAIT_POLICY for one scope and puts the previous value back.
class WaitPolicy {
 public:
  explicit WaitPolicy(const char* value) {
    if (const char* old = std::getenv("OMP_WAIT_POLICY")) old_ = old;
    if (value == nullptr) {
      unsetenv("OMP_WAIT_POLICY");
    } else {
      setenv("OMP_WAIT_POLICY", value, 1);
    }
  }
  ~WaitPolicy() {
    if (old_) {
      setenv("OMP_WAIT_POLICY", old_->c_str(), 1);
    } else {
      unsetenv("OMP_WAIT_POLICY");
    }
  }
  WaitPolicy(const WaitPolicy&) = delete;
  WaitPolicy& operator=(const WaitPolicy&) = delete;

 private:
  std::optional<std::string> old_;
};

TEST(SpinBarrier, SpinsAsOmpWaitPolicySays) {
  if (std::thread::hardware_concurrency() < 2) GTEST_SKIP() << "one processor: never spins long";
  {
    const WaitPolicy policy("passive");
    EXPECT_EQ(SpinBarrier(2).spins_before_sleep(), 0);
  }
  {
    const WaitPolicy policy("ACTIVE");
    EXPECT_EQ(SpinBarrier(2).spins_before_sleep(), std::numeric_limits<std::int64_t>::max());
    // More threads than processors: hardly any spinning, whatever the policy.
    const int crowd = static_cast<int>(std::thread::hardware_concurrency()) + 1;
    EXPECT_LE(SpinBarrier(crowd).spins_before_sleep(), 100);
  }
  {
    const WaitPolicy policy(nullptr);
    const auto spins = SpinBarrier(2).spins_before_sleep();
    EXPECT_GT(spins, 1000);
    EXPECT_LT(spins, 1000000);
  }
  EXPECT_THROW(SpinBarrier(0), std::invalid_argument);
}

}  // namespace
}  // namespace segrheo::dem
