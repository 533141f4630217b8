// 9-ball as FastFiz encodes it (spec §10.5), with the choices docs/rules.md records where the
// spec is silent.
#pragma once

#include "physics/events.h"
#include "physics/rng.h"
#include "physics/table_state.h"
#include "rules/game.h"

namespace ghostball::rules::nine_ball {

ShotReport prepare(GameState& state, const GameShot& shot);

Verdict judge(const GameState& placed, const GameShot& shot, const physics::ShotSummary& summary,
              const physics::TableState& post);

// The lowest-numbered object ball in play, or kUnknownBall when none is.
physics::BallId lowestBall(const physics::TableState& table);

}  // namespace ghostball::rules::nine_ball
