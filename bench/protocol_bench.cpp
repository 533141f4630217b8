// protocol_bench: loopback request→response round trips on the protocol layer (Listener +
// Session on the server side, ClientConnection on the agent side, each on its own thread),
// with a realistic get_shot payload (a racked 8-ball state as the FastFiz string and as JSON).
// No game logic: the server answers at once, so this measures framing, JSON, validation,
// Asio and the loopback stack. A benchmark, not a test.
//
//   build/release/bench/protocol_bench [turns=20000]
//
// Prints median / p90 / p99 in microseconds for ping, get_shot, submit_shot and the full turn
// (get_shot → submit_shot → the next get_shot issued), thinking excluded.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <future>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>

#include "physics/noise.h"
#include "physics/rng.h"
#include "protocol/client_connection.h"
#include "protocol/listener.h"
#include "protocol/messages.h"
#include "rules/game.h"
#include "rules/game_codec.h"

namespace {

using namespace ghostball;
using namespace ghostball::protocol;
using Clock = std::chrono::steady_clock;

PendingShot pendingShot() {
  physics::Rng rng(1);
  PendingShot p;
  p.game_id = 1;
  p.state_id = 1;
  p.state = rules::rackedState(rules::GameType::kEightBall, rng);
  p.state.time_left = p.state.time_left_opp = 600.0;
  p.state_info = rules::formatGameState(p.state);
  p.noise_info = physics::formatNoise(physics::Noise::fastfiz());
  p.clocks = {600.0, 600.0};
  return p;
}

// Answers get_shot with the same pending state (a new state id each time), submit_shot with
// accepted and ping with ping_result — the work a real server does per message, minus the game.
class BenchHandler : public SessionHandler {
 public:
  void onMessage(Session& s, nlohmann::json j) override {
    auto m = fromJson(j);
    if (!m) {
      s.send(toJson(Message(errorFor(j, m.error()))));
      return;
    }
    if (const auto* g = std::get_if<GetShot>(&m.value())) {
      GetShotResult r{g->id, pending_};
      r.shot->state_id = ++state_id_;
      s.send(toJson(Message(r)));
    } else if (const auto* sub = std::get_if<SubmitShot>(&m.value())) {
      s.send(toJson(Message(SubmitShotResult{sub->id, SubmitStatus::kAccepted})));
    } else if (const auto* p = std::get_if<Ping>(&m.value())) {
      s.send(toJson(Message(PingResult{p->id})));
    }
  }
  void onClose(Session&, const CloseReason&) override {}

 private:
  PendingShot pending_ = pendingShot();
  std::int64_t state_id_ = 0;
};

struct Samples {
  std::vector<double> us;
  void add(Clock::duration d) {
    us.push_back(std::chrono::duration<double, std::micro>(d).count());
  }
  double quantile(double q) {
    std::sort(us.begin(), us.end());
    return us[std::min(us.size() - 1,
                       static_cast<std::size_t>(q * static_cast<double>(us.size())))];
  }
  void print(const char* name) {
    std::printf("%-34s median %7.1f us   p90 %7.1f us   p99 %7.1f us   (n=%zu)\n", name,
                quantile(0.5), quantile(0.9), quantile(0.99), us.size());
  }
};

// Drives the loop from the connection's own callbacks (no thread hand-off per request).
struct Driver : std::enable_shared_from_this<Driver> {
  std::shared_ptr<ClientConnection> conn;
  int warmup = 1000;
  int pings_left = 0;
  int turns_left = 0;
  Samples ping, get_shot, submit, turn;
  Clock::time_point t0, turn_start;
  std::promise<void> done;
  std::string failure;

  void fail(const Error& e) {
    failure = describe(e);
    done.set_value();
  }

  void nextPing() {
    if (pings_left-- == 0) {
      nextTurn();
      return;
    }
    t0 = Clock::now();
    conn->ping([self = shared_from_this()](Result<PingResult> r) {
      if (!r) return self->fail(r.error());
      if (self->pings_left < self->turns_left) self->ping.add(Clock::now() - self->t0);
      self->nextPing();
    });
  }

