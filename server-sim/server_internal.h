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
#include <boost/asio/steady_timer.hpp>

#include "protocol/messages.h"
#include "protocol/session.h"
#include "server-sim/server.h"

namespace ghostball::server {

using nlohmann::json;
using protocol::Error;
using protocol::ErrorCode;
using protocol::Message;
using protocol::RequestId;
using protocol::Result;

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
    address_ = slot_ ? slot_->address() : protocol::addressOf(remote_);
    // An unregistered connection holds a place and a descriptor for nothing: it gets far less
    // time than the line timeout to say hello and register. An admin session never registers:
    // its hello with the admin token is what it had to say (`ghostball match` watches a match
    // for as long as it lasts on one).
    if (server_.options_.register_deadline.count() > 0) {
      register_timer_ =
          std::make_unique<asio::steady_timer>(s.executor(), server_.options_.register_deadline);
      register_timer_->async_wait([weak = weak_from_this()](const boost::system::error_code& e) {
        auto self = weak.lock();
        if (e || !self || self->agent_id_.load() != 0 || self->admin_) return;
        if (auto session = self->session())
          session->closeWithError(Error{ErrorCode::kTimeout, "no register_agent in time"},
                                  protocol::CloseCause::kReadTimeout);
      });
    }
  }

  void onMessage(protocol::Session&, json j) override { handle(std::move(j)); }

  // A request line's JSON.
  void handle(json j) {
    auto decoded = protocol::fromJson(j);
    if (!decoded) {
      rejectUncounted(protocol::errorFor(j, decoded.error()));
      return;
    }
    Message& m = decoded.value();
    if (!protocol::isRequest(m)) {
      rejectUncounted(protocol::ErrorResponse{
          protocol::messageId(m),
          Error{ErrorCode::kBadRequest,
                std::string(protocol::messageType(m)) + " is not a request"}});
      return;
    }
    // Every request is answered exactly once, with its id (send() counts it down): a client may
    // pipeline, but not make the server hold unbounded work for it. At the cap the session stops
    // reading (the next lines wait in the socket, unparsed) until an answer goes out; a line
    // over the cap anyway (a gateway's) is refused.
    const int before = in_flight_.fetch_add(1);
    if (before + 1 >= server_.options_.max_in_flight)
      if (auto s = session()) s->holdReading(true);
    if (before >= server_.options_.max_in_flight) {
      reject(protocol::ErrorResponse{
          protocol::messageId(m),
          Error{ErrorCode::kOverloaded,
                std::to_string(server_.options_.max_in_flight) +
                    " requests of this connection are in flight; wait for their answers"}});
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
      const RequestId rid = a->id;
      server_.postAdmin(std::move(a->command), std::move(a->args),
                        [self = shared_from_this(), rid](protocol::Result<json> res) {
                          if (res)
                            self->send(protocol::AdminResult{rid, res.value()});
                          else
                            self->reject(protocol::ErrorResponse{rid, res.error()});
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
    if (!std::holds_alternative<protocol::ErrorResponse>(m)) refused_in_a_row_ = 0;
    if (protocol::messageId(m)) {
      // An answer: one request fewer in flight (never below zero).
      int n = in_flight_.load();
      while (n > 0 && !in_flight_.compare_exchange_weak(n, n - 1)) {
      }
      if (n == server_.options_.max_in_flight)
        if (auto s = session_.lock()) s->holdReading(false);
    }
    sendUncounted(m);
  }
  void sendUncounted(const Message& m) {
    if (auto s = session_.lock()) s->send(protocol::toJson(m));
  }
  // For input that never became a request (it was not counted in).
  void rejectUncounted(const protocol::ErrorResponse& e) {
    spdlog::warn("{} (agent {}): rejected: {}", remote_, agent_id_.load(),
                 protocol::describe(e.error));
    sendUncounted(e);
  }
  // Every rejected client input is a warning. A connection that keeps sending requests the
  // server must refuse for what they are (admin without the token, requests before hello or
  // register, malformed ones) is cut after kMaxRefusedInARow: answering them costs the one I/O
  // thread a parse and an answer each, and a client that pipelines thousands of them (and
  // reconnects) would otherwise slow every game (issue 15's export_game flood).
  void reject(const protocol::ErrorResponse& e) {
    spdlog::warn("{} (agent {}): rejected: {}", remote_, agent_id_.load(),
                 protocol::describe(e.error));
    send(e);
    if (isClientFault(e.error.code) && ++refused_in_a_row_ >= kMaxRefusedInARow) {
      if (auto s = session_.lock()) {
        server_.penalize(address_);
        s->closeWithError(Error{ErrorCode::kOverloaded, "too many refused requests in a row"});
      }
    }
  }
  static constexpr int kMaxRefusedInARow = 16;
  static bool isClientFault(ErrorCode c) {
    switch (c) {
      case ErrorCode::kBadRequest:
      case ErrorCode::kOutOfRange:
      case ErrorCode::kUnknownType:
      case ErrorCode::kVersionMismatch:
      case ErrorCode::kHelloRequired:
      case ErrorCode::kNotRegistered:
      case ErrorCode::kForbidden:
      case ErrorCode::kUnknownCommand:
        return true;
      default:
        return false;
    }
  }
  void reject(RequestId id, ErrorCode code, std::string msg) {
    reject(protocol::ErrorResponse{id, Error{code, std::move(msg)}});
  }
  std::shared_ptr<protocol::Session> session() const { return session_.lock(); }

  Server& server_;
  std::weak_ptr<protocol::Session> session_;
  std::string remote_;
  std::string address_;  // remote_ without the port: the key of the per-address limits
  std::unique_ptr<protocol::ConnectionLimits::Slot> slot_;  // a socket's place in the caps
  std::unique_ptr<asio::steady_timer> register_timer_;
  std::atomic<int> in_flight_{0};
  std::atomic<int> refused_in_a_row_{0};   // client-fault refusals since the last answer
  bool hello_ = false;                     // strand only
  bool admin_ = false;                     // said hello with the admin token; strand only
  std::atomic<std::int64_t> agent_id_{0};  // set under mu_
  bool long_poll_ = false;                 // under mu_
};

}  // namespace ghostball::server
