#include "agent/planner/worker_pool.h"

#include <algorithm>

#include "physics/seed_mix.h"

namespace ghostball::agent::planner {
std::uint64_t taskSeed(std::uint64_t decision_seed, std::uint64_t a, std::uint64_t b) {
  return physics::mixSeed(decision_seed, {a, b});
}

WorkerPool::WorkerPool(int threads) : threads_(std::max(1, threads)) {
  for (int w = 1; w < threads_; ++w) pool_.emplace_back([this, w] { loop(w); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  for (std::thread& t : pool_) t.join();
}

void WorkerPool::work(int worker) {
  for (int i = next_.fetch_add(1); i < n_; i = next_.fetch_add(1)) (*task_)(i, worker);
}

void WorkerPool::run(int n, const std::function<void(int, int)>& task) {
  if (n <= 0) return;
  if (threads_ == 1) {
    for (int i = 0; i < n; ++i) task(i, 0);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    task_ = &task;
    n_ = n;
    next_.store(0);
    busy_ = threads_ - 1;
    ++generation_;
  }
  start_.notify_all();
  work(0);
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [this] { return busy_ == 0; });
  task_ = nullptr;
}

void WorkerPool::loop(int worker) {
  std::uint64_t seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
    }
    work(worker);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      --busy_;
    }
    done_.notify_one();
  }
}

}  // namespace ghostball::agent::planner
