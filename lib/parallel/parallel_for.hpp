// One way to spread independent jobs over threads: job(i, worker) for every
// i in [0, n), each index handed out once, in increasing order, to whichever
// of `threads` workers asks next. Results must be written by index (they then
// do not depend on the thread count); `worker` in [0, threads) lets a job use
// a per-thread workspace.
//
// threads <= 1 (or n <= 1): the calling thread runs the jobs in order and
// calls progress(done, n) after each. Otherwise `threads` worker threads run
// them while the calling thread calls progress(done, n) every `poll` (and
// wakes at once when the last job ends); progress is never called from a
// worker, so it need not be thread-safe. Either way progress(n, n) is the
// last call when every job ran.
//
// The first exception a job throws stops the hand-out (jobs already running
// finish), and is rethrown to the caller once every worker has stopped.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>

namespace eigenhand::parallel {

using Job = std::function<void(std::size_t index, int worker)>;
using Progress = std::function<void(std::size_t done, std::size_t total)>;

void parallel_for(std::size_t n, int threads, const Job& job, const Progress& progress = {},
                  std::chrono::milliseconds poll = std::chrono::milliseconds(100));

// The number of workers parallel_for(n, threads, ...) uses: in [1, threads].
int worker_count(std::size_t n, int threads);

}  // namespace eigenhand::parallel
