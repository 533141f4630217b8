// The game layer's value types: a game of 8-ball or 9-ball as FastFiz keeps it (spec §10.1),
// the shot an agent submits (GameShot) and what the referee answers (ShotResult).
// Enumerations carry FastFiz's integer values, which appear in its strings and protocol.
#pragma once

#include <cstdint>

#include "physics/ball.h"
#include "physics/shot_params.h"
#include "physics/table.h"
#include "physics/table_state.h"

namespace ghostball::rules {

enum class GameType : std::uint8_t { kEightBall = 1, kNineBall = 2 };

enum class TurnType : std::uint8_t {
  kNormal = 0,
  kBallInHand = 1,
  kBehindLine = 2,
  kReserved = 3,
  kBreak = 4,
  kWin = 5,  // terminal: the current player is the winner
  kEightBallFoulOnBreak = 6,
  kEightBallPocketedOnBreak = 7,
  kNineBallFirstShot = 8,
  kNineBallPushOut = 9,
};

enum class Decision : std::uint8_t {
  kNoDecision = 0,
  kKeepShooting = 1,
  kRerack = 2,
  kEightBallRerackOppShoot = 3,
  kConcede = 4,
  kNineBallPushOut = 5,
};

enum class ShotResult : std::uint8_t {
  kOk = 0,
  kOkLostTurn = 1,
  kBadParams = 2,
  kShotImpossible = 3,
  kTimeout = 4,
};

// Which referee: FastFiz's 8-ball exactly as implemented (quirks included), or the BCA
// rules the thesis describes (§1.1) on the same physics.
enum class Ruleset : std::uint8_t { kFastFiz = 0, kBca = 1 };

struct GameShot {
  physics::ShotParams params;
  double cue_x = 0.0;  // m, cue placement when the turn type requires it
  double cue_y = 0.0;  // m
  physics::BallId ball = physics::kUnknownBall;       // called ball (16: none / safety)
  physics::Pocket pocket = physics::Pocket::kUnknown;  // called pocket
  Decision decision = Decision::kNoDecision;
  double time_spent = 0.0;  // s, charged to the shooter's clock
};

struct GameState {
  GameType game_type = GameType::kEightBall;
  TurnType turn_type = TurnType::kBreak;
  double time_left = 0.0;      // s, current player; 0 means no limit
  double time_left_opp = 0.0;  // s, opponent
  bool cur_player_started = true;  // the current player is the one who broke ("player A")
  physics::TableState table;
  bool open_table = true;  // 8-ball: groups not yet assigned
  bool solids = true;      // 8-ball: the current player's group is 1–7 (flipped on every switch)
  int fouls = 0;           // 9-ball: the current player's consecutive fouls
  int fouls_opp = 0;       // 9-ball: the opponent's

  bool operator==(const GameState&) const = default;
};

}  // namespace ghostball::rules
