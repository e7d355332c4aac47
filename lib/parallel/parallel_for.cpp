#include "lib/parallel/parallel_for.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace eigenhand::parallel {

int worker_count(std::size_t n, int threads) {
  if (threads <= 1 || n <= 1) return 1;
  return static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(threads), n));
}

void parallel_for(std::size_t n, int threads, const Job& job, const Progress& progress, std::chrono::milliseconds poll) {
  const int workers = worker_count(n, threads);
  if (workers == 1) {
    for (std::size_t i = 0; i < n; ++i) {
      job(i, 0);
      if (progress) progress(i + 1, n);
    }
    if (n == 0 && progress) progress(0, 0);
    return;
  }
  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::condition_variable finished;
  std::exception_ptr error;
  int running = workers;
  auto work = [&](int w) {
    for (std::size_t i; !stop.load() && (i = next++) < n;) {
      try {
        job(i, w);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        stop = true;
      }
      ++done;
    }
    std::lock_guard<std::mutex> lock(mutex);
    if (--running == 0) finished.notify_all();
  };
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(workers));
  for (int w = 0; w < workers; ++w) pool.emplace_back(work, w);
  {
    std::unique_lock<std::mutex> lock(mutex);
    while (!finished.wait_for(lock, poll, [&] { return running == 0; }))
      if (progress) {
        lock.unlock();
        progress(done.load(), n);
        lock.lock();
      }
  }
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  if (progress) progress(n, n);
}

}  // namespace eigenhand::parallel
