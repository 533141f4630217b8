// The table on a canvas: cloth, rails, pockets, numbered balls in their colours, trajectories.
import {
  BALL_RADIUS,
  CORNER_POCKET_WIDTH,
  SIDE_POCKET_WIDTH,
  TABLE_LENGTH,
  TABLE_WIDTH,
  isInPlay,
  isPocketed,
} from "./motion.js";

// Standard ball colours: 1–8 solids, 9–15 the same colours striped.
const COLOURS = ["#f4f1e8", "#f2c200", "#1450c8", "#d2201e", "#5b2a86", "#f07d12", "#0c8a3c",
  "#7a1c1c", "#111111"];
const colourOf = (id) => (id === 0 ? COLOURS[0] : COLOURS[((id - 1) % 8) + 1]);
const MARGIN_PX = 34; // rail width drawn around the playing surface

function scale(c) {
  return Math.min((c.width - 2 * MARGIN_PX) / TABLE_WIDTH, (c.height - 2 * MARGIN_PX) / TABLE_LENGTH);
}

// Table metres to canvas pixels, north (y = L) at the top.
export function toPx(c, x, y) {
  const s = scale(c);
  return [MARGIN_PX + x * s, MARGIN_PX + (TABLE_LENGTH - y) * s];
}

function drawTable(ctx, calledPocket) {
  const s = scale(ctx.canvas);
  const [x0, y0] = toPx(ctx.canvas, 0, TABLE_LENGTH);
  ctx.fillStyle = "#5a3517";
  ctx.fillRect(x0 - MARGIN_PX, y0 - MARGIN_PX, TABLE_WIDTH * s + 2 * MARGIN_PX,
    TABLE_LENGTH * s + 2 * MARGIN_PX);
  ctx.fillStyle = "#0f6b3a";
  ctx.fillRect(x0, y0, TABLE_WIDTH * s, TABLE_LENGTH * s);
  // Head string and foot spot (spec §1).
  ctx.strokeStyle = "rgba(255,255,255,0.25)";
  ctx.beginPath();
  ctx.moveTo(...toPx(ctx.canvas, 0, 0.75 * TABLE_LENGTH));
  ctx.lineTo(...toPx(ctx.canvas, TABLE_WIDTH, 0.75 * TABLE_LENGTH));
  ctx.stroke();
  ctx.fillStyle = "rgba(255,255,255,0.4)";
  ctx.beginPath();
  ctx.arc(...toPx(ctx.canvas, TABLE_WIDTH / 2, TABLE_LENGTH / 4), 2, 0, 2 * Math.PI);
  ctx.fill();
  for (const [name, x, y, w] of pockets()) {
    ctx.fillStyle = name === calledPocket ? "#c90" : "#050505";
    ctx.beginPath();
    ctx.arc(...toPx(ctx.canvas, x, y), (w / 2) * s, 0, 2 * Math.PI);
    ctx.fill();
  }
}

// [name, x, y, mouth width] at the corners and the middle of the long rails (spec §1).
function pockets() {
  const W = TABLE_WIDTH;
  const L = TABLE_LENGTH;
  const c = CORNER_POCKET_WIDTH;
  const sd = SIDE_POCKET_WIDTH;
  return [["SW", 0, 0, c], ["W", 0, L / 2, sd], ["NW", 0, L, c], ["NE", W, L, c],
    ["E", W, L / 2, sd], ["SE", W, 0, c]];
}

function drawBall(ctx, id, x, y, ring, lowest) {
  drawBallPx(ctx, id, ...toPx(ctx.canvas, x, y), ring);
  if (lowest) {
    // 9-ball: the ball the shooter must hit first, a dashed white ring outside the call's ring.
    const [px, py] = toPx(ctx.canvas, x, y);
    ctx.strokeStyle = "#fff";
    ctx.lineWidth = 1.5;
    ctx.setLineDash([4, 3]);
    ctx.beginPath();
    ctx.arc(px, py, BALL_RADIUS * scale(ctx.canvas) + 6, 0, 2 * Math.PI);
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.lineWidth = 1;
  }
}

