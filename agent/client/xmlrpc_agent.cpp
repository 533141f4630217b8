#include "agent/client/xmlrpc_agent.h"

#include <climits>
#include <filesystem>
#include <map>
#include <optional>
#include <thread>
#include <utility>

#include <spdlog/spdlog.h>
#include <xmlrpc-c/base.hpp>
#include <xmlrpc-c/xml.hpp>

#include "physics/noise.h"
#include "protocol/client_connection.h"
#include "protocol/xmlrpc/api_pl.h"
#include "protocol/xmlrpc/http_post.h"
#include "protocol/xmlrpc/xmlrpc_guard.h"
#include "rules/game.h"
#include "rules/game_codec.h"

namespace ghostball::agent {

namespace {

using protocol::Error;
using protocol::ErrorCode;
using protocol::Result;

constexpr std::size_t kMaxResponseBytes = 1u << 20;  // a get_shot answer is under 2 KiB

// A call's answer: a value, or why there is none (a fault is reported as kBadResponse with the
// fault's code and string).
Result<xmlrpc_c::value> parseAnswer(const std::string& xml) {
  if (const auto why = protocol::xmlrpc::xmlRpcHazard(xml))
    return Error{ErrorCode::kBadResponse, "not an XML-RPC response this client accepts: " + *why};
  try {
    xmlrpc_c::rpcOutcome outcome;
    xmlrpc_c::xml::parseResponse(xml, &outcome);
    if (outcome.succeeded()) return outcome.getResult();
    const xmlrpc_c::fault f = outcome.getFault();
    return Error{ErrorCode::kBadResponse,
                 "XML-RPC fault " + std::to_string(int(f.getCode())) + ": " + f.getDescription()};
  } catch (const std::exception& e) {
    return Error{ErrorCode::kBadResponse, std::string("not an XML-RPC response: ") + e.what()};
  }
}

std::optional<xmlrpc_c::value> member(const std::map<std::string, xmlrpc_c::value>& s,
                                      const char* name, xmlrpc_c::value::type_t type) {
  auto it = s.find(name);
  if (it == s.end() || it->second.type() != type) return std::nullopt;
  return it->second;
}

}  // namespace

struct XmlRpcAgent::Impl {
  std::unique_ptr<Player> player;
  XmlRpcAgentOptions o;
  std::optional<protocol::xmlrpc::HttpPost> http;
  const std::atomic<bool>* stop = nullptr;
  std::function<void(const AgentEvent&)> on_event;
  int agent_id = 0;
  // After a fault or a transport error (the server failing, overloaded or away): a jittered
  // pause growing to 5 s, so agents do not hammer a server in trouble in step.
  protocol::Backoff errors{std::chrono::milliseconds(250), std::chrono::milliseconds(5'000)};

  void pauseAfterError() { pause(errors.next()); }

  bool stopped() const {
    return stop->load() || (!o.stop_file.empty() && std::filesystem::exists(o.stop_file));
  }
  // Sleeps in short slices so that a stop request is seen at once.
  void pause(std::chrono::milliseconds d) {
    const auto until = std::chrono::steady_clock::now() + d;
    while (!stopped() && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::min(d, std::chrono::milliseconds(20)));
  }
  void emit(const AgentEvent& e) {
    if (on_event) on_event(e);
  }

  Result<xmlrpc_c::value> call(const std::string& method, const xmlrpc_c::paramList& params) {
    std::string xml;
    try {
      xmlrpc_c::xml::generateCall(method, params, &xml);
    } catch (const std::exception& e) {
      return Error{ErrorCode::kBadRequest, method + ": " + e.what()};
    }
    auto body = http->post("text/xml", xml);
    if (!body) return body.error();
    return parseAnswer(body.value());
  }

  // register_agent until it answers (the server may not be up yet); 0 after a fatal answer.
  int registerAgent() {
    xmlrpc_c::paramList p;
    p.add(xmlrpc_c::value_string(o.name));
    p.add(xmlrpc_c::value_string(o.config));
    p.add(xmlrpc_c::value_string(o.password));
    p.add(xmlrpc_c::value_string(o.owner));
    auto backoff = std::chrono::milliseconds(100);
    while (!stopped()) {
      auto r = call("register_agent", p);
      if (r && r.value().type() == xmlrpc_c::value::TYPE_INT) return xmlrpc_c::value_int(r.value());
      if (r && r.value().type() == xmlrpc_c::value::TYPE_STRING) {
        fatal("register_agent: " + std::string(xmlrpc_c::value_string(r.value())));
        return 0;
      }
      const std::string why = r ? "an answer of the wrong type" : protocol::describe(r.error());
      spdlog::warn("register_agent: {}; retrying in {} ms", why, backoff.count());
      pause(backoff);
      backoff = std::min(backoff * 2, std::chrono::milliseconds(5'000));
    }
    return 0;
  }

  void fatal(const std::string& message) {
    spdlog::error("{}", message);
    AgentEvent e;
    e.kind = AgentEvent::Kind::kFatal;
    e.message = message;
    emit(e);
  }

  // submit_shot's answer: true/false, or the server's string, or an error.
  Result<xmlrpc_c::value> submit(int game_id, int state_id, const rules::GameShot& s) {
    xmlrpc_c::paramList p;
    p.add(xmlrpc_c::value_int(game_id));
    p.add(xmlrpc_c::value_int(agent_id));
    p.add(xmlrpc_c::value_string(o.password));
    p.add(xmlrpc_c::value_int(state_id));
    for (double d :
         {s.params.a, s.params.b, s.params.theta, s.params.phi, s.params.v, s.cue_x, s.cue_y})
      p.add(xmlrpc_c::value_double(d));
    p.add(xmlrpc_c::value_int(int(s.ball)));
    p.add(xmlrpc_c::value_int(int(s.pocket)));
    p.add(xmlrpc_c::value_int(int(s.decision)));
    p.add(xmlrpc_c::value_double(s.time_spent));
    return call("submit_shot", p);
  }

  // One pending state: decide, submit, resubmit while the shot is impossible. False: fatal.
  bool play(int game_id, int state_id, const rules::GameState& state, const physics::Noise& noise) {
    Clock budget = Clock::fromState(state, o.clock_margin);
    if (o.max_think > 0.0 && budget.remainingSeconds() > o.max_think)
      budget = Clock::in(o.max_think);
    rules::GameShot shot;
    double think_ms = 0.0;
    auto decide = [&] {
      const auto t0 = std::chrono::steady_clock::now();
      shot = player->decide(state, noise, budget);
      think_ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      shot.time_spent = think_ms / 1000.0;
    };
    decide();
    for (int retries = 0; !stopped(); ++retries) {
      auto r = submit(game_id, state_id, shot);
      AgentEvent e;
      e.kind = AgentEvent::Kind::kSubmitted;
      e.agent_id = agent_id;
      e.game_id = game_id;
      e.state_id = state_id;
      e.think_ms = think_ms;
      e.conceded = shot.decision == rules::Decision::kConcede;
      if (!r) {
        spdlog::warn("submit_shot: {}", protocol::describe(r.error()));
        pauseAfterError();
        return true;
      }
      if (r.value().type() != xmlrpc_c::value::TYPE_BOOLEAN) {
        // FastFiz's client catches the type mismatch, logs it and polls again.
        e.status = r.value().type() == xmlrpc_c::value::TYPE_STRING
                       ? std::string(xmlrpc_c::value_string(r.value()))
                       : std::string("unexpected answer");
        spdlog::warn("submit_shot game {} state {}: {}", game_id, state_id, e.status);
        emit(e);
        if (e.status == protocol::xmlrpc::kBadPassword) {
          fatal("submit_shot: Bad password");
          return false;
        }
        return true;
      }
      if (xmlrpc_c::value_boolean(r.value())) {
        e.status = "accepted";
        emit(e);
        return true;
      }
      e.status = "shot_impossible_resubmit";
      emit(e);
      if (e.conceded) {
        fatal("the server refused a concession");
        return false;
      }
      switch (o.retry.afterImpossible(retries + 1)) {
        case RetryAction::kResubmit:
          break;
        case RetryAction::kDecideAgain:
          decide();
          break;
        case RetryAction::kConcede:
          shot = concession();
          shot.time_spent = think_ms / 1000.0;
          break;
      }
    }
    return true;
  }

  int loop() {
    while (!stopped()) {
      xmlrpc_c::paramList p;
      p.add(xmlrpc_c::value_int(agent_id));
      p.add(xmlrpc_c::value_string(o.password));
      auto r = call("get_shot", p);
      if (!r) {
        spdlog::warn("get_shot: {}", protocol::describe(r.error()));
        pauseAfterError();
        continue;
      }
      if (r.value().type() == xmlrpc_c::value::TYPE_STRING) {
        const std::string msg = xmlrpc_c::value_string(r.value());
        if (msg == protocol::xmlrpc::kBadPassword) {
          fatal("get_shot: Bad password");
          return 3;
        }
        spdlog::warn("get_shot: {}", msg);
        pauseAfterError();
        continue;
      }
      if (r.value().type() != xmlrpc_c::value::TYPE_STRUCT) {
        spdlog::warn("get_shot: an answer of the wrong type");
        pauseAfterError();
        continue;
      }
      errors.reset();
      const std::map<std::string, xmlrpc_c::value> s = xmlrpc_c::value_struct(r.value());
      const auto available = member(s, "shot_available", xmlrpc_c::value::TYPE_BOOLEAN);
      if (!available || !xmlrpc_c::value_boolean(*available)) {
        if (!available) spdlog::warn("get_shot: no boolean shot_available");
        if (available)
          pause(o.idle_sleep);
        else
          pauseAfterError();
        continue;
      }
      const auto game = member(s, "gameid", xmlrpc_c::value::TYPE_INT);
      const auto state_id = member(s, "stateid", xmlrpc_c::value::TYPE_INT);
      const auto info = member(s, "state_info", xmlrpc_c::value::TYPE_STRING);
      if (!game || !state_id || !info) {
        spdlog::warn("get_shot: a shot without gameid, stateid or state_info");
        pauseAfterError();
        continue;
      }
      auto state = rules::parseGameState(std::string(xmlrpc_c::value_string(*info)));
      if (!state || rules::isTerminal(state.value())) {
        spdlog::warn("get_shot: unusable state_info '{}'",
                     protocol::truncateUtf8(std::string(xmlrpc_c::value_string(*info)), 80));
        pauseAfterError();
        continue;
      }
      // noise_info is optional for FastFiz's client; without it the agent plans noiselessly.
      physics::Noise noise = physics::Noise::none();
      if (const auto n = member(s, "noise_info", xmlrpc_c::value::TYPE_STRING)) {
        auto parsed = physics::parseNoise(std::string(xmlrpc_c::value_string(*n)));
        if (parsed) noise = parsed.value();
      }
      if (!play(xmlrpc_c::value_int(*game), xmlrpc_c::value_int(*state_id), state.value(), noise))
        return 3;
    }
    return 0;
  }
};

XmlRpcAgent::XmlRpcAgent(std::unique_ptr<Player> player, XmlRpcAgentOptions options)
    : impl_(new Impl{std::move(player), std::move(options), {}, nullptr, {}, 0}) {}

XmlRpcAgent::~XmlRpcAgent() = default;

int XmlRpcAgent::run(const std::atomic<bool>& stop,
                     const std::function<void(const AgentEvent&)>& on_event) {
  Impl& m = *impl_;
  m.stop = &stop;
  m.on_event = on_event;
  auto url = protocol::xmlrpc::parseHttpUrl(m.o.url);
  if (!url) {
    m.fatal(url.error().message);
    return 3;
  }
  m.http.emplace(url.value(), m.o.request_timeout, kMaxResponseBytes);
  if (m.o.agent_id > 0) {
    if (m.o.agent_id > INT_MAX) {
      m.fatal("agent id beyond XML-RPC's 32-bit int");
      return 3;
    }
    m.agent_id = static_cast<int>(m.o.agent_id);
  } else {
    m.agent_id = m.registerAgent();
    if (m.agent_id == 0) return m.stopped() ? 0 : 3;
  }
  AgentEvent e;
  e.kind = AgentEvent::Kind::kRegistered;
  e.agent_id = m.agent_id;
  m.emit(e);
  return m.loop();
}

}  // namespace ghostball::agent
