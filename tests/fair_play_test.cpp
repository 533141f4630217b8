// Issue 15, the attacks on the referee, each played against a real server over loopback:
//  * predicting the noise from everything an agent can see (its games' exports, results,
//    match_status, the viewer's HTTP API) with the seeding the server used to have
//    (physics::mixSeed of a known integer seed): the prediction must miss by the noise's own size;
//  * dodging the clock: reading the pending state without get_shot (admin export_game, the HTTP
//    API), thinking, then submitting: the agent is charged at least its thinking time.
// Both passed for the attacker before the fix (exact predictions to 4.4e-16; 0.0000 s charged).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "agent/player.h"
#include "fair_play_support.h"
#include "physics/noise.h"
#include "physics/rng.h"
#include "physics/seed_mix.h"

using namespace ghostball;
using namespace fair_test;
using namespace server_test;

namespace {

// Every integer under a key named "seed", anywhere in `j`, and every hex string under a key
// containing "seed" read as its first 16 digits: whatever the records call a seed.
void seedsIn(const json& j, std::set<std::uint64_t>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (it.key().find("seed") != std::string::npos) {
        if (it.value().is_number_integer()) out.insert(it.value().get<std::uint64_t>());
        if (it.value().is_string() && it.value().get<std::string>().size() >= 16)
          out.insert(std::stoull(it.value().get<std::string>().substr(0, 16), nullptr, 16));
      }
      seedsIn(it.value(), out);
    }
  } else if (j.is_array()) {
    for (const json& e : j) seedsIn(e, out);
  }
}

// The noise the server used to draw for an attempt (match_engine.cpp before issue 15).
physics::ShotParams oldSeeding(std::uint64_t seed, int game_no, int seq, int attempt,
                               const physics::Noise& noise, physics::ShotParams intended) {
  constexpr std::uint64_t kNoiseSalt = 0x4E4F4953ull;  // "NOIS"
  physics::Rng rng(physics::mixSeed(
      seed ^ kNoiseSalt, {std::uint64_t(game_no), std::uint64_t(seq), std::uint64_t(attempt)}));
  noise.apply(intended, rng);
  return intended;
}

// The prediction's error in units of the noise: the RMS over a, b, theta, phi, v of
// (predicted - executed) / sigma.
double noiseUnits(const physics::ShotParams& p, const json& executed, const physics::Noise& n) {
  const double d[5] = {(p.a - executed["a"].get<double>()) / n.sigma.a,
                       (p.b - executed["b"].get<double>()) / n.sigma.b,
                       (p.theta - executed["theta"].get<double>()) / n.sigma.theta,
                       (p.phi - executed["phi"].get<double>()) / n.sigma.phi,
                       (p.v - executed["v"].get<double>()) / n.sigma.v};
  double sum = 0.0;
  for (const double x : d) sum += x * x;
  return std::sqrt(sum / 5.0);
}

// The agent with a pending state, and the state, within 10 s.
std::pair<int, std::optional<PendingShot>> whoseTurn(SyncClient* clients[2]) {
  for (int i = 0; i < 1000; ++i) {
    for (int k = 0; k < 2; ++k) {
      auto r = clients[k]->getShot(0);
      REQUIRE(r.ok());
      if (r->shot) return {k, r->shot};
    }
    std::this_thread::sleep_for(10ms);
  }
  return {-1, std::nullopt};
}

}  // namespace

TEST_CASE(
    "fair play: the next noise draw cannot be predicted from everything an agent sees, nor "
    "with the old seeding from any seed it could guess",
    "[server][fair]") {
  FairServer fs("noise-predict");
  IoThread io;
  SyncClient c0(io, fs.port()), c1(io, fs.port());
  SyncClient* clients[2] = {&c0, &c1};
  REQUIRE(c0.login("np1") != 0);
  REQUIRE(c1.login("np2") != 0);
  // A default match: FastFiz noise, no seed given.
  const auto mid =
      fs.admin("create_match", {{"agents", {"np1", "np2"}}, {"games", 3}, {"clock", 0}})["match_id"]
          .get<std::int64_t>();
  auto player = agent::makePlayer("greedy", 1);
  std::vector<double> misses;  // per noisy shot, the best candidate's error in noise units
  for (int turn = 0; turn < 40 && misses.size() < 5; ++turn) {
    const auto [who, pending] = whoseTurn(clients);
    REQUIRE(pending.has_value());
    const std::int64_t game_id = pending->game_id;
    // Everything visible before the shot.
    const json exported = fs.admin("export_game", {{"game_id", game_id}});
    std::set<std::uint64_t> candidates{0, 1, 1 + 7919, std::uint64_t(mid), std::uint64_t(game_id)};
    for (const json& j : {exported, fs.status(mid), fs.admin("results", {{"match_id", mid}}),
                          fs.get("/api/matches"), fs.get("/api/games/" + std::to_string(game_id))})
      seedsIn(j, candidates);
    const int game_no = exported["game_no"].get<int>();
    const int seq = exported["states"].back()["seq"].get<int>();
    REQUIRE(exported["states"].back()["state_id"] == pending->state_id);
    int attempt = 0;
    for (const json& s : exported["shots"]) attempt += s["state_id"] == pending->state_id ? 1 : 0;
    const auto noise = physics::parseNoise(pending->noise_info);
    REQUIRE(noise.ok());
    SubmitShot submit;
    submit.game_id = game_id;
    submit.state_id = pending->state_id;
    submit.shot = player->decide(pending->state, noise.value(), agent::Clock::unlimited());
    std::vector<physics::ShotParams> predictions;
    for (const std::uint64_t seed : candidates)
      predictions.push_back(
          oldSeeding(seed, game_no, seq, attempt, noise.value(), submit.shot.params));
    REQUIRE(clients[who]->submit(submit).ok());
    const json shot = fs.admin("export_game", {{"game_id", game_id}})["shots"].back();
    if (shot["executed"].is_null()) continue;  // a decision: no noise drawn
    double best = 1e300;
    for (const physics::ShotParams& p : predictions)
      best = std::min(best, noiseUnits(p, shot["executed"], noise.value()));
    misses.push_back(best);
    // The noise itself, for scale: executed − intended.
    WARN("shot " << misses.size() << ": " << candidates.size()
                 << " candidate seeds, best prediction off by " << best
                 << " sigma (rms); executed - intended phi "
                 << shot["executed"]["phi"].get<double>() - submit.shot.params.phi << " deg");
  }
  REQUIRE(misses.size() >= 3);
  // A hit would be ~1e-15 sigma; five independent N(0,1) errors whose rms is under 0.05 are
  // a chance of about 1e-7.
  for (const double m : misses) CHECK(m > 0.05);
}

