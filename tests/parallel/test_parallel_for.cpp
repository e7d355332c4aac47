// parallel::parallel_for: every index runs once, each worker sees its indices
// in increasing order, progress comes from the calling thread only and ends
// with (n, n), and the first exception reaches the caller.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "lib/parallel/parallel_for.hpp"

namespace eigenhand {
namespace {

TEST(ParallelFor, EveryIndexOnceInIncreasingOrderPerWorker) {
  for (int threads : {1, 2, 3, 8}) {
    const std::size_t n = 1000;
    std::vector<std::atomic<int>> runs(n);
    const int workers = parallel::worker_count(n, threads);
    EXPECT_EQ(workers, threads) << "n is larger than the thread count";
    std::vector<std::vector<std::size_t>> seen(static_cast<std::size_t>(workers));
    const std::thread::id caller = std::this_thread::get_id();
    std::size_t last_done = 0, calls = 0;
    bool from_caller = true, monotone = true;
    parallel::parallel_for(
        n, threads,
        [&](std::size_t i, int w) {
          ASSERT_GE(w, 0);
          ASSERT_LT(w, workers);
          ++runs[i];
          seen[static_cast<std::size_t>(w)].push_back(i);  // one worker, one vector: no lock needed
        },
        [&](std::size_t done, std::size_t total) {
          from_caller &= std::this_thread::get_id() == caller;
          monotone &= done >= last_done && total == n;
          last_done = done;
          ++calls;
        },
        std::chrono::milliseconds(1));
    for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(runs[i].load(), 1) << i;
    for (const auto& v : seen)
      for (std::size_t k = 1; k < v.size(); ++k) EXPECT_LT(v[k - 1], v[k]);
    EXPECT_TRUE(from_caller);
    EXPECT_TRUE(monotone);
    EXPECT_EQ(last_done, n);
    EXPECT_GE(calls, 1u);
    if (threads == 1) EXPECT_EQ(calls, n) << "alone, the caller reports after every job";
  }
}

TEST(ParallelFor, TheFirstExceptionReachesTheCallerAndStopsTheHandOut) {
  // Every job takes 50 us, so that all 20,000 would take 0.25 s or more on
  // four threads, while the exception reaches the stop within a millisecond
  // or so (unwinding is slow under AddressSanitizer, never that slow).
  const std::size_t n = 20000;
  for (int threads : {1, 2, 4}) {
    std::atomic<int> ran{0};
    try {
      parallel::parallel_for(n, threads, [&](std::size_t i, int) {
        ++ran;
        if (i == 10) throw std::runtime_error("job 10 failed");
        std::this_thread::sleep_for(std::chrono::microseconds(50));
      });
      ADD_FAILURE() << "no exception with " << threads << " threads";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "job 10 failed");
    }
    EXPECT_LT(ran.load(), static_cast<int>(n / 2)) << threads << " threads: the hand-out did not stop";
    if (threads == 1) EXPECT_EQ(ran.load(), 11);
  }
}

TEST(ParallelFor, NoJobsAndFewerJobsThanThreads) {
  int calls = 0;
  parallel::parallel_for(0, 4, [&](std::size_t, int) { ADD_FAILURE(); }, [&](std::size_t d, std::size_t t) {
    EXPECT_EQ(d, 0u);
    EXPECT_EQ(t, 0u);
    ++calls;
  });
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(parallel::worker_count(3, 8), 3);
  EXPECT_EQ(parallel::worker_count(1, 8), 1);
  EXPECT_EQ(parallel::worker_count(100, 0), 1);
  std::vector<int> out(3, 0);
  parallel::parallel_for(3, 8, [&](std::size_t i, int) { out[i] = static_cast<int>(i) + 1; });
  EXPECT_EQ(out, (std::vector<int>{1, 2, 3}));
}

}  // namespace
}  // namespace eigenhand
