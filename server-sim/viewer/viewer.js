// The replay viewer: lists the server's matches and games, replays a game shot by shot on a
// canvas (the server re-simulates each shot; motion.js moves the balls between its events), and
// follows games in progress by polling. URL: /#game=ID&shot=K.
//
// window.ghostballViewer is the hook the browser test drives: goto(k, t), drawnBalls(),
// positionsAt(k, t), and the load timings.
import {
  BALL_RADIUS,
  CORNER_POCKET_WIDTH,
  SIDE_POCKET_WIDTH,
  TABLE_LENGTH,
  TABLE_WIDTH,
  ballsAt,
  isInPlay,
  isPocketed,
} from "./motion.js";

const POLL_MS = 1000; // how often a game in progress (and the match list) is fetched again
const PAUSE_BETWEEN_SHOTS_S = 0.8; // wall-clock seconds of rest after a shot while playing
const TRACE_STEP_S = 1 / 100; // sampling of the drawn trajectories (s of shot time)

// Standard ball colours: 1–8 solids, 9–15 the same colours striped.
const COLOURS = ["#f4f1e8", "#f2c200", "#1450c8", "#d2201e", "#5b2a86", "#f07d12", "#0c8a3c",
  "#7a1c1c", "#111111"];
const colourOf = (id) => (id === 0 ? COLOURS[0] : COLOURS[((id - 1) % 8) + 1]);
const POCKET_NAMES = ["SW", "W", "NW", "NE", "E", "SE"];
const TURN_TYPES = ["normal", "ball in hand", "behind the line", "reserved", "break", "win",
  "foul on break", "8 pocketed on break", "9-ball first shot", "push out"];
const DECISIONS = ["none", "keep shooting", "re-rack", "re-rack, opponent shoots", "concede",
  "push out"];

const $ = (id) => document.getElementById(id);

const view = {
  matches: [],
  game: null, // /api/games/ID
  gameId: null,
  k: 0, // current shot, 1-based; 0 when the game has none yet
  t: 0, // s since the strike
  playing: false,
  restLeft: 0, // s of pause left before the next shot while playing
  speed: 1,
  replays: new Map(), // k -> events JSON (with .trace added)
  follow: true, // at the newest shot of a live game: jump to new shots as they come
  drawn: [], // the balls last drawn: [{id, state, x, y}]
  timings: {},
};

async function getJson(url) {
  const res = await fetch(url, { cache: "no-store" });
  const body = await res.json();
  if (!res.ok) throw new Error(`${url}: ${res.status} ${body.error ?? ""}`);
  return body;
}

// --- Data -------------------------------------------------------------------------------------

async function replayOf(k) {
  if (view.replays.has(k)) return view.replays.get(k);
  const r = await getJson(`/api/games/${view.gameId}/shots/${k}/events`);
  r.trace = traceOf(r);
  view.replays.set(k, r);
  return r;
}

// Positions of every ball at TRACE_STEP_S and at every event time, for the trajectory lines.
function traceOf(replay) {
  const times = [];
  for (let t = 0; t < replay.duration; t += TRACE_STEP_S) times.push(t);
  for (const e of replay.events) times.push(e.t);
  times.push(replay.duration);
  times.sort((a, b) => a - b);
  return times.map((t) => ({ t, balls: ballsAt(replay, t) }));
}

function shot(k) {
  return view.game && k >= 1 ? view.game.shots[k - 1] : null;
}

function stateBySeq(seq) {
  return view.game.states.find((s) => s.seq === seq) ?? null;
}

function playerName(agentId) {
  const p = view.game.players.find((q) => q.agent_id === agentId);
  return p ? p.name : `agent ${agentId}`;
}

// The balls at (k, t): the shot's replay, or the game's latest recorded state when it has no
// shot yet.
function currentBalls() {
  const s = shot(view.k);
  const replay = s ? view.replays.get(view.k) : null;
  if (replay) return ballsAt(replay, Math.min(view.t, replay.duration));
  const states = view.game ? view.game.states : [];
  if (!states.length) return [];
  return states[states.length - 1].balls.map((b) => [b[0], b[1], b[2], b[3], 0, 0, 0, 0, 0]);
}

// --- Drawing ----------------------------------------------------------------------------------