TEST_CASE(
    "fair play: a state read without get_shot (export_game, HTTP) is on the shooter's clock "
    "from the moment it was ready",
    "[server][fair]") {
  FairServer fs("clock-evasion");
  IoThread io;
  SyncClient c0(io, fs.port()), c1(io, fs.port());
  const std::int64_t ids[2] = {c0.login("ev1"), c1.login("ev2")};
  REQUIRE(ids[0] != 0);
  REQUIRE(ids[1] != 0);
  SyncClient* clients[2] = {&c0, &c1};
  const auto mid =
      fs.admin("create_match",
               {{"agents", {"ev1", "ev2"}}, {"games", 1}, {"clock", 2}, {"noise", 0}})["match_id"]
          .get<std::int64_t>();
  const std::int64_t game_id = fs.gameId(mid);
  REQUIRE(game_id != 0);

  // 1. The break, read through admin export_game: think 1.1 s, submit without get_shot.
  json exported = fs.admin("export_game", {{"game_id", game_id}});
  const auto read_at = std::chrono::steady_clock::now();
  const json& first = exported["states"].back();
  const int mover = first["to_move"] == ids[0] ? 0 : 1;
  std::this_thread::sleep_for(1100ms);
  SubmitShot brk;
  brk.game_id = game_id;
  brk.state_id = first["state_id"].get<std::int64_t>();
  brk.shot.cue_x = 0.5;
  brk.shot.cue_y = 1.8;
  brk.shot.params = {0.0, 0.0, 10.0, 270.0, 5.0};
  const double waited1 =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - read_at).count();
  auto r1 = clients[mover]->submit(brk);
  REQUIRE(r1.ok());
  exported = fs.admin("export_game", {{"game_id", game_id}});
  const double charged1 = exported["shots"].back()["time_spent"].get<double>();
  WARN("break: thought " << waited1 << " s without get_shot, charged " << charged1 << " s");
  CHECK(charged1 >= waited1);

  // 2. The next state, read through the viewer's HTTP API (no login): think past the clock.
  json web = fs.get("/api/games/" + std::to_string(game_id));
  const auto read2_at = std::chrono::steady_clock::now();
  const json& next = web["states"].back();
  REQUIRE(next["to_move"].is_number_integer());  // the break did not end the game
  const int mover2 = next["to_move"] == ids[0] ? 0 : 1;
  const double time_left = next["time_left"].get<double>();
  REQUIRE(time_left > 0.0);
  std::this_thread::sleep_for(std::chrono::duration<double>(time_left + 0.3));
  SubmitShot shot;
  shot.game_id = game_id;
  shot.state_id = next["state_id"].get<std::int64_t>();
  shot.shot.cue_x = 0.5;  // used only if the cue ball is in hand
  shot.shot.cue_y = 1.8;
  shot.shot.params = {0.0, 0.0, 10.0, 90.0, 1.0};
  const double waited2 =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - read2_at).count();
  auto r2 = clients[mover2]->submit(shot);
  REQUIRE(r2.ok());
  exported = fs.admin("export_game", {{"game_id", game_id}});
  const double charged2 = exported["shots"].back()["time_spent"].get<double>();
  WARN("next state: " << time_left << " s on the clock, thought " << waited2
                      << " s without get_shot, charged " << charged2 << " s, answer "
                      << static_cast<int>(r2->status));
  CHECK(charged2 >= waited2);
  CHECK(r2->status == SubmitStatus::kTimeExpired);
  REQUIRE(fs.waitFinished(mid, 10s));
  CHECK(fs.status(mid)["game_list"][0]["end_reason"] == 3);  // lost on time
  CHECK(fs.status(mid)["game_list"][0]["winner"] == ids[1 - mover2]);
}

TEST_CASE("fair play: get_shot's clocks count down from the moment the state was ready",
          "[server][fair]") {
  FairServer fs("clock-ready");
  IoThread io;
  SyncClient c0(io, fs.port());
  REQUIRE(c0.login("cr1") != 0);
  const auto mid = fs.admin("create_match",
                            {{"agents", {"cr1", "cr2"}}, {"games", 1}, {"clock", 30}})["match_id"]
                       .get<std::int64_t>();
  REQUIRE(fs.gameId(mid) != 0);  // ready (cr1 breaks game 0)
  std::this_thread::sleep_for(600ms);
  auto r = c0.getShot(0);
  REQUIRE(r.ok());
  REQUIRE(r->shot.has_value());
  CHECK(r->shot->clocks.time_left <= 30.0 - 0.6);
  CHECK(r->shot->clocks.time_left > 20.0);
}
