#include "server-sim/login_guard.h"

#include <algorithm>

namespace ghostball::server {

namespace {

// Backoff entries kept before expired ones are swept: bounds the maps whatever the attacker
// sends (each entry is at most a line of bytes).
constexpr std::size_t kSweepAbove = 4096;

void done(int& checking) {
  if (checking > 0) --checking;
}

}  // namespace

LoginGuard::LoginGuard(LoginGuardOptions options)
    : options_(options), checks_(options.threads, options.max_queued) {}

std::optional<std::chrono::milliseconds> LoginGuard::begin(const std::string& address,
                                                           const std::string& agent) {
  const auto now = Clock::now();
  std::lock_guard<std::mutex> lock(mu_);
  Backoff& a = by_address_[address];
  Backoff& g = by_agent_[agent];
  const auto until = std::max({now, a.until, g.until});
  if (until > now) return std::chrono::ceil<std::chrono::milliseconds>(until - now);
  if (a.checking >= options_.checks_per_address || g.checking > 0)
    return std::chrono::milliseconds(0);
  ++a.checking;
  ++g.checking;
  return std::nullopt;
}

std::optional<std::chrono::milliseconds> LoginGuard::refusedFor(const std::string& address,
                                                                const std::string& agent) {
  const auto now = Clock::now();
  std::lock_guard<std::mutex> lock(mu_);
  auto until = now;
  bool busy = false;
  if (auto a = by_address_.find(address); a != by_address_.end()) {
    until = std::max(until, a->second.until);
    busy = a->second.checking >= options_.checks_per_address;
  }
  if (auto g = by_agent_.find(agent); g != by_agent_.end()) {
    until = std::max(until, g->second.until);
    busy = busy || g->second.checking > 0;
  }
  if (until > now) return std::chrono::ceil<std::chrono::milliseconds>(until - now);
  if (busy) return std::chrono::milliseconds(0);
  return std::nullopt;
}

void LoginGuard::fail(Backoff& b, int free_failures, std::chrono::milliseconds base,
                      std::chrono::milliseconds cap, Clock::time_point now) {
  // A failure long after the last one (twice the cap) starts the count again.
  if (b.failures > 0 && now > b.last + 2 * cap) b.failures = 0;
  b.last = now;
  ++b.failures;
  if (b.failures <= free_failures) return;
  const int doublings = std::min(b.failures - free_failures - 1, 30);
  b.until = now + std::min<std::chrono::milliseconds>(cap, base * (std::int64_t{1} << doublings));
}

void LoginGuard::failed(const std::string& address, const std::string& agent) {
  const auto now = Clock::now();
  std::lock_guard<std::mutex> lock(mu_);
  prune(now);
  fail(by_address_[address], options_.address_free_failures, options_.address_base,
       options_.address_cap, now);
  fail(by_agent_[agent], 0, options_.agent_base, options_.agent_cap, now);
  done(by_address_[address].checking);
  done(by_agent_[agent].checking);
}

// The agent's record goes; the address keeps its failures (a success with one agent must not
// buy an attacker fresh guesses at another).
void LoginGuard::succeeded(const std::string& address, const std::string& agent) {
  std::lock_guard<std::mutex> lock(mu_);
  by_agent_.erase(agent);
  if (auto it = by_address_.find(address); it != by_address_.end()) {
    done(it->second.checking);
    if (it->second.failures == 0 && it->second.checking == 0) by_address_.erase(it);
  }
}

void LoginGuard::abandoned(const std::string& address, const std::string& agent) {
  std::lock_guard<std::mutex> lock(mu_);
  for (auto [m, key] : {std::pair{&by_address_, &address}, std::pair{&by_agent_, &agent}}) {
    auto it = m->find(*key);
    if (it == m->end()) continue;
    done(it->second.checking);
    if (it->second.failures == 0 && it->second.checking == 0) m->erase(it);
  }
}

void LoginGuard::prune(Clock::time_point now) {
  for (auto* m : {&by_address_, &by_agent_}) {
    if (m->size() <= kSweepAbove) continue;
    std::erase_if(*m,
                  [&](const auto& kv) { return kv.second.until < now && kv.second.checking == 0; });
  }
}

bool LoginGuard::post(std::function<void()> check, std::function<void()> dropped) {
  return checks_.post(std::move(check), std::move(dropped));
}

void LoginGuard::stop() {
  checks_.stop();
}

}  // namespace ghostball::server