const canvas = () => $("table");
const MARGIN_PX = 34; // rail width drawn around the playing surface

function scale() {
  const c = canvas();
  return Math.min((c.width - 2 * MARGIN_PX) / TABLE_WIDTH, (c.height - 2 * MARGIN_PX) / TABLE_LENGTH);
}

// Table metres to canvas pixels, north (y = L) at the top.
function toPx(x, y) {
  const s = scale();
  return [MARGIN_PX + x * s, MARGIN_PX + (TABLE_LENGTH - y) * s];
}

function drawTable(ctx) {
  const s = scale();
  const [x0, y0] = toPx(0, TABLE_LENGTH);
  ctx.fillStyle = "#5a3517";
  ctx.fillRect(x0 - MARGIN_PX, y0 - MARGIN_PX, TABLE_WIDTH * s + 2 * MARGIN_PX,
    TABLE_LENGTH * s + 2 * MARGIN_PX);
  ctx.fillStyle = "#0f6b3a";
  ctx.fillRect(x0, y0, TABLE_WIDTH * s, TABLE_LENGTH * s);
  // Head string and foot spot (spec §1).
  ctx.strokeStyle = "rgba(255,255,255,0.25)";
  ctx.beginPath();
  ctx.moveTo(...toPx(0, 0.75 * TABLE_LENGTH));
  ctx.lineTo(...toPx(TABLE_WIDTH, 0.75 * TABLE_LENGTH));
  ctx.stroke();
  ctx.fillStyle = "rgba(255,255,255,0.4)";
  ctx.beginPath();
  ctx.arc(...toPx(TABLE_WIDTH / 2, TABLE_LENGTH / 4), 2, 0, 2 * Math.PI);
  ctx.fill();
  const called = shot(view.k)?.pocket;
  for (const [name, x, y, w] of pockets()) {
    ctx.fillStyle = name === called ? "#c90" : "#050505";
    ctx.beginPath();
    ctx.arc(...toPx(x, y), (w / 2) * s, 0, 2 * Math.PI);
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

function drawBall(ctx, id, x, y, ring) {
  drawBallPx(ctx, id, ...toPx(x, y), ring);
}

function drawBallPx(ctx, id, px, py, ring) {
  const r = BALL_RADIUS * scale();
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

function drawTraces(ctx, replay) {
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
      if (sample.t > view.t) break;
      const b = sample.balls[i];
      if (!isInPlay(b[1]) && !isPocketed(b[1])) continue;
      if (last && last[2] === b[2] && last[3] === b[3]) continue;
      const [px, py] = toPx(b[2], b[3]);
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

function draw() {
  const c = canvas();
  const ctx = c.getContext("2d");
  ctx.clearRect(0, 0, c.width, c.height);
  drawTable(ctx);
  const s = shot(view.k);
  const replay = s ? view.replays.get(view.k) : null;
  drawTraces(ctx, replay);
  const balls = currentBalls();
  view.drawn = [];
  let tray = 0;
  for (const b of balls) {
    const [id, state, x, y] = b;
    if (isInPlay(state)) {
      drawBall(ctx, id, x, y, s && s.ball === id && view.t === 0);
      view.drawn.push({ id, state, x, y });
    } else if (isPocketed(state)) {
      // Pocketed balls line up in the bottom rail, in table order.
      const r = BALL_RADIUS * scale();
      const [, bottom] = toPx(0, 0);
      drawBallPx(ctx, id, MARGIN_PX + (tray++ + 0.5) * 2.2 * r, bottom + MARGIN_PX / 2, false);
    }
  }
  // The cue's aim at the strike: a line along the executed φ from the cue ball.
  const cue = balls.find((b) => b[0] === 0);
  if (s?.executed && cue && view.t === 0) {
    const phi = (s.executed.phi * Math.PI) / 180;
    ctx.strokeStyle = "rgba(255,255,255,0.5)";
    ctx.setLineDash([4, 4]);
    ctx.beginPath();
    ctx.moveTo(...toPx(cue[2], cue[3]));
    ctx.lineTo(...toPx(cue[2] + 0.5 * Math.cos(phi), cue[3] + 0.5 * Math.sin(phi)));
    ctx.stroke();
    ctx.setLineDash([]);
  }
  c.dataset.gameId = String(view.gameId ?? "");
  c.dataset.shot = String(view.k);
  c.dataset.time = view.t.toFixed(6);
  c.dataset.balls = JSON.stringify(view.drawn);
  drawPanel(replay);
}

// --- The side panel ---------------------------------------------------------------------------

const fmt = (v, d = 3) => (v === null || v === undefined ? "–" : Number(v).toFixed(d));

function drawPanel(replay) {
  const g = view.game;
  if (!g) return;
  $("game-title").textContent =
    `Game ${g.game_id} (match ${g.match_id}, game ${g.game_no + 1}): ` +
    `${g.players[0].name} vs ${g.players[1].name} — ${g.status}` +
    (g.status === "finished" ? `, winner ${g.winner ? playerName(g.winner) : "none"} (${g.end_reason})` : "");
  const s = shot(view.k);
  const pre = s ? stateBySeq(s.seq) : g.states[g.states.length - 1];
  const clocks = $("clocks");
  clocks.replaceChildren();
  if (pre) {
    const other = g.players.find((p) => p.agent_id !== pre.to_move);
    const rows = pre.to_move === null
      ? [["game over", ""]]
      : [[`${playerName(pre.to_move)} (to shoot)`, pre.time_left], [other ? other.name : "", pre.time_left_opp]];
    rows.forEach(([name, left], i) => {
      const div = document.createElement("div");
      div.textContent = left === "" ? name : `${name}: ${g.clock > 0 ? fmt(left) + " s left" : "no limit"}`;
      if (i === 0 && pre.to_move !== null) div.className = "to-move";
      clocks.append(div);
    });
    const tt = document.createElement("div");
    tt.textContent = `turn: ${TURN_TYPES[pre.turn_type] ?? pre.turn_type}` +
      (pre.open_table ? ", open table" : `, shooter has ${pre.solids ? "solids" : "stripes"}`);
    clocks.append(tt);
  }
  $("shot-title").textContent = s ? `Shot ${view.k} of ${g.shots.length}` : "No shot yet";
  const facts = $("shot-facts");
  facts.replaceChildren();
  const params = $("params").querySelector("tbody");
  params.replaceChildren();
  $("events").replaceChildren();
  if (!s) return;
  const next = stateBySeq(s.seq + 1);
  const add = (k, v, cls) => {
    const dt = document.createElement("dt");
    dt.textContent = k;
    const dd = document.createElement("dd");
    dd.textContent = v;
    if (cls) dd.className = cls;
    facts.append(dt, dd);
  };
  add("shooter", playerName(s.agent_id));
  add("called", s.ball === 16 ? "no call (safety)" : `ball ${s.ball} in ${s.pocket}`);
  if (s.decision) add("decision", DECISIONS[s.decision] ?? s.decision);
  add("result", s.result, s.foul ? "foul" : "");
  if (s.foul) add("foul", "yes", "foul");
  if (next && next.to_move !== null && next.to_move !== s.agent_id) {
    add("turn", `passes to ${playerName(next.to_move)}`);
  } else if (next && next.to_move === s.agent_id) {
    add("turn", "shooter continues");
  }
  if (s.summary) {
    add("first hit", s.summary.first_ball_hit === 16 ? "none" : `ball ${s.summary.first_ball_hit}`);
    add("pocketed", s.summary.pocketed.length
      ? s.summary.pocketed.map((p) => `${p.ball} (${POCKET_NAMES[p.pocket] ?? p.pocket})`).join(", ")
      : "none");
  }
  add("think time", `${fmt(s.time_spent)} s`);
  if (replay) add("duration", `${fmt(replay.duration)} s, ${replay.events.length} events`);
  for (const [label, p] of [["intended", s.intended], ["executed", s.executed]]) {
    const tr = document.createElement("tr");
    const cells = [label, ...(p ? [p.a, p.b, p.theta, p.phi, p.v].map((v) => fmt(v)) : ["–", "–", "–", "–", "–"])];
    for (const c of cells) {
      const td = document.createElement(c === label ? "th" : "td");
      td.textContent = c;
      tr.append(td);
    }
    params.append(tr);
  }
  if (replay) {
    const list = $("events");
    for (const e of replay.events) {
      const li = document.createElement("li");
      const what = e.type === "BALL_COLLISION" ? `${e.ball1} hits ${e.ball2}`
        : e.type === "RAIL_COLLISION" ? `${e.ball1} on ${e.rail}`
          : e.type === "POCKETED" ? `${e.ball1} in ${e.pocket}`
            : e.type === "STATE_CHANGE" ? `${e.ball1} → ${stateName(e.balls.find((b) => b[0] === e.ball1)?.[1])}`
              : `${e.type} ${e.ball1}`;
      li.textContent = `${fmt(e.t)} s  ${what}`;
      li.className = e.t <= view.t ? "past" : "future";
      list.append(li);
    }
  }
  $("clock-t").textContent = `t = ${fmt(view.t)} s`;
  $("scrub").value = replay && replay.duration > 0 ? String(Math.round((1000 * view.t) / replay.duration)) : "0";
}

function stateName(st) {
  return ["not in play", "stationary", "spinning", "sliding", "rolling"][st] ?? `pocketed`;
}

// --- Navigation -------------------------------------------------------------------------------

async function goto(k, t = 0) {
  if (!view.game) return;
  const n = view.game.shots.length;
  view.k = Math.max(n ? 1 : 0, Math.min(n, k));
  view.t = Math.max(0, t);
  if (view.k >= 1) {
    const r = await replayOf(view.k);
    view.t = Math.min(view.t, r.duration);
  }
  view.follow = view.k === n;
  history.replaceState(null, "", `#game=${view.gameId}&shot=${view.k}`);
  draw();
}

async function stepEvent(dir) {
  const r = view.replays.get(view.k);
  if (!r) return;
  const times = [...new Set(r.events.map((e) => e.t)), r.duration];
  const t = dir > 0 ? times.find((x) => x > view.t + 1e-9) : [...times].reverse().find((x) => x < view.t - 1e-9);
  if (t === undefined) return dir > 0 ? goto(view.k + 1, 0) : goto(view.k - 1, 1e9);
  view.t = t;
  draw();
}

function setPlaying(on) {
  view.playing = on;
  $("play").textContent = on ? "❚❚ pause" : "▶ play";
}

let lastFrame = null;
function frame(now) {
  view.timings.frames = (view.timings.frames ?? 0) + 1;
  const dt = lastFrame === null ? 0 : (now - lastFrame) / 1000;
  lastFrame = now;
  const r = view.replays.get(view.k);
  if (view.playing && r) {
    if (view.t < r.duration) {
      view.t = Math.min(r.duration, view.t + dt * view.speed);
      view.restLeft = PAUSE_BETWEEN_SHOTS_S;
      draw();
    } else if (view.k < view.game.shots.length) {
      view.restLeft -= dt;
      if (view.restLeft <= 0) goto(view.k + 1, 0);
    } else if (view.game.status === "finished") {
      setPlaying(false);
    }
  }
  requestAnimationFrame(frame);
}

// --- Lists and live updates -------------------------------------------------------------------

function drawMatchList() {
  const nav = $("matches");
  nav.replaceChildren();
  if (!view.matches.length) nav.textContent = "no matches recorded yet";
  for (const m of view.matches) {
    const h = document.createElement("h3");
    h.textContent = `Match ${m.match_id}: ${m.agent1} vs ${m.agent2} (${m.status})`;
    const ul = document.createElement("ul");
    for (const g of m.game_list) {
      const li = document.createElement("li");
      const a = document.createElement("a");
      a.href = `#game=${g.game_id}`;
      a.dataset.gameId = String(g.game_id);
      a.textContent = `game ${g.game_no + 1}: ${g.submissions} shots` +
        (g.status === "finished" ? `, ${g.winner ?? "no winner"}` : " — live");
      if (g.status !== "finished") a.classList.add("live");
      if (g.game_id === view.gameId) a.classList.add("current");
      li.append(a);
      ul.append(li);
    }
    nav.append(h, ul);
  }
}

async function refreshMatches() {
  view.matches = (await getJson("/api/matches")).matches;
  drawMatchList();
}

// The game index.html started fetching, once, if it is this one.
function prefetched(id) {
  const p = window.ghostballPrefetch;
  if (!p || p.id !== id) return null;
  window.ghostballPrefetch = null;
  return p.game.then((g) => g ?? getJson(`/api/games/${id}`));
}

async function loadGame(id, k = 1, t = 0) {
  const t0 = performance.now();
  view.gameId = id;
  view.replays.clear();
  // The match list comes along (it may not know a game that has just started).
  const [game] = await Promise.all([prefetched(id) ?? getJson(`/api/games/${id}`), refreshMatches()]);
  view.game = game;
  view.timings.gameFetchedMs = performance.now() - t0;
  await goto(k, t);
  view.timings.firstFrameMs = performance.now() - t0;
  view.timings.sinceNavigationMs = performance.now();
  drawMatchList();
  $("status").textContent = `game ${id}: ${view.game.shots.length} shots, ${view.game.status}`;
}

async function poll() {
  try {
    await refreshMatches();
    if (view.game && view.game.status !== "finished") {
      const fresh = await getJson(`/api/games/${view.gameId}`);
      const grew = fresh.shots.length > view.game.shots.length;
      view.game = fresh;
      if (grew && view.follow) {
        await goto(fresh.shots.length, 0);
        setPlaying(true);
      } else {
        draw();
      }
      $("status").textContent = `game ${view.gameId}: ${fresh.shots.length} shots, ${fresh.status}`;
    }
  } catch (e) {
    $("status").textContent = `update failed: ${e.message}`;
  }
  setTimeout(poll, POLL_MS);
}

function parseHash() {
  const p = new URLSearchParams(location.hash.slice(1));
  const game = Number.parseInt(p.get("game") ?? "", 10);
  const shotNo = Number.parseInt(p.get("shot") ?? "1", 10);
  return { game: Number.isFinite(game) && game > 0 ? game : null, shot: Number.isFinite(shotNo) ? shotNo : 1 };
}

async function start() {
  $("play").onclick = () => setPlaying(!view.playing);
  $("next-shot").onclick = () => goto(view.k + 1, 0);
  $("prev-shot").onclick = () => goto(view.k - 1, 0);
  $("next-event").onclick = () => stepEvent(1);
  $("prev-event").onclick = () => stepEvent(-1);
  $("speed").onchange = (e) => { view.speed = Number(e.target.value); };
  $("scrub").oninput = (e) => {
    const r = view.replays.get(view.k);
    if (!r) return;
    view.t = (Number(e.target.value) / 1000) * r.duration;
    setPlaying(false);
    draw();
  };
  document.addEventListener("keydown", (e) => {
    if (e.key === " ") { setPlaying(!view.playing); e.preventDefault(); }
    if (e.key === "ArrowRight") goto(view.k + 1, 0);
    if (e.key === "ArrowLeft") goto(view.k - 1, 0);
    if (e.key === ".") stepEvent(1);
    if (e.key === ",") stepEvent(-1);
  });
  window.addEventListener("hashchange", () => {
    const h = parseHash();
    if (h.game && h.game !== view.gameId) loadGame(h.game, h.shot);
  });
  try {
    const h = parseHash();
    if (h.game) {
      await loadGame(h.game, h.shot);
    } else {
      // The newest game: a live one if any.
      await refreshMatches();
      const games = view.matches.flatMap((m) => m.game_list);
      const newest = (games.filter((g) => g.status !== "finished").pop() ?? games.pop())?.game_id;
      if (newest) await loadGame(newest, 1);
      else $("status").textContent = "no games recorded yet";
    }
  } catch (e) {
    $("status").textContent = `error: ${e.message}`;
  }
  requestAnimationFrame(frame);
  setTimeout(poll, POLL_MS);
  window.ghostballViewer.ready = true;
}

// The test hook (see the header).
window.ghostballViewer = {
  ready: false,
  timings: view.timings,
  loadGame: (id, k = 1, t = 0) => loadGame(id, k, t),
  goto: async (k, t = 0) => { setPlaying(false); await goto(k, t); return { k: view.k, t: view.t }; },
  play: () => setPlaying(true),
  pause: () => setPlaying(false),
  drawnBalls: () => view.drawn.map((b) => ({ ...b })),
  positionsAt: async (k, t) => ballsAt(await replayOf(k), t),
  duration: async (k) => (await replayOf(k)).duration,
  shots: () => (view.game ? view.game.shots.length : 0),
  state: () => ({ gameId: view.gameId, k: view.k, t: view.t, playing: view.playing }),
  toPx: (x, y) => toPx(x, y),
};

start();
