// `ghostball eval …` (issue 8 item 6): a player measured in process, with the server's referee
// (agent/local_game.h over rules::executeShot), games in parallel on a thread pool, a progress
// bar on stderr, a final table on stdout and optionally JSON. Game i is seeded from (seed, i)
// only, and its players are built afresh from that seed, so the results do not depend on --jobs.
//
//   offbreak  the player breaks every game against the conceder (thesis §5.1)
//   success   shot success rate and average streak length (§5.2), the same games by default
//   match     A against B, breaks alternating
//   runout    from each GameState of a file until the turn is lost
//   positions writes such a file, reproducibly from a seed
//
// Shards (issue 18): `--shard K/N` plays games K, K+N, … of the run, each seeded exactly as in the
// full run, and its JSON carries every game's tallies, so mergeEvalJson of the N shards' JSON is
// the full run's JSON (decision times and wall time aside: they are measured, not computed).
#pragma once

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "agent/break/proportion.h"
#include "agent/local_game.h"
#include "rules/game_state.h"

namespace ghostball::cli {

// Which games of a run this process plays: index, index + count, … ({0, 1}: all of them).
struct Shard {
  int index = 0;
  int count = 1;
  bool operator==(const Shard&) const = default;
};
// "K/N" with 0 <= K < N; throws std::invalid_argument otherwise.
Shard parseShard(const std::string& text);
// The games of a run of `total` games that `shard` plays, in increasing order.
std::vector<int> shardGames(int total, Shard shard);

struct EvalOptions {
  int games = 200;
  double noise = 1.0;  // × E_FastFiz (physics::kFastFizSigmas); 0: none
  std::uint64_t seed = 1;
  int jobs = 0;  // games in parallel; 0: the hardware threads
  std::string player = "greedy";
  std::string params_file;  // agent::PlayerOptions::params_file
  // The contents of params_file when the caller read it already (a Dask worker on another host
  // has no such file); params_file then only names it in the results.
  std::string params_text;
  // match: B's parameters (default: params_file's, shared), as above.
  std::string params_b_file, params_b_text;
  // match: games 2k and 2k+1 share the seed of pair k (the same rack and noise stream), A breaking
  // the first and B the second, so a pair's score cancels the luck of the rack (the SPRT's pairs).
  bool paired = false;
  Shard shard;
  int threads = 1;  // agent::PlayerOptions::threads
  std::string opponent = "conceder";
  std::string ruleset = "fastfiz";  // fastfiz | bca
  std::string game = "eight";       // rules::gameTypeName: eight | nine
  double clock = 600.0;             // s per player per game (the tournament's); 0: no limit
  std::string json;                 // also write the results here
  std::string lost_positions;       // also write the positions of lost shot turns here
  bool progress = true;             // the progress bar on stderr
};

// The seed of game i of a run: unrelated streams for neighbouring i and seeds.
std::uint64_t evalGameSeed(std::uint64_t seed, int game);
// The seed a player of that game is built with (side 0: player A).
std::uint64_t evalPlayerSeed(std::uint64_t game_seed, int side);

// Why the breaker of an off-break game lost the turn (or the game) first.
enum class TurnLoss : std::uint8_t {
  kNone,         // won off the break
  kBreakFailed,  // the break lost the turn (a foul, or no ball and fewer than 4 rails)
  kMiss,         // a later shot pocketed nothing legally, no foul
  kFoul,         // a later shot fouled
  kEightBall,    // lost the game on the 8-ball (pocketed early or with a foul)
  kTime,         // overran the clock
  kConceded,     // conceded (the player's choice, or after 10 impossible resubmissions)
  kOther,        // a draw (the shot cap) or a rules error
};
inline constexpr int kTurnLossKinds = 8;

// What limited a lost shot turn (an executed shot that lost the turn or the game), found by
// replaying the decided shot on the same state: without noise it would have kept the turn, and
// it keeps it in at least 90% of kHardShotReplays replays under the game's own noise (execution:
// a sure shot that the noise beat) or in fewer (hard shot: the position left no sure shot, so
// the lost turn was decided a shot earlier); it fails even without noise and no straight-in
// ghost-ball shot was there (position: greedy's agent/players.h ghostShots list from the cue
// ball was empty, ball in hand excepted); otherwise the choice itself (selection). The last
// kind was added after the first three, so older JSON keeps its indices.
enum class LossCause : std::uint8_t { kExecution, kPosition, kSelection, kHardShot };
inline constexpr int kLossCauses = 4;
inline constexpr int kHardShotReplays = 100;
inline constexpr double kSureShotSuccess = 0.9;
const char* lossCauseName(LossCause c);
const char* turnLossName(TurnLoss l);
// The table's and the JSON's name of a loss kind in `game`: 9-ball has no 8-ball, and its
// kEightBall is the game lost outright (the third consecutive foul, spec §10.5).
const char* turnLossName(TurnLoss l, rules::GameType game);
// EvalOptions::game as the rules' type; throws std::invalid_argument for an unknown name.
rules::GameType evalGameType(const EvalOptions& o);

// A position in which a lost shot turn was decided (or the one before it), as a comment line and
// a FastFiz GameState string: `eval runout` and `ghostball plan` read these back.
struct LostPosition {
  std::string comment;  // e.g. "lost shot 7 (position), game 12"
  std::string state;    // formatGameState
};

// What one side did in one game, from the loop's per-turn records.
struct SideTally {
  int shots = 0;        // shot turns (decision turns not included)
  int kept = 0;         // shot turns after which the side kept the turn or won
  int break_shots = 0;  // of `shots`, breaks
  int break_kept = 0;
  int breaks_pocketing = 0;  // breaks that dropped an object ball and kept the turn
  int visits = 0;            // maximal runs of consecutive shot turns
  int decisions = 0;         // decision turns
  int fouls = 0;
  int balls_pocketed = 0;  // object balls dropped on its shot turns
  // 8-ball safeties: shot turns after the break that call nothing (thesis §4.4.3), and what
  // followed: the opponent's next shot turn missed (lost the turn) or potted (kept it).
  int safeties = 0;
  int safeties_opponent_missed = 0;
  int safeties_opponent_potted = 0;
  std::vector<double> think_s;        // s, wall time of each decide()
  int loss_causes[kLossCauses] = {};  // lost shot turns by LossCause
  TurnLoss first_loss = TurnLoss::kNone;
  bool ran_out = false;  // won without ever losing the turn
  // The positions around each lost shot turn, for --lost-positions: the state the lost shot was
  // decided on and the one before it in the same visit (where the position was played for).
  std::vector<LostPosition> lost_positions;
};

struct GameTally {
  int index = 0;  // the game's number in the run (its seed is evalGameSeed(seed, index))
  agent::LocalGameResult result;
  SideTally side[2];  // 0: player A (who broke, or who is to move in a runout position)
};

// Builds players (throws std::invalid_argument for an unknown name or a bad params file). `side`
// 1 is match's B, with B's parameters.
std::unique_ptr<agent::Player> buildPlayer(const std::string& name, std::uint64_t seed,
                                           const EvalOptions& o, int side = 0);
agent::LocalGameOptions localOptions(const EvalOptions& o);

// Plays o.shard's games of a run of `count` on o.jobs threads; `play(i)` plays game i and must
// depend on i only. Returns the tallies (index set) in game order.
std::vector<GameTally> runGames(int count, const EvalOptions& o, const std::string& label,
                                const std::function<GameTally(int)>& play);

// One game with per-turn tallies. `stop_at_turn_loss_of`: end at that side's first lost shot turn
// (-1: play to the end).
GameTally playTallied(agent::Player& a, agent::Player& b, std::uint64_t seed,
                      const agent::LocalGameOptions& lo, const rules::GameState* start = nullptr,
                      int stop_at_turn_loss_of = -1);

// Decision times of a set of decide() calls.
struct TimeStats {
  std::size_t count = 0;
  double median = 0.0, p90 = 0.0, max = 0.0;  // s
};
TimeStats timeStats(std::vector<double> seconds);

// --- The commands' results (what the tables and the JSON show) ---

struct OffBreakResult {
  int games = 0;
  agent::Proportion wins;           // off-break wins
  int losses[kTurnLossKinds] = {};  // by TurnLoss
  int games_lost_on_time = 0;
  int shots = 0, kept = 0, visits = 0, decisions = 0;
  int break_shots = 0, break_kept = 0, breaks_pocketing = 0;
  int loss_causes[kLossCauses] = {};
  TimeStats think;
  double seconds = 0.0;            // wall time of the run
  std::string lost_positions;      // lostPositionsText of the games, the measured player's side
  std::vector<GameTally> tallies;  // the games played (a shard's), for the JSON and merging
};

// Off-break games (the player breaks, the conceder answers): the numbers of both offbreak and
// success come from these.
OffBreakResult evalOffBreak(const EvalOptions& o);
// success: the same games against o.opponent (the conceder by default, as §5.2 did).
OffBreakResult evalSuccess(const EvalOptions& o);
// The figures of offbreak and success from the games' tallies (in game order).
OffBreakResult summarizeOffBreak(std::vector<GameTally> games);
void printOffBreak(std::ostream& os, const EvalOptions& o, const OffBreakResult& r);
void printSuccess(std::ostream& os, const EvalOptions& o, const OffBreakResult& r);

struct MatchSide {
  std::string name;
  agent::Proportion wins;
  int off_break_wins = 0;  // won without the opponent ever shooting (as breaker)
  int breaks = 0;
  int shots = 0, kept = 0, fouls = 0, time_losses = 0, bad_params = 0;
  int loss_causes[kLossCauses] = {};
  // Its 8-ball safeties (SideTally), and how many of them were in games it went on to win.
  int safeties = 0, safeties_opponent_missed = 0, safeties_opponent_potted = 0;
  int safeties_in_won_games = 0;
  TimeStats think;
};
struct MatchResult {
  int games = 0, draws = 0;
  MatchSide side[2];
  double seconds = 0.0;
  std::vector<GameTally> tallies;
};
MatchResult evalMatch(const EvalOptions& o, const std::string& a, const std::string& b);
// Game i of a match: A breaks the even games; side 0 of its tally is the breaker.
inline bool matchABreaks(int game) {
  return game % 2 == 0;
}
MatchResult summarizeMatch(const std::string& a, const std::string& b,
                           std::vector<GameTally> games);
void printMatch(std::ostream& os, const EvalOptions& o, const MatchResult& r);

// Reads a positions file: one FastFiz GameState string per line; blank lines and lines starting
// with '#' are skipped. Throws std::invalid_argument naming the line number and the parse error,
// or a state that does not require a shot.
std::vector<rules::GameState> parsePositions(const std::string& text, const std::string& name);
// parsePositions of a file's contents; throws std::runtime_error if it cannot be read.
std::vector<rules::GameState> readPositionsFile(const std::string& path);

struct RunoutResult {
  int positions = 0;
  agent::Proportion runouts;
  std::vector<int> balls;  // object balls pocketed per position
  std::vector<bool> ran_out;
  int shots = 0, kept = 0, time_losses = 0;
  int loss_causes[kLossCauses] = {};
  TimeStats think;
  double seconds = 0.0;
  std::string lost_positions;  // lostPositionsText of the runs
  std::vector<GameTally> tallies;
};
RunoutResult evalRunout(const EvalOptions& o, const std::vector<rules::GameState>& positions);
RunoutResult summarizeRunout(std::vector<GameTally> games);
void printRunout(std::ostream& os, const EvalOptions& o, const RunoutResult& r);

// `count` mid-game positions of `game` with a shot required: from seeded racks, greedy against
// greedy at E_FastFiz noise for a seeded number of turns; the clocks are set to 0 (no limit).
std::vector<rules::GameState> generatePositions(int count, std::uint64_t seed,
                                                rules::GameType game = rules::GameType::kEightBall);

// The lost-turn positions of `games` as a positions file (parsePositions reads it back), each
// named by its game's index in the run.
std::string lostPositionsText(const std::vector<GameTally>& games, int side);

// JSON forms (written by --json). o.games is the whole run's (runout: its positions), of which
// o.shard's games are in `r`; each game's tallies are under "per_game".
std::string offBreakJson(const EvalOptions& o, const OffBreakResult& r, const char* command);
std::string matchJson(const EvalOptions& o, const MatchResult& r);
std::string runoutJson(const EvalOptions& o, const RunoutResult& r);

// What an eval command printed and wrote: its table, its JSON and its lost positions.
struct EvalOutput {
  std::string table, json, lost_positions;
};
// `ghostball eval merge`: the JSON of the shards of one run (the same command and options, every
// shard of 0/N … N-1/N once) as the unsharded run's EvalOutput. Throws std::invalid_argument
// naming what does not fit (another command, other options, a missing or repeated shard).
EvalOutput mergeEvalJson(const std::vector<std::string>& shard_json);

}  // namespace ghostball::cli
