#include "server-sim/xmlrpc/server_backend.h"

#include <condition_variable>
#include <memory>
#include <stdexcept>
#include <utility>

#include <sodium.h>

namespace ghostball::server::xmlrpc {

using protocol::Error;
using protocol::ErrorCode;
using protocol::Result;

namespace {
constexpr std::size_t kMaxIdentities = 100'000;

// Runs `start(done)` and waits up to `timeout` for `done`'s value. An answer after the timeout
// lands in the shared slot and is dropped with it.
template <typename T, typename Start>
Result<T> await(Start&& start, std::chrono::milliseconds timeout) {
  struct Slot {
    std::mutex mu;
    std::condition_variable cv;
    std::optional<Result<T>> value;
  };
  auto slot = std::make_shared<Slot>();
  start([slot](Result<T> r) {
    std::lock_guard<std::mutex> lock(slot->mu);
    slot->value = std::move(r);
    slot->cv.notify_all();
  });
  std::unique_lock<std::mutex> lock(slot->mu);
  if (!slot->cv.wait_for(lock, timeout, [&] { return slot->value.has_value(); }))
    return Error{ErrorCode::kTimeout,
                 "the server did not answer within " + std::to_string(timeout.count()) + " ms"};
  return std::move(*slot->value);
}
}  // namespace

ServerBackend::ServerBackend(Server& server, std::chrono::milliseconds call_timeout)
    : server_(server), call_timeout_(call_timeout) {
  if (sodium_init() < 0) throw std::runtime_error("libsodium failed to initialise");
  randombytes_buf(key_.data(), key_.size());
}

ServerBackend::~ServerBackend() = default;

ServerBackend::Digest ServerBackend::digest(const std::string& password) const {
  Digest d{};
  crypto_generichash(d.data(), d.size(), reinterpret_cast<const unsigned char*>(password.data()),
                     password.size(), key_.data(), key_.size());
  return d;
}

Result<std::int64_t> ServerBackend::login(const protocol::RegisterAgent& request,
                                          const std::string& remote) {
  return await<std::int64_t>(
      [&](auto done) { server_.loginAgent(request, remote, std::move(done)); }, call_timeout_);
}

Result<protocol::RegisterAgentResult> ServerBackend::registerAgent(
    const protocol::RegisterAgent& request, const std::string& remote) {
  auto id = login(request, remote);
  if (!id) return id.error();
  std::lock_guard<std::mutex> lock(mu_);
  agents_[id.value()] = digest(request.password);
  return protocol::RegisterAgentResult{request.id, id.value()};
}

std::optional<Error> ServerBackend::authenticate(std::int64_t agent_id, const std::string& password,
                                                 const std::string& remote) {
  const Digest d = digest(password);
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = agents_.find(agent_id);
    if (it != agents_.end() && sodium_memcmp(it->second.data(), d.data(), d.size()) == 0)
      return std::nullopt;
  }
  // Not seen with this password: check it against the stored hash by logging in again.
  std::optional<std::pair<std::string, std::string>> identity;
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (auto it = identities_.find(agent_id); it != identities_.end()) identity = it->second;
  }
  if (!identity) {
    identity = server_.agentIdentity(agent_id);
    if (identity) {
      std::lock_guard<std::mutex> lock(mu_);
      if (identities_.size() >= kMaxIdentities) identities_.clear();
      identities_[agent_id] = *identity;
    }
  }
  if (!identity || password.empty()) return Error{ErrorCode::kBadPassword, "Bad password"};
  // Inside a backoff window: refused before any work is queued.
  if (server_.loginRefused(remote, identity->first, identity->second))
    return Error{ErrorCode::kOverloaded, "too many failed logins; retry later"};
  protocol::RegisterAgent request;
  request.name = identity->first;
  request.config = identity->second;
  request.password = password;
  auto id = login(request, remote);
  if (!id) return id.error();
  if (id.value() != agent_id) return Error{ErrorCode::kBadPassword, "Bad password"};
  std::lock_guard<std::mutex> lock(mu_);
  agents_[agent_id] = d;
  return std::nullopt;
}

Result<protocol::GetShotResult> ServerBackend::getShot(std::int64_t agent_id,
                                                       const std::string& password,
                                                       const std::string& remote) {
  if (auto e = authenticate(agent_id, password, remote)) return *e;
  auto pending = server_.pendingShot(agent_id);
  if (!pending) return pending.error();
  return protocol::GetShotResult{0, std::move(pending.value())};
}

Result<protocol::SubmitShotResult> ServerBackend::submitShot(std::int64_t agent_id,
                                                             const std::string& password,
                                                             const protocol::SubmitShot& request,
                                                             const std::string& remote) {
  if (auto e = authenticate(agent_id, password, remote)) return *e;
  auto status = await<protocol::SubmitStatus>(
      [&](auto done) { server_.submitShot(agent_id, request, std::move(done)); }, call_timeout_);
  if (!status) return status.error();
  return protocol::SubmitShotResult{request.id, status.value()};
}

}  // namespace ghostball::server::xmlrpc
