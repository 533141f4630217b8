// A few threads with a bounded queue, for the server's work that must not run on the game
// workers and must not pile up: password checks (login_guard.h) and administration. post()
// refuses at once when the queue is full, so the caller can answer "overloaded" instead of
// making a client wait behind everyone else's work; stop() drops what is still queued (each
// dropped job's `dropped` callback runs) and waits only for the jobs already running.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace ghostball::server {

class WorkQueue {
 public:
  WorkQueue(int threads, std::size_t max_queued);
  ~WorkQueue();  // stop()
  WorkQueue(const WorkQueue&) = delete;
  WorkQueue& operator=(const WorkQueue&) = delete;

  // False (nothing queued) if the queue is full or stopped. `over_cap`: queued even when full,
  // and first (for trusted in-process callers, whom a client's flood must not hold up).
  bool post(std::function<void()> job, std::function<void()> dropped = {}, bool over_cap = false);
  void stop();  // idempotent
  std::size_t queued();

 private:
  struct Job {
    std::function<void()> run;
    std::function<void()> dropped;
  };
  void loop();

  const std::size_t max_queued_;
  std::mutex mu_;
  std::condition_variable cv_;
  std::deque<Job> queue_;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace ghostball::server
