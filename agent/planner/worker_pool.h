// A fixed set of planning threads (issue 8 item 3). run() hands out task indices 0..n−1; which
// worker runs a task is up to scheduling, so tasks must derive everything random from their
// index (taskSeed) and write only to their own slot: the result is then independent of the
// thread count and of timing.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace ghostball::agent::planner {

// A seed for (decision, a, b) by SplitMix64 finalisation of each part in turn.
std::uint64_t taskSeed(std::uint64_t decision_seed, std::uint64_t a, std::uint64_t b);

class WorkerPool {
 public:
  // threads ≥ 1; the calling thread is worker 0, so threads − 1 are started.
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int size() const { return threads_; }

  // Runs task(i, worker) for every i in [0, n) and returns when all have finished.
  // worker ∈ [0, size()) identifies per-thread scratch space.
  void run(int n, const std::function<void(int, int)>& task);

 private:
  void loop(int worker);
  void work(int worker);

  int threads_;
  std::vector<std::thread> pool_;
  std::mutex mutex_;
  std::condition_variable start_;
  std::condition_variable done_;
  const std::function<void(int, int)>* task_ = nullptr;
  int n_ = 0;
  std::atomic<int> next_{0};
  int busy_ = 0;                  // workers still inside the current generation
  std::uint64_t generation_ = 0;  // bumped per run()
  bool stop_ = false;
};

}  // namespace ghostball::agent::planner
