// The cue strike: shot parameters → the cue ball's initial velocity and spin (spec §5).
#pragma once

#include "physics/ball.h"
#include "physics/shot_params.h"

namespace ghostball::physics {

// Sets the cue ball's v and ω from the shot and classifies it. No squirt, swerve or jump.
void applyCueStrike(Ball& cue, const ShotParams& shot);

}  // namespace ghostball::physics
