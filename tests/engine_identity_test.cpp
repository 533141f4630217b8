// One seeded match played twice: in process on the match engine (players called directly), and
// through a real ghostball server over loopback TCP with two JSON agents. Every recorded state
// must be the same: the server adds sessions, clocks and records around the engine, nothing else.
#include <catch2/catch.hpp>

#include <map>
#include <utility>
#include <vector>

#include <spdlog/spdlog.h>

#include "agent/client/agent_client.h"
#include "agent/player.h"
#include "agent/retry_policy.h"
#include "physics/simulator.h"
#include "rules/game_codec.h"
#include "server-sim/match_engine.h"
#include "server-sim/server.h"
#include "server_test_support.h"

using namespace ghostball;
using nlohmann::json;
using server::GameInPlay;
using server::MatchSetup;

namespace {

using StateKey = std::pair<int, int>;  // (game_no, seq)

// The match on the engine alone, the players answering as the agents do (same shot again after
// an impossible one, then a concession).
std::map<StateKey, std::string> playInProcess(const MatchSetup& m) {
  auto first = agent::makePlayer("greedy", 1);
  auto second = agent::makePlayer("greedy", 1);
  const agent::RetryPolicy retry;
  physics::Simulator sim;
  std::map<StateKey, std::string> states;
  for (int game_no = 0; game_no < m.games; ++game_no) {
    const server::NewGame fresh = server::newGame(m, game_no);
    GameInPlay g;
    g.game_no = game_no;
    g.player[0] = fresh.player[0];
    g.player[1] = fresh.player[1];
    g.state = fresh.state;
    states[{game_no, 0}] = rules::formatGameState(g.state);
    for (int submissions = 0; submissions < 1000; ++submissions) {
      agent::Player& p = g.toMove() == m.agent[0] ? *first : *second;
      rules::GameShot shot = p.decide(g.state, server::noiseFor(m, g), agent::Clock::unlimited());
      server::SubmitStep step = server::submit(m, g, shot, 0.0, sim);
      while (step.status == protocol::SubmitStatus::kShotImpossibleResubmit) {
        ++g.attempts;
        if (retry.afterImpossible(g.attempts) == agent::RetryAction::kConcede)
          shot = agent::concession();
        step = server::submit(m, g, shot, 0.0, sim);
      }
      REQUIRE_FALSE(step.error.has_value());
      if (step.next_state) {
        g.state = *step.next_state;
        g.attempts = 0;
        states[{game_no, ++g.seq}] = rules::formatGameState(g.state);
      }
      if (step.over) break;
    }
  }
  return states;
}

}  // namespace

TEST_CASE(
    "match engine: a seeded match in process and through a real server records the same "
    "states",
    "[engine][identity]") {
  spdlog::set_level(spdlog::level::err);
  server::ServerOptions o;
  o.db_path = server_test::tempDb("identity");
  o.port = 0;
  o.kdf = server::KdfCost::minimal();
  o.db_poll = std::chrono::milliseconds(20);
  server::Server srv(o);
  REQUIRE_FALSE(srv.start().has_value());
  // No clock: the server's wall-clock measurements are then charged to nobody.
  auto created =
      srv.admin("create_match", json{{"agents", {"first", "second"}},
                                     {"games", 2},
                                     {"seed", 11},
                                     {"clock", 0},
                                     {"noise", 1},
                                     {"credentials", {{"first", "pw"}, {"second", "pw"}}}});
  REQUIRE(created.ok());
  const auto match_id = created.value()["match_id"].get<std::int64_t>();

  server_test::IoThread io;
  std::vector<std::shared_ptr<agent::AgentClient>> agents;
  for (const char* name : {"first", "second"}) {
    agent::AgentClientOptions ao;
    ao.port = std::to_string(srv.port());
    ao.name = name;
    ao.password = "pw";
    agents.push_back(
        agent::AgentClient::create(io.io.get_executor(), agent::makePlayer("greedy", 1), ao));
    agents.back()->start();
  }
  bool finished = false;
  for (int i = 0; i < 6000 && !finished; ++i) {
    auto st = srv.admin("match_status", json{{"match_id", match_id}});
    REQUIRE(st.ok());
    finished = st.value()["status"] == "finished";
    if (!finished) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  for (auto& a : agents) a->stop();
  REQUIRE(finished);

  std::map<StateKey, std::string> served;
  MatchSetup setup;
  {
    server::GameStore store(o.db_path);
    auto loaded = store.loadMatch(match_id);
    REQUIRE(loaded.has_value());
    setup = loaded->setup;
    auto s = store.db().prepare(
        "SELECT g.game_no, st.seq, st.state_info FROM states st JOIN games g ON g.id=st.game_id "
        "WHERE g.match_id=?1");
    s.args(match_id);
    while (s.step())
      served[{static_cast<int>(s.integer(0)), static_cast<int>(s.integer(1))}] = s.text(2);
  }
  srv.stop();

  const auto in_process = playInProcess(setup);
  REQUIRE(served.size() > 4);
  CHECK(served.size() == in_process.size());
  for (const auto& [key, state] : in_process) {
    INFO("game " << key.first << " state " << key.second);
    REQUIRE(served.count(key) == 1);
    CHECK(served.at(key) == state);
  }
}