  void nextTurn() {
    const auto now = Clock::now();
    if (turn_start != Clock::time_point{}) turn.add(now - turn_start);  // not before the first
    if (turns_left-- == 0) {
      done.set_value();
      return;
    }
    turn_start = t0 = now;
    conn->getShot(GetShot{0, 0}, [self = shared_from_this()](Result<GetShotResult> r) {
      if (!r) return self->fail(r.error());
      if (!r->shot) return self->fail(Error{ErrorCode::kBadResponse, "no shot"});
      const auto t1 = Clock::now();
      self->get_shot.add(t1 - self->t0);
      SubmitShot s;
      s.game_id = r->shot->game_id;
      s.state_id = r->shot->state_id;
      s.shot.params = {0.0, 0.0, 5.0, 270.0, 4.0};
      s.shot.time_spent = 0.001;
      self->t0 = t1;
      self->conn->submitShot(s, [self](Result<SubmitShotResult> sr) {
        if (!sr) return self->fail(sr.error());
        self->submit.add(Clock::now() - self->t0);
        self->nextTurn();
      });
    });
  }
};

}  // namespace

int main(int argc, char** argv) {
  const int turns = argc > 1 ? std::max(100, std::atoi(argv[1])) : 20000;

  asio::io_context server_io;
  auto listener = Listener::create(
      server_io, tcp::endpoint(asio::ip::make_address("127.0.0.1"), 0), SessionOptions{},
      [](const tcp::endpoint&) { return std::make_shared<BenchHandler>(); });
  if (!listener) {
    std::fprintf(stderr, "listen: %s\n", describe(listener.error()).c_str());
    return 1;
  }
  listener.value()->start();
  auto server_work = asio::make_work_guard(server_io);
  std::thread server_thread([&] { server_io.run(); });

  asio::io_context client_io;
  auto client_work = asio::make_work_guard(client_io);
  std::thread client_thread([&] { client_io.run(); });

  auto driver = std::make_shared<Driver>();
  driver->conn = ClientConnection::create(client_io.get_executor());
  std::promise<std::optional<Error>> connected;
  driver->conn->connect("127.0.0.1", std::to_string(listener.value()->localEndpoint().port()),
                        [&](std::optional<Error> e) { connected.set_value(e); });
  if (auto e = connected.get_future().get()) {
    std::fprintf(stderr, "connect: %s\n", describe(*e).c_str());
    return 1;
  }
  // Warm-up pings are not recorded (pings_left ≥ turns_left means "warming up"); the turn
  // samples skip the first turn (no previous turn to measure from).
  driver->pings_left = turns + driver->warmup;
  driver->turns_left = turns;
  driver->ping.us.reserve(static_cast<std::size_t>(turns));
  driver->get_shot.us.reserve(static_cast<std::size_t>(turns));
  driver->submit.us.reserve(static_cast<std::size_t>(turns));
  driver->turn.us.reserve(static_cast<std::size_t>(turns) + 1);
  auto finished = driver->done.get_future();
  asio::post(driver->conn->executor(), [driver] { driver->nextPing(); });
  finished.wait();
  if (!driver->failure.empty()) {
    std::fprintf(stderr, "failed: %s\n", driver->failure.c_str());
    return 1;
  }

  GetShotResult sample{1, pendingShot()};
  std::printf("protocol_bench: loopback TCP, %d turns, get_shot_result line %zu bytes\n", turns,
              encodeLine(sample).size() + 1);
  driver->ping.print("ping -> ping_result");
  driver->get_shot.print("get_shot -> get_shot_result");
  driver->submit.print("submit_shot -> submit_shot_result");
  driver->turn.print("turn (get_shot + submit_shot)");

  driver->conn->close();
  listener.value()->stop();
  client_work.reset();
  server_work.reset();
  client_io.stop();
  server_io.stop();
  client_thread.join();
  server_thread.join();
  return 0;
}
