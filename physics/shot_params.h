// The five cue parameters of a shot, in FastFiz's units (spec §5).
#pragma once

namespace ghostball::physics {

struct ShotParams {
  double a = 0.0;      // mm, tip offset right of centre (seen from behind the cue)
  double b = 0.0;      // mm, tip offset above centre
  double theta = 0.0;  // degrees, cue elevation
  double phi = 0.0;    // degrees, counter-clockwise from +x: the cue ball's direction
  double v = 0.0;      // m/s, cue speed

  constexpr bool operator==(const ShotParams&) const = default;
};

}  // namespace ghostball::physics