function drawBallPx(ctx, id, px, py, ring) {
  const r = BALL_RADIUS * scale(ctx.canvas);
  ctx.save();
  ctx.beginPath();
  ctx.arc(px, py, r, 0, 2 * Math.PI);
  ctx.clip();
  ctx.fillStyle = id >= 9 ? "#f4f1e8" : colourOf(id);
  ctx.fillRect(px - r, py - r, 2 * r, 2 * r);
  if (id >= 9) {
    ctx.fillStyle = colourOf(id);
    ctx.fillRect(px - r, py - 0.55 * r, 2 * r, 1.1 * r);
  }
  ctx.restore();
  if (id > 0) {
    ctx.fillStyle = "#fff";
    ctx.beginPath();
    ctx.arc(px, py, 0.5 * r, 0, 2 * Math.PI);
    ctx.fill();
    ctx.fillStyle = "#000";
    ctx.font = `bold ${Math.round(0.62 * r)}px sans-serif`;
    ctx.textAlign = "center";
    ctx.textBaseline = "middle";
    ctx.fillText(String(id), px, py + 0.5);
  }
  if (ring) {
    ctx.strokeStyle = "#fd3";
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.arc(px, py, r + 3, 0, 2 * Math.PI);
    ctx.stroke();
    ctx.lineWidth = 1;
  }
}

// Each ball's path from the strike up to t (s).
function drawTraces(ctx, replay, t) {
  if (!replay?.trace?.length) return;
  const ids = replay.trace[0].balls.map((b) => b[0]);
  ids.forEach((id, i) => {
    ctx.strokeStyle = id === 0 ? "rgba(255,255,255,0.7)" : colourOf(id);
    ctx.globalAlpha = 0.7;
    ctx.lineWidth = 2;
    ctx.beginPath();
    let started = false;
    let last = null;
    for (const sample of replay.trace) {
      if (sample.t > t) break;
      const b = sample.balls[i];
      if (!isInPlay(b[1]) && !isPocketed(b[1])) continue;
      if (last && last[2] === b[2] && last[3] === b[3]) continue;
      const [px, py] = toPx(ctx.canvas, b[2], b[3]);
      if (started) ctx.lineTo(px, py);
      else ctx.moveTo(px, py);
      started = true;
      last = b;
    }
    if (started) ctx.stroke();
    ctx.globalAlpha = 1;
    ctx.lineWidth = 1;
  });
}

// Draws the table, the trajectories of `replay` up to t (s), the balls (rows [id, state, x, y,
// ...]) and, at the strike, the aim of `shot`. Returns the balls drawn on the cloth as
// [{id, state, x, y}] (pocketed ones sit in the bottom rail). `lowest` (9-ball) is ringed.
export function drawScene(c, { balls, replay, t, shot, lowest }) {
  const ctx = c.getContext("2d");
  ctx.clearRect(0, 0, c.width, c.height);
  drawTable(ctx, shot?.pocket);
  drawTraces(ctx, replay, t);
  const drawn = [];
  let tray = 0;
  for (const b of balls) {
    const [id, state, x, y] = b;
    if (isInPlay(state)) {
      drawBall(ctx, id, x, y, shot && shot.ball === id && t === 0, id === lowest);
      drawn.push({ id, state, x, y });
    } else if (isPocketed(state)) {
      // Pocketed balls line up in the bottom rail, in table order.
      const r = BALL_RADIUS * scale(c);
      const [, bottom] = toPx(c, 0, 0);
      drawBallPx(ctx, id, MARGIN_PX + (tray++ + 0.5) * 2.2 * r, bottom + MARGIN_PX / 2, false);
    }
  }
  // The cue's aim at the strike: a line along the executed φ from the cue ball.
  const cue = balls.find((b) => b[0] === 0);
  if (shot?.executed && cue && t === 0) {
    const phi = (shot.executed.phi * Math.PI) / 180;
    ctx.strokeStyle = "rgba(255,255,255,0.5)";
    ctx.setLineDash([4, 4]);
    ctx.beginPath();
    ctx.moveTo(...toPx(c, cue[2], cue[3]));
    ctx.lineTo(...toPx(c, cue[2] + 0.5 * Math.cos(phi), cue[3] + 0.5 * Math.sin(phi)));
    ctx.stroke();
    ctx.setLineDash([]);
  }
  return drawn;
}
