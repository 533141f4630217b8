// FastFiz's text forms of the game layer (spec §12): GameState strings (8-ball and 9-ball, as
// GameState::toString / GameState::Factory and as the server's database encoding) and the
// LogWriter's log lines. No I/O: everything reads and writes strings.
//
// Reading uses the TokenReader of physics/table_codec.h (C++ `>>` number syntax, typed errors,
// no trailing garbage). The game type comes first: 1 is 8-ball, 2 is 9-ball, anything else is
// kUnknownGameType with FastFiz's message "Unidentified gameType". A turn type the game does
// not use is kIllegalTurnType with FastFiz's "Illegal turn type in input!\n":
//   8-ball accepts TT_NORMAL, TT_BALL_IN_HAND, TT_BEHIND_LINE, TT_BREAK, TT_WIN and the two
//   8-ball decision types (0, 1, 2, 4, 5, 6, 7); TT_RESERVED and the 9-ball types are illegal;
//   9-ball accepts TT_NORMAL, TT_BALL_IN_HAND, TT_BREAK, TT_WIN, TT_NINEBALL_FIRST_SHOT and
//   TT_NINEBALL_PUSH_OUT (0, 1, 4, 5, 8, 9).
// The booleans (curPlayerStarted, open, solids) must be 0 or 1, as `>>` into a bool requires
// (kBadBoolean otherwise). 9-ball foul counters must be ≥ 0 (kOutOfRange). The times may be any
// finite double: a timeout leaves a negative time in the state.
//
// A 9-ball string carries no open/solids: parsing one sets open_table = true and solids = false,
// what FastFiz's getters return for a NineBallState. An 8-ball string carries no foul counters:
// they are set to 0.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "physics/noise.h"
#include "physics/table_codec.h"
#include "rules/game_state.h"

namespace ghostball::rules {

using physics::CodecError;
using physics::ParseError;
using physics::Parsed;

bool readGameState(physics::TokenReader& in, GameState& out);
Parsed<GameState> parseGameState(std::string_view text);

// GameState::toString, byte-identical:
//   8-ball "gametype turntype timeLeft timeLeftOpp curPlayerStarted <table> open solids"
//   9-ball "gametype turntype timeLeft timeLeftOpp curPlayerStarted <table> fouls oppFouls"
// Times with 6 significant digits (so "177.356101348964" prints as 177.356), the table as
// formatTableState — its trailing space and the separator give two spaces before open.
std::string formatGameState(const GameState& state);
// The same into a stream whose precision state is `precision20` (see appendTableState): the
// times of a state written after the first table of a log carry 20 digits.
void appendGameState(std::string& out, const GameState& state, bool& precision20);

// The server's encoded_gamestates view: times and positions with 15 significant digits, the
// table as formatTableStateServer, then "1 0" (open), "0 1" (closed, solids) or "0 0" (closed,
// stripes). An open table's solids flag is not encoded (it reads back as 0). The view is defined
// for 8-ball only; a 9-ball state is written with its foul counters in place of open/solids.
std::string formatGameStateServer(const GameState& state);

// ---------------------------------------------------------------------------------------------
// Log files (FastFiz's LogWriter, read by the web viewer).

// One executed shot as a SHOT line records it.
struct LogShot {
  physics::ShotParams executed;   // the parameters after noise (what the physics ran)
  physics::ShotParams noiseless;  // what the agent submitted
  physics::BallId ball = physics::kUnknownBall;  // called ball, 0..16
  physics::Pocket pocket = physics::Pocket::kUnknown;
  Decision decision = Decision::kNoDecision;
  double cue_x = 0.0;
  double cue_y = 0.0;
  double time_spent = 0.0;  // s
  double duration = 0.0;    // s, Shot::getDuration()
  physics::Noise noise;     // the noise that was applied
  std::string agent;        // the shooter's name
  std::string opponent;

  bool operator==(const LogShot&) const = default;
};

// Writes FastFiz's log lines into one growing text, tracking the stream's sticky precision as
// FastFiz's file stream does: the STATE line writes its table into the log stream, so from then
// on every number (the SHOT parameters, the times of later STATE lines, the first radius of
// later tables) carries 20 significant digits.
//   GTYPE <gametype>
//   STATE <GameState string>                (the state before the shot)
//   SHOT a b θ φ v nl_a nl_b nl_θ nl_φ nl_v ball pocket decision cue_x cue_y timeSpent duration
//        <noise string> "agent" "opponent"  (one line)
//   TSTATE <TableState string>
//   TSHOT a b θ φ v
//   COMMENT text
// FastFiz writes STATE/SHOT only for shots that executed (SR_OK, SR_OK_LOST_TURN); callers
// decide which shots they log.
class LogWriter {
 public:
  void gameType(GameType type);
  void state(const GameState& state);
  void shot(const LogShot& shot);
  void tableState(const physics::TableState& table);
  void tableShot(const physics::ShotParams& params);
  void comment(std::string_view text);

  const std::string& text() const { return text_; }
  bool precision20() const { return precision20_; }

 private:
  void number(double v);
  std::string text_;
  bool precision20_ = false;
};

struct LogEntry {
  enum class Tag { kGameType, kState, kShot, kTableState, kTableShot, kComment };
  Tag tag = Tag::kComment;
  GameType game_type = GameType::kEightBall;  // kGameType
  GameState state;                            // kState
  LogShot shot;                               // kShot
  physics::TableState table;                  // kTableState
  physics::ShotParams params;                 // kTableShot
  std::string comment;                        // kComment

  bool operator==(const LogEntry&) const = default;
};

// Reads a log text line by line. Errors carry the byte offset in the whole text; an unknown
// tag or a malformed quoted name is kBadLogLine, a pocket or decision outside its enumeration
// kUnknownEnumValue, a called ball outside 0..16 kUnknownBallId.
Parsed<std::vector<LogEntry>> parseLog(std::string_view text);
// Writes entries back through a LogWriter (byte-identical to FastFiz's for its own logs).
std::string formatLog(const std::vector<LogEntry>& entries);

// The XML-RPC submit_shot signature the client uses (spec §14): three ints and a string of
// identification, then a, b, θ, φ, v, cue_x, cue_y (doubles), ball, pocket, decision (ints) and
// timeSpent (double), in GameShot's field order.
inline constexpr std::string_view kSubmitShotSignature = "iisidddddddiiid";

}  // namespace ghostball::rules
