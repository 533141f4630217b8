// Players: what an agent decides for a game state. Pure computation on the rules' and the
// physics' value types; nothing here knows about sockets, threads or the protocol (the client
// in agent/client/ carries the decisions over the network).
//
//   std::unique_ptr<Player> p = makePlayer("greedy", /*seed=*/1);
//   rules::GameShot shot = p->decide(state, noise, Clock::fromState(state));
//
// decide() answers every non-terminal state: a shot when rules::isShotRequired, a decision (as
// GameShot::decision) when rules::isDecisionAllowed. The FastFiz shot semantics hold: ball 16 /
// pocket 6 when nothing is called, cue_x/cue_y meaningful only when a position is required.
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "physics/noise.h"
#include "rules/game_state.h"

namespace ghostball::agent {

// The thinking budget handed to a player: a wall-clock deadline (derived from the server's clock
// minus a safety margin) and the clocks as the server reported them (0: no limit).
struct Clock {
  using time_point = std::chrono::steady_clock::time_point;

  time_point deadline = time_point::max();
  double time_left = 0.0;      // s, the player's
  double time_left_opp = 0.0;  // s, the opponent's

  // No limit at all.
  static Clock unlimited() { return {}; }
  // A budget of `seconds` from now.
  static Clock in(double seconds);
  // The state's own clocks (FastFiz: 0 = no limit), keeping `margin` seconds in reserve.
  static Clock fromState(const rules::GameState& s, double margin = 0.5);

  bool limited() const { return deadline != time_point::max(); }
  bool expired() const { return std::chrono::steady_clock::now() >= deadline; }
  double remainingSeconds() const;  // +inf when unlimited
};

class Player {
 public:
  virtual ~Player() = default;

  virtual std::string_view name() const = 0;

  // The answer to `state` (which must not be terminal). The default dispatches like FastFiz's
  // AIBase::computeShot: breakShot() on TT_BREAK, shot() on the other shot turn types,
  // decision() on the decision turn types.
  virtual rules::GameShot decide(const rules::GameState& state, const physics::Noise& noise,
                                 const Clock& budget);

 protected:
  virtual rules::GameShot breakShot(const rules::GameState& state, const physics::Noise& noise,
                                    const Clock& budget) = 0;
  virtual rules::GameShot shot(const rules::GameState& state, const physics::Noise& noise,
                               const Clock& budget) = 0;
  // Default: AIBase's — DEC_RERACK on the 8-ball decision turn types, DEC_KEEP_SHOOTING on a
  // 9-ball push-out.
  virtual rules::GameShot decision(const rules::GameState& state, const Clock& budget);
};

// A GameShot that concedes.
rules::GameShot concession();
// A GameShot carrying only a decision.
rules::GameShot decisionShot(rules::Decision d);

// How a player is built beyond its name and seed (issue 8). Players ignore what they have no use
// for: the baselines take neither a parameter file nor threads.
struct PlayerOptions {
  std::string params_file;  // JSON file of tunables (jpool: agent/planner's parameter struct); "" =
                            // defaults
  int threads = 1;  // worker threads for planning; the same seed and threads give the same shot
  // When set, the file's content, handed over by a caller that has it but not the file (a Dask
  // worker): read instead of params_file, which then only names it in messages.
  std::string params_text;
};

// The names makePlayer accepts: "conceder", "random", "greedy", "jpool" (agent/planner/).
std::vector<std::string> playerNames();
// nullptr for an unknown name. `seed` makes random choices reproducible.
std::unique_ptr<Player> makePlayer(std::string_view name, std::uint64_t seed = 1);
// As above; throws std::invalid_argument with a message naming the file when options.params_file
// cannot be read or does not parse.
std::unique_ptr<Player> makePlayer(std::string_view name, std::uint64_t seed,
                                   const PlayerOptions& options);

}  // namespace ghostball::agent
