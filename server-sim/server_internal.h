// The server's internals shared by its translation units (server.cpp: lifecycle, games in
// memory, timers; server_requests.cpp: register, get_shot with its long polls, submit_shot;
// server_admin.cpp: the admin commands). Not part of the server's interface.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <utility>

#include <spdlog/spdlog.h>
#include <boost/asio/post.hpp>

#include "protocol/messages.h"
#include "protocol/session.h"
#include "server-sim/server.h"

namespace ghostball::server {

using nlohmann::json;
using protocol::Error;
using protocol::ErrorCode;
using protocol::Message;
using protocol::RequestId;

inline constexpr const char* kServerName = "ghostball-server/0.1.0";

inline double secondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// One connection: decodes, checks the session's stage (hello, register) and hands requests to
// the server. Runs on the session's strand.

class Server::ConnHandler : public protocol::SessionHandler,
                            public std::enable_shared_from_this<Server::ConnHandler> {
 public:
  explicit ConnHandler(Server& server) : server_(server) {}

  void onOpen(protocol::Session& s) override {
    session_ = s.shared_from_this();
    remote_ = s.remote();
  }

  void onMessage(protocol::Session&, json j) override { handle(std::move(j)); }

  // A request line's JSON, from the session or a LocalConnection.
  void handle(json j) {
    auto decoded = protocol::fromJson(j);
    if (!decoded) {
      reject(protocol::errorFor(j, decoded.error()));
      return;
    }
    Message& m = decoded.value();
    if (!protocol::isRequest(m)) {
      reject(protocol::ErrorResponse{
          protocol::messageId(m),
          Error{ErrorCode::kBadRequest,
                std::string(protocol::messageType(m)) + " is not a request"}});
      return;
    }
    if (auto* h = std::get_if<protocol::Hello>(&m)) {
      if (auto e = protocol::helloMismatch(*h)) {
        reject(protocol::ErrorResponse{h->id, *e});
        return;
      }
      if (!h->admin_token.empty()) {
        // An admin token is never half-accepted: a wrong one fails the hello, so a client
        // cannot mistake an agent session for an admin one.
        if (!server_.options_.allow_admin || !server_.isAdminToken(h->admin_token)) {
          reject(protocol::ErrorResponse{
              h->id, Error{ErrorCode::kForbidden, server_.options_.allow_admin
                                                      ? "wrong admin token"
                                                      : "admin is disabled on this server"}});
          return;
        }
        admin_ = true;
      }
      hello_ = true;
      send(protocol::HelloResult{
          h->id, std::string(protocol::kProtocolName), protocol::kProtocolVersion, kServerName,
          static_cast<std::int64_t>(server_.options_.session.max_line_bytes)});
      return;
    }
    const RequestId id = *protocol::messageId(m);
    if (!hello_) {
      reject(protocol::ErrorResponse{id, Error{ErrorCode::kHelloRequired, "say hello first"}});
      return;
    }
    if (std::holds_alternative<protocol::Ping>(m)) {
      send(protocol::PingResult{id});
    } else if (auto* r = std::get_if<protocol::RegisterAgent>(&m)) {
      server_.handleRegister(shared_from_this(), std::move(*r));
    } else if (auto* a = std::get_if<protocol::Admin>(&m)) {
      if (!server_.options_.allow_admin || !admin_) {
        reject(protocol::ErrorResponse{
            id, Error{ErrorCode::kForbidden,
                      server_.options_.allow_admin
                          ? "admin commands need an admin session (hello with the admin token)"
                          : "admin is disabled on this server (--no-admin)"}});
        return;
      }
      asio::post(*server_.pool_, [self = shared_from_this(), req = std::move(*a)] {
        auto res = self->server_.admin(req.command, req.args);
        if (res)
          self->send(protocol::AdminResult{req.id, res.value()});
        else
          self->reject(protocol::ErrorResponse{req.id, res.error()});
      });
    } else if (agent_id_.load() == 0) {
      reject(protocol::ErrorResponse{id, Error{ErrorCode::kNotRegistered, "register_agent first"}});
    } else if (auto* g = std::get_if<protocol::GetShot>(&m)) {
      server_.handleGetShot(shared_from_this(), *g);
    } else if (auto* s = std::get_if<protocol::SubmitShot>(&m)) {
      server_.handleSubmit(shared_from_this(), std::move(*s));
    }
  }

  void onClose(protocol::Session&, const protocol::CloseReason& reason) override {
    spdlog::debug("connection {} closed: {}", remote_, reason.describe());
    server_.dropConn(this, agent_id_.load());
  }

  void send(const Message& m) {
    if (auto s = session_.lock())
      s->send(protocol::toJson(m));
    else if (sink_)
      sink_(m);
  }
  // Every rejected client input is a warning.
  void reject(const protocol::ErrorResponse& e) {
    spdlog::warn("{} (agent {}): rejected: {}", remote_, agent_id_.load(),
                 protocol::describe(e.error));
    send(e);
  }
  void reject(RequestId id, ErrorCode code, std::string msg) {
    reject(protocol::ErrorResponse{id, Error{code, std::move(msg)}});
  }
  std::shared_ptr<protocol::Session> session() const { return session_.lock(); }

  Server& server_;
  std::function<void(const Message&)> sink_;  // a LocalConnection's (set before first use)
  std::weak_ptr<protocol::Session> session_;
  std::string remote_;
  bool hello_ = false;                     // strand only
  bool admin_ = false;                     // said hello with the admin token; strand only
  std::atomic<std::int64_t> agent_id_{0};  // set under mu_
  bool long_poll_ = false;                 // under mu_
};

}  // namespace ghostball::server
