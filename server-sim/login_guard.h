// What a password check may cost the server (issue 15): Argon2 takes ~0.18 s of a core, so a
// burst of bad logins must neither reach the game workers nor queue without bound.
//  * Checks run on the guard's own small pool with a queue cap; a check over the cap is refused
//    at once (overloaded). stop() drops the queue: each dropped check's `dropped` callback runs
//    (shutting_down), so a graceful stop never waits for queued hashing.
//  * Failed logins back off, per remote address and per agent, exponentially with a cap: a
//    login inside a backoff window is refused at once, without hashing. The per-agent window is
//    short (an attacker can lock the real owner out for at most agent_cap at a time); the
//    per-address window grows longer, so one address cannot keep an agent locked; it starts
//    after a few failures, so that one mistyped password does not hold up the other agents
//    of a host.
//  * One check at a time per agent and a few (checks_per_address) per address: a burst pipelined
//    before the first failure is known would otherwise all pass the backoff test and queue.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>

#include "server-sim/work_queue.h"

namespace ghostball::server {

struct LoginGuardOptions {
  int threads = 1;
  std::size_t max_queued = 16;  // checks waiting for a thread; beyond: overloaded
  std::chrono::milliseconds agent_base{100};
  std::chrono::milliseconds agent_cap{2'000};
  std::chrono::milliseconds address_base{250};
  std::chrono::milliseconds address_cap{30'000};
  int address_free_failures = 3;  // an address backs off from its 4th failure in a row on
  int checks_per_address = 4;     // queued or running at once
};

class LoginGuard {
 public:
  using Clock = std::chrono::steady_clock;

  explicit LoginGuard(LoginGuardOptions options = {});
  LoginGuard(const LoginGuard&) = delete;
  LoginGuard& operator=(const LoginGuard&) = delete;

  // Starts a check: nullopt if it may go ahead (then exactly one of failed, succeeded or
  // abandoned must follow), else how long `address` or `agent` is still refused (0 ms: a
  // check of theirs is under way).
  std::optional<std::chrono::milliseconds> begin(const std::string& address,
                                                 const std::string& agent);
  // begin()'s refusal without starting a check (for a gateway's cheap early answer).
  std::optional<std::chrono::milliseconds> refusedFor(const std::string& address,
                                                      const std::string& agent);
  void failed(const std::string& address, const std::string& agent);
  void succeeded(const std::string& address, const std::string& agent);
  void abandoned(const std::string& address, const std::string& agent);  // no verdict

  // Queues a check; false (nothing queued) if the queue is full or the guard stopped.
  bool post(std::function<void()> check, std::function<void()> dropped);
  // Drops the queued checks (their `dropped` runs here) and joins the threads. Idempotent.
  void stop();

 private:
  struct Backoff {
    int failures = 0;
    Clock::time_point until{};  // refused before this
    Clock::time_point last{};   // the last failure
    int checking = 0;           // checks queued or running
  };
  static void fail(Backoff& b, int free_failures, std::chrono::milliseconds base,
                   std::chrono::milliseconds cap, Clock::time_point now);
  void prune(Clock::time_point now);

  const LoginGuardOptions options_;
  std::mutex mu_;
  std::map<std::string, Backoff> by_address_;
  std::map<std::string, Backoff> by_agent_;
  WorkQueue checks_;
};

}  // namespace ghostball::server
