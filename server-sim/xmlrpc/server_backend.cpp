#include "server-sim/xmlrpc/server_backend.h"

#include <condition_variable>
#include <optional>
#include <stdexcept>
#include <utility>

#include <sodium.h>

namespace ghostball::server::xmlrpc {

using protocol::Error;
using protocol::ErrorCode;
using protocol::Message;
using protocol::Result;

namespace {
constexpr std::size_t kMaxIdentities = 100'000;
}  // namespace

struct ServerBackend::Channel {
  std::mutex call_mu;  // one call at a time, as a socket's strand serialises
  std::mutex mu;
  std::condition_variable cv;
  std::optional<Message> reply;
  protocol::RequestId next_id = 1;
  protocol::RequestId waiting_for = 0;
  std::shared_ptr<Server::LocalConnection> conn;
};

ServerBackend::ServerBackend(Server& server, std::chrono::milliseconds call_timeout)
    : server_(server), call_timeout_(call_timeout) {
  if (sodium_init() < 0) throw std::runtime_error("libsodium failed to initialise");
  randombytes_buf(key_.data(), key_.size());
}

ServerBackend::~ServerBackend() {
  std::lock_guard<std::mutex> lock(mu_);
  agents_.clear();
}

std::shared_ptr<ServerBackend::Channel> ServerBackend::open(const std::string& remote) {
  auto c = std::make_shared<Channel>();
  std::weak_ptr<Channel> weak = c;
  c->conn = server_.connectLocal(
      [weak](const Message& m) {
        auto ch = weak.lock();
        if (!ch) return;
        const auto id = protocol::messageId(m);
        std::lock_guard<std::mutex> lock(ch->mu);
        // Notices and answers to abandoned (timed-out) requests are dropped.
        if (!id || *id != ch->waiting_for) return;
        ch->reply = m;
        ch->cv.notify_all();
      },
      remote);
  return c;
}

Result<Message> ServerBackend::call(Channel& c, Message request) {
  std::lock_guard<std::mutex> serial(c.call_mu);
  protocol::RequestId id = 0;
  {
    std::lock_guard<std::mutex> lock(c.mu);
    id = c.next_id++;
    c.waiting_for = id;
    c.reply.reset();
  }
  protocol::setMessageId(request, id);
  c.conn->request(request);
  std::unique_lock<std::mutex> lock(c.mu);
  if (!c.cv.wait_for(lock, call_timeout_, [&] { return c.reply.has_value(); })) {
    c.waiting_for = 0;
    return Error{ErrorCode::kTimeout, "the server did not answer within " +
                                          std::to_string(call_timeout_.count()) + " ms"};
  }
  Message m = std::move(*c.reply);
  c.reply.reset();
  c.waiting_for = 0;
  if (auto* e = std::get_if<protocol::ErrorResponse>(&m)) return e->error;
  return m;
}

ServerBackend::Digest ServerBackend::digest(const std::string& password) const {
  Digest d{};
  crypto_generichash(d.data(), d.size(), reinterpret_cast<const unsigned char*>(password.data()),
                     password.size(), key_.data(), key_.size());
  return d;
}

Result<protocol::RegisterAgentResult> ServerBackend::registerAgent(
    const protocol::RegisterAgent& request, const std::string& remote) {
  auto c = open(remote);
  auto r = call(*c, request);
  if (!r) return r.error();
  const auto* ok = std::get_if<protocol::RegisterAgentResult>(&r.value());
  if (!ok) return Error{ErrorCode::kBadResponse, "register_agent: unexpected answer"};
  std::lock_guard<std::mutex> lock(mu_);
  agents_[ok->agent_id] = Agent{c, digest(request.password)};
  return *ok;
}

Result<std::shared_ptr<ServerBackend::Channel>> ServerBackend::channelFor(
    std::int64_t agent_id, const std::string& password, const std::string& remote) {
  const Digest d = digest(password);
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = agents_.find(agent_id);
    if (it != agents_.end() && sodium_memcmp(it->second.digest.data(), d.data(), d.size()) == 0)
      return it->second.channel;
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
  // Inside a backoff window: refused before any connection or request is made.
  if (server_.loginRefused(remote, identity->first, identity->second))
    return Error{ErrorCode::kOverloaded, "too many failed logins; retry later"};
  protocol::RegisterAgent login;
  login.name = identity->first;
  login.config = identity->second;
  login.password = password;
  auto c = open(remote);
  auto r = call(*c, login);
  if (!r) return r.error();
  const auto* ok = std::get_if<protocol::RegisterAgentResult>(&r.value());
  if (!ok || ok->agent_id != agent_id) return Error{ErrorCode::kBadPassword, "Bad password"};
  std::lock_guard<std::mutex> lock(mu_);
  agents_[agent_id] = Agent{c, d};
  return c;
}

Result<protocol::GetShotResult> ServerBackend::getShot(std::int64_t agent_id,
                                                       const std::string& password,
                                                       const std::string& remote) {
  auto c = channelFor(agent_id, password, remote);
  if (!c) return c.error();
  auto r = call(*c.value(), protocol::GetShot{0, 0});
  if (!r) return r.error();
  if (auto* ok = std::get_if<protocol::GetShotResult>(&r.value())) return *ok;
  return Error{ErrorCode::kBadResponse, "get_shot: unexpected answer"};
}

Result<protocol::SubmitShotResult> ServerBackend::submitShot(std::int64_t agent_id,
                                                             const std::string& password,
                                                             const protocol::SubmitShot& request,
                                                             const std::string& remote) {
  auto c = channelFor(agent_id, password, remote);
  if (!c) return c.error();
  auto r = call(*c.value(), request);
  if (!r) return r.error();
  if (auto* ok = std::get_if<protocol::SubmitShotResult>(&r.value())) return *ok;
  return Error{ErrorCode::kBadResponse, "submit_shot: unexpected answer"};
}

}  // namespace ghostball::server::xmlrpc
