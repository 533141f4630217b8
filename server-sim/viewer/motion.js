// Ball motion between events, written for the viewer from the FastFiz reference (spec §2–§4):
// every ball follows closed-form sliding / rolling / spinning motion from its state at the last
// event, so the animation shows the physics' own trajectories (curved while sliding), not a
// linear interpolation between event positions. The browser test checks these positions against
// the C++ physics at sample times.
//
// A ball is a row [id, state, x, y, vx, vy, wx, wy, wz]: m, m/s, rad/s, as the server sends it.

// Spec §2 (the values the physics uses).
export const BALL_RADIUS = 0.028575; // m
export const TABLE_WIDTH = 1.116; // m, along x
export const TABLE_LENGTH = 2.236; // m, along y
export const CORNER_POCKET_WIDTH = 0.11; // m
export const SIDE_POCKET_WIDTH = 0.12; // m
const GRAVITY = 9.81; // m/s²
const MU_SLIDING = 0.2;
const MU_ROLLING = 0.015;
const MU_SPINNING = 0.044;
const EPSILON = 1e-11; // components below this are exactly zero (§4)
const VELOCITY_EPSILON = 1e-10; // m/s and rad/s: the classification threshold (§3)
// ωz decay rate 5 μsp g / 2R (rad/s²); a quarter of it while sliding, "to match PoolFiz" (§4).
const SPIN_DECAY = (5 * MU_SPINNING * GRAVITY) / (2 * BALL_RADIUS);
const SLIDING_SPIN_DECAY = 0.25 * SPIN_DECAY;
// ωx, ωy change rate while sliding, 5 μs g / 2R (rad/s², §4).
const SLIDING_ROLL_RATE = (5 * MU_SLIDING * GRAVITY) / (2 * BALL_RADIUS);

// Ball states (spec §3).
export const State = Object.freeze({
  NOT_IN_PLAY: 0,
  STATIONARY: 1,
  SPINNING: 2,
  SLIDING: 3,
  ROLLING: 4,
  POCKETED_SW: 5,
  POCKETED_SE: 10,
});

export function isInPlay(state) {
  return state >= State.STATIONARY && state <= State.ROLLING;
}

export function isPocketed(state) {
  return state >= State.POCKETED_SW && state <= State.POCKETED_SE;
}

function zeroTiny(c) {
  return Math.abs(c) < EPSILON ? 0 : c;
}

// ωz moves towards 0 by `amount` and never changes sign (§4).
function decaySpin(wz, amount) {
  if (Math.abs(wz) < EPSILON) return 0;
  if (wz > 0) return wz > amount ? wz - amount : 0;
  return -wz > amount ? wz + amount : 0;
}

// §3: the state from v and ω; the contact-point slip is u = (vx − Rωy, vy + Rωx).
function classify(b) {
  if (!isInPlay(b[1])) return;
  const speed = Math.hypot(b[4], b[5]);
  if (speed >= VELOCITY_EPSILON) {
    const slip = Math.hypot(b[4] - BALL_RADIUS * b[7], b[5] + BALL_RADIUS * b[6]);
    b[1] = slip >= VELOCITY_EPSILON ? State.SLIDING : State.ROLLING;
  } else if (Math.abs(b[8]) >= VELOCITY_EPSILON) {
    b[1] = State.SPINNING;
    b[6] = 0;
    b[7] = 0;
  } else {
    b[1] = State.STATIONARY;
    b[4] = b[5] = b[6] = b[7] = b[8] = 0;
  }
}

// The ball `dt` seconds later along its current motion (§4). Returns a new row; the input is not
// modified. Valid until the ball's next event (a transition or a collision).
export function advance(row, dt) {
  const b = row.slice();
  const [, state, , , vx, vy, wx, wy, wz] = row;
  if (state === State.SLIDING) {
    const ux = vx - BALL_RADIUS * wy;
    const uy = vy + BALL_RADIUS * wx;
    const u = Math.hypot(ux, uy);
    if (u === 0 || Math.hypot(vx, vy) === 0) return b;
    const hx = ux / u;
    const hy = uy / u;
    const decel = MU_SLIDING * GRAVITY; // m/s²
    // r(t) = r0 + v0 t − ½ μs g t² û,  v(t) = v0 − μs g t û
    b[2] += vx * dt - 0.5 * decel * dt * dt * hx;
    b[3] += vy * dt - 0.5 * decel * dt * dt * hy;
    b[4] = vx - decel * dt * hx;
    b[5] = vy - decel * dt * hy;
    // ωx −= (5 μs g / 2R) t ûy,  ωy += (5 μs g / 2R) t ûx
    b[6] = wx - SLIDING_ROLL_RATE * dt * hy;
    b[7] = wy + SLIDING_ROLL_RATE * dt * hx;
    b[8] = decaySpin(wz, SLIDING_SPIN_DECAY * dt);
  } else if (state === State.ROLLING) {
    const speed = Math.hypot(vx, vy);
    if (speed === 0) return b;
    const hx = vx / speed;
    const hy = vy / speed;
    const decel = MU_ROLLING * GRAVITY; // m/s²
    // r(t) = r0 + v0 t − ½ μr g t² v̂,  v(t) = v0 − μr g t v̂, ωx and ωy scale with |v|
    b[2] += vx * dt - 0.5 * decel * dt * dt * hx;
    b[3] += vy * dt - 0.5 * decel * dt * dt * hy;
    b[4] = vx - decel * dt * hx;
    b[5] = vy - decel * dt * hy;
    const scale = Math.hypot(b[4], b[5]) / speed;
    b[6] = wx * scale;
    b[7] = wy * scale;
    b[8] = decaySpin(wz, SPIN_DECAY * dt);
  } else if (state === State.SPINNING) {
    b[6] = 0;
    b[7] = 0;
    b[8] = decaySpin(wz, SPIN_DECAY * dt);
  } else {
    return b;
  }
  for (let i = 4; i <= 8; ++i) b[i] = zeroTiny(b[i]);
  classify(b);
  return b;
}

// Index of the last event at or before t (events sorted by time), or -1.
function lastEventAt(events, t) {
  let lo = 0;
  let hi = events.length - 1;
  let found = -1;
  while (lo <= hi) {
    const mid = (lo + hi) >> 1;
    if (events[mid].t <= t) {
      found = mid;
      lo = mid + 1;
    } else {
      hi = mid - 1;
    }
  }
  return found;
}

// Every ball `t` seconds after the strike: the server's rows at the last event at or before t,
// each advanced analytically to t. `replay` is /api/games/ID/shots/K/events.
export function ballsAt(replay, t) {
  const time = Math.max(0, t);
  const k = lastEventAt(replay.events, time);
  if (k < 0) return replay.start.map((row) => row.slice());
  const ev = replay.events[k];
  return ev.balls.map((row) => advance(row, time - ev.t));
}
