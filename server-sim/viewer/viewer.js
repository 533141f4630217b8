// The replay viewer: lists the server's matches and games, replays a game shot by shot on a
// canvas (the server re-simulates each shot; motion.js moves the balls between its events), and
// follows games in progress by polling. URL: /#game=ID&shot=K.
//
// window.ghostballViewer is the hook the browser test drives: goto(k, t), drawnBalls(),
// positionsAt(k, t), and the load timings.
import { ballsAt } from "./motion.js";
import { drawMatchList, drawPanel, lowestOf } from "./panel.js";
import { drawScene, toPx } from "./table_canvas.js";

const POLL_MS = 1000; // how often a game in progress (and the match list) is fetched again
const PAUSE_BETWEEN_SHOTS_S = 0.8; // wall-clock seconds of rest after a shot while playing
const TRACE_STEP_S = 1 / 100; // sampling of the drawn trajectories (s of shot time)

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

// 9-ball: the lowest object ball on the table the shot is played on (spec §10.5), or null.
function lowestBall() {
  if (!view.game || view.game.game !== "nine") return null;
  const s = shot(view.k);
  const states = view.game.states;
  return lowestOf(s ? states.find((q) => q.seq === s.seq) : states[states.length - 1]);
}

function draw() {
  const c = canvas();
  const s = shot(view.k);
  const replay = s ? view.replays.get(view.k) : null;
  const lowest = lowestBall();
  view.drawn = drawScene(c, { balls: currentBalls(), replay, t: view.t, shot: s, lowest });
  c.dataset.lowest = lowest === null ? "" : String(lowest);
  c.dataset.gameId = String(view.gameId ?? "");
  c.dataset.shot = String(view.k);
  c.dataset.time = view.t.toFixed(6);
  c.dataset.balls = JSON.stringify(view.drawn);
  drawPanel(view.game, view.k, view.t, replay);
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

async function refreshMatches() {
  view.matches = (await getJson("/api/matches")).matches;
  drawMatchList(view.matches, view.gameId);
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
  drawMatchList(view.matches, view.gameId);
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
  toPx: (x, y) => toPx(canvas(), x, y),
};

start();
