// The administration that works on the records file alone — so `ghostball-server create-match`
// and friends run with or without a server on the same database (a running server picks up
// scheduled matches within its poll interval) — and what every view of a match shows. No SQL
// here: the game store reads (game_store_reads.h) and writes (game_store.h) the tables below,
// which game_store.cpp creates and migrates. All functions expect the caller to serialise access
// to the Db.
//
//   agents(id, name, config, owner, pwhash)                FastFiz's identity is (name, config);
//                                                          pwhash NULL only in files of older
//                                                          builds (see agent_registry.h)
//   tournaments(id, name, games_per_match)
//   matches(id, tournament_id, agent1, agent2, games, game_type, ruleset, noise1, noise2,
//           clock, mode, status: scheduled|running|finished, secret (hex; never shown before
//           the match has finished), seed_commitment, seed_origin: secret|pinned|legacy)
//   games(id, match_id, game_no, player1 (breaks), player2, status: playing|finished,
//         winner, end_reason, shots)
//   states(id = state_id, game_id, seq, agent_id (to move; NULL when terminal), state_info,
//          state_json, time_left, time_left_opp)
//   shots(id, game_id, state_id, agent_id, a b theta phi v (intended), na nb ntheta nphi nv
//         (executed, after noise), cue_x, cue_y, ball, pocket, decision, time_spent_client,
//         time_spent (the server's), result, foul, summary (JSON event summary))
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "physics/noise.h"
#include "rules/game_state.h"
#include "rules/names.h"
#include "server-sim/agent_registry.h"
#include "server-sim/db.h"
#include "server-sim/game_store_reads.h"
#include "server-sim/match_engine.h"

namespace ghostball::server {

double nowEpoch();  // wall clock, seconds since 1970

// What a match plays. Agents are named by id or (name, config) (agent_registry.h); new ones
// are created with a password (AgentProvisioning).

struct MatchSpec {
  AgentRef agent1;
  AgentRef agent2;
  int games = 2;
  rules::GameType game = rules::GameType::kEightBall;
  rules::Ruleset ruleset = rules::Ruleset::kFastFiz;  // 8-ball only (bca has no 9-ball)
  physics::Noise noise1 = physics::Noise::fastfiz();  // agent1's
  physics::Noise noise2 = physics::Noise::fastfiz();  // agent2's
  double clock = 600.0;                               // s per player per game; 0: no limit
  MatchMode mode = MatchMode::kNormal;
  // Set: the operator pins the match's draws for a test (pinnedSecret, recorded as pinned);
  // unset: a secret from the CSPRNG, as every real match should have (issue 15).
  std::optional<std::uint64_t> seed;
  std::optional<std::int64_t> tournament_id;
};

// The name of a matches.game_type value ("eight", "nine"; what FastFiz's Factory reads, §12).
std::string_view gameColumnName(std::int64_t game_type);

// Parses admin arguments (JSON object: agent1, agent2 or agents [a, b] — each an id or
// "name[:config]" —, games, game ("eight" | "nine"), ruleset, noise (FastFiz noise string or a
// factor number), noise2, clock, mode, seed). Throws std::invalid_argument with a message on bad
// input.
MatchSpec matchSpecFromJson(const nlohmann::json& args);

// A match's seed as anybody may see it (issue 15): seed_commitment, seed_origin and seed_pinned
// always; the secret itself, as `seed`, only once the match has finished (status "finished").
void putSeedFields(nlohmann::json& out, std::string_view status, const std::string& secret_hex,
                   const std::string& commitment, const std::string& origin);

// What every view of a game (export-game, the viewer's /api/games/ID) shows of its match: game,
// ruleset, clock, mode, match_status and the seed fields.
void putGameMatchFields(nlohmann::json& out, const MatchRow& match);

// Shot parameters {a, b, theta, phi, v} as export-game and the viewer show them.
nlohmann::json shotParamsJson(const physics::ShotParams& p);

// Inserts a scheduled match (creating new agents through `provisioning`); returns its id.
std::int64_t createMatch(Db& db, const MatchSpec& spec, AgentProvisioning& provisioning);
// A round robin among `agents` (every pair once); `spec` gives games/noise/clock/... Returns the
// tournament id; the matches are scheduled, each with its own secret (a pinned seed N pins match
// k to N + 7919·k). The name follows the display-text rule.
std::int64_t createTournament(Db& db, const std::string& name, const std::vector<AgentRef>& agents,
                              MatchSpec spec, AgentProvisioning& provisioning);

// {"agents":[{agent_id,name,games,wins,off_break_wins,shots,fouls,mean_think_s}...],
//  "matches":[{match_id,status,games,games_done,agent1,agent2, seed fields}...]} for a match, a
//  tournament
// or (both empty) everything.
nlohmann::json results(Db& db, std::optional<std::int64_t> match_id,
                       std::optional<std::int64_t> tournament_id);
// A fixed-width text table of results()["agents"].
std::string formatResultsTable(const nlohmann::json& results);

// The whole game: match, players, every state and every submission in order. nullopt if there
// is no such game.
std::optional<nlohmann::json> exportGame(Db& db, std::int64_t game_id);

}  // namespace ghostball::server
