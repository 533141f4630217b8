#include "server-sim/work_queue.h"

#include <algorithm>

namespace ghostball::server {

WorkQueue::WorkQueue(int threads, std::size_t max_queued) : max_queued_(max_queued) {
  for (int i = 0; i < std::max(1, threads); ++i) threads_.emplace_back([this] { loop(); });
}

WorkQueue::~WorkQueue() {
  stop();
}

bool WorkQueue::post(std::function<void()> job, std::function<void()> dropped, bool over_cap) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (stopping_ || (!over_cap && queue_.size() >= max_queued_)) return false;
    if (over_cap)
      queue_.push_front(Job{std::move(job), std::move(dropped)});
    else
      queue_.push_back(Job{std::move(job), std::move(dropped)});
  }
  cv_.notify_one();
  return true;
}

void WorkQueue::stop() {
  std::deque<Job> dropped;
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (stopping_) return;
    stopping_ = true;
    dropped.swap(queue_);
  }
  cv_.notify_all();
  for (auto& j : dropped)
    if (j.dropped) j.dropped();
  for (auto& t : threads_)
    if (t.joinable() && t.get_id() != std::this_thread::get_id()) t.join();
}

std::size_t WorkQueue::queued() {
  std::lock_guard<std::mutex> lock(mu_);
  return queue_.size();
}

void WorkQueue::loop() {
  for (;;) {
    Job job;
    {
      std::unique_lock<std::mutex> lock(mu_);
      cv_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
      if (stopping_) return;
      job = std::move(queue_.front());
      queue_.pop_front();
    }
    job.run();
  }
}

}  // namespace ghostball::server
