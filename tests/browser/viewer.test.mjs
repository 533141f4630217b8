// The replay viewer in a real headless Chromium (Debian's /usr/bin/chromium, driven by
// playwright-core): a real ghostball-server on a real SQLite file with a recorded 151-shot game,
// the real page. Checks that the balls drawn at a shot match the server's records, that the
// page's JS motion matches the C++ physics at sample times, that a game in progress updates
// live, and measures how long a 100+ shot game takes to load. Saves screenshots.
//
//   node viewer.test.mjs --server ghostball-server --cli ghostball --agent ghostball-agent
//                        [--out DIR] [--chromium /usr/bin/chromium]
// Exit 0: pass, 1: fail, 77: skipped (Chromium or playwright-core missing; see scripts/setup.sh).
import { spawn, spawnSync } from "node:child_process";
import { existsSync, mkdtempSync, readFileSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { setTimeout as sleep } from "node:timers/promises";

const args = Object.fromEntries(
  process.argv.slice(2).reduce((acc, a, i, all) => {
    if (a.startsWith("--")) acc.push([a.slice(2), all[i + 1]]);
    return acc;
  }, []),
);
const chromiumPath = args.chromium ?? "/usr/bin/chromium";
const outDir = args.out ?? ".";
for (const key of ["server", "cli", "agent"]) {
  if (!args[key]) {
    console.error(`viewer.test: --${key} is required`);
    process.exit(1);
  }
}

// CI sets GHOSTBALL_REQUIRE_BROWSER=1: there a missing browser is a failure, not a skip.
const skipCode = process.env.GHOSTBALL_REQUIRE_BROWSER === "1" ? 1 : 77;
let chromium;
try {
  ({ chromium } = await import("playwright-core"));
} catch {
  console.error("viewer.test: SKIP: playwright-core is not installed (npm ci in tests/browser; scripts/setup.sh does it)");
  process.exit(skipCode);
}
if (!existsSync(chromiumPath)) {
  console.error(`viewer.test: SKIP: no Chromium at ${chromiumPath} (apt-get install chromium; scripts/setup.sh does it)`);
  process.exit(skipCode);
}

// Tolerances. Positions from the records and from the re-simulation are the same doubles; the
// JS motion is a separate implementation of the same closed forms, so it differs by rounding
// only (about 1e-15 m); 1e-9 m is a millionth of a millimetre and still catches any wrong term.
const SAME_DOUBLE_M = 0; // records vs the server's re-simulation: bit-identical
const MOTION_TOL_M = 1e-9;
const LOAD_BUDGET_MS = 1000;

let failures = 0;
function check(ok, what) {
  console.log(`${ok ? "ok  " : "FAIL"} ${what}`);
  if (!ok) failures += 1;
}

const work = mkdtempSync(join(tmpdir(), "ghostball-viewer-"));
const db = join(work, "games.db");
const children = [];

function run(cmd, argv, env = process.env) {
  const r = spawnSync(cmd, argv, { encoding: "utf8", timeout: 120_000, env });
  if (r.status !== 0) throw new Error(`${cmd} ${argv.join(" ")} failed: ${r.stderr}${r.stdout}`);
  return r.stdout;
}

function startProcess(cmd, argv) {
  const child = spawn(cmd, argv, { stdio: ["ignore", "pipe", "pipe"] });
  child.stderr.on("data", () => {});
  child.stdout.on("data", () => {});
  children.push(child);
  return child;
}

async function waitFor(what, fn, timeoutMs = 15_000) {
  const t0 = Date.now();
  for (;;) {
    const v = await fn();
    if (v) return v;
    if (Date.now() - t0 > timeoutMs) throw new Error(`timed out waiting for ${what}`);
    await sleep(50);
  }
}

let base;
async function api(path) {
  const res = await fetch(base + path);
  return { status: res.status, body: await res.json() };
}

function maxDiff(a, b) {
  let worst = 0;
  for (let i = 0; i < a.length; ++i) worst = Math.max(worst, Math.abs(a[i] - b[i]));
  return worst;
}

// Drawn balls vs a recorded state: the same ids in play, at the same positions.
function compareWithState(drawn, state, tol, skipIds = new Set()) {
  const inPlay = state.balls.filter((b) => b[1] >= 1 && b[1] <= 4 && !skipIds.has(b[0]));
  const shown = drawn.filter((b) => !skipIds.has(b.id));
  const ids = (l) => l.map((b) => b.id ?? b[0]).sort((x, y) => x - y).join(",");
  if (ids(inPlay) !== ids(shown)) return { ok: false, why: `ids ${ids(shown)} vs recorded ${ids(inPlay)}` };
  let worst = 0;
  for (const b of inPlay) {
    const d = shown.find((x) => x.id === b[0]);
    worst = Math.max(worst, Math.abs(d.x - b[2]), Math.abs(d.y - b[3]));
  }
  return { ok: worst <= tol, why: `max |Δ| = ${worst.toExponential(2)} m over ${inPlay.length} balls`, worst };
}

let browser;
try {
  // A recorded game: random vs random, seed 3, is a 146-shot game (deterministic: the seed pins
  // the match secret, so racks and noise are the same every run).
  run(args.cli, ["match", "--games", "1", "--p1", "random", "--p2", "random", "--seed", "3",
    "--db", db, "--server-bin", args.server, "--agent-bin", args.agent]);
  // And a 9-ball game on the same file (the page draws the lowest ball, the fouls in a row).
  run(args.cli, ["match", "--games", "1", "--game", "nine", "--p1", "random", "--p2", "random",
    "--seed", "5", "--db", db, "--server-bin", args.server, "--agent-bin", args.agent]);

  const portFile = join(work, "http.port");
  const protoPortFile = join(work, "proto.port");
  startProcess(args.server, ["serve", "--db", db, "--port", "0", "--port-file", protoPortFile,
    "--http-port", "0", "--http-port-file", portFile, "--fast-kdf", "--log-level", "warn"]);
  const port = await waitFor("the server's HTTP port", () =>
    existsSync(portFile) ? readFileSync(portFile, "utf8").trim() : null);
  base = `http://127.0.0.1:${port}`;

  const { body: list } = await api("/api/matches");
  const games = list.matches.filter((m) => m.game === "eight").flatMap((m) => m.game_list);
  const big = games.reduce((a, g) => (g.submissions > (a?.submissions ?? -1) ? g : a), null);
  check(big && big.submissions >= 100, `a recorded game with ≥ 100 shots (game ${big?.game_id}: ${big?.submissions})`);
  const { body: game } = await api(`/api/games/${big.game_id}`);

  // The API's error answers.
  check((await api("/api/games/abc")).status === 400, "GET /api/games/abc → 400");
  check((await api("/api/games/999999")).status === 404, "GET /api/games/999999 → 404");
  check((await api(`/api/games/${big.game_id}/shots/0/events`)).status === 400, "shot 0 → 400");
  check((await api(`/api/games/${big.game_id}/shots/100000/events`)).status === 404, "shot 100000 → 404");
  check((await api("/no/such/page")).status === 404, "unknown path → 404 JSON");
  const posted = await fetch(`${base}/api/matches`, { method: "POST", body: "x" });
  check(posted.status === 405 && "error" in (await posted.json()), "POST /api/matches → 405 JSON");
  const big_body = await fetch(`${base}/api/matches`, { method: "POST", body: "x".repeat(2 << 20) })
    .then((r) => r.status, (e) => `error ${e.message}`);
  check(big_body === 413, `a 2 MiB request body → 413 (${big_body})`);

  browser = await chromium.launch({
    executablePath: chromiumPath,
    headless: true,
    // CI runs as root, where Chromium's sandbox cannot start.
    args: process.getuid && process.getuid() === 0 ? ["--no-sandbox"] : [],
  });
  const page = await browser.newPage({ viewport: { width: 1280, height: 940 } });
  const pageErrors = [];
  page.on("pageerror", (e) => pageErrors.push(e.message));

  // Load time of the 100+ shot game's replay: navigation start to its first frame drawn (the
  // page, its scripts, the match list, the game's JSON, shot 1's events and trajectories),
  // measured in the browser (performance.now() counts from navigation start). The first
  // navigation of a fresh browser also pays for starting its renderer process; it is reported,
  // and the budget applies to a navigation in a running browser (a new document, nothing cached:
  // the server sends no-cache and the page fetches with no-store).
  const loadOnce = async (query) => {
    const t0 = Date.now();
    await page.goto(`${base}/?${query}#game=${big.game_id}&shot=1`);
    await page.waitForFunction(() => window.ghostballViewer?.ready === true, null, { timeout: 10_000 });
    const timings = await page.evaluate(() => ({ ...window.ghostballViewer.timings }));
    return { wallMs: Date.now() - t0, ...timings };
  };
  const cold = await loadOnce("cold");
  const warm = await loadOnce("warm");
  for (const [label, t] of [["fresh browser", cold], ["running browser", warm]]) {
    console.log(`load (${label}): ${game.shots.length}-shot game, first frame ${t.sinceNavigationMs.toFixed(1)} ms ` +
      `after navigation start (game JSON fetched in ${t.gameFetchedMs.toFixed(1)} ms, first shot drawn ` +
      `${t.firstFrameMs.toFixed(1)} ms after the request began; ${t.wallMs} ms wall in the test)`);
  }
  const loadMs = warm.sinceNavigationMs;
  check(loadMs < LOAD_BUDGET_MS, `replay of a ${game.shots.length}-shot game loads in < ${LOAD_BUDGET_MS} ms (${loadMs.toFixed(1)} ms)`);
  check((await page.evaluate(() => window.ghostballViewer.shots())) === game.shots.length, "the page knows every shot");

  // Step to shot K (a simulated shot in the middle of the game) and compare with the records.
  const simulated = game.shots.filter((s) => s.executed);
  // A simulated shot in the middle of the game lasting over 1.5 s (the play check needs one).
  const mid = simulated.slice(Math.floor(simulated.length / 2));
  const K = (mid.find((s) => s.summary.duration > 1.5) ?? mid[0]).k;
  const shotK = game.shots[K - 1];
  const pre = game.states.find((s) => s.seq === shotK.seq);
  const post = game.states.find((s) => s.seq === shotK.seq + 1);
  await page.evaluate((k) => window.ghostballViewer.goto(k, 0), K);
  const drawn0 = await page.evaluate(() => window.ghostballViewer.drawnBalls());
  // Ball in hand / behind the line: the cue ball is where the shooter placed it.
  const placed = pre.turn_type === 1 || pre.turn_type === 2;
  const c0 = compareWithState(drawn0, pre, SAME_DOUBLE_M, placed ? new Set([0]) : new Set());
  check(c0.ok, `shot ${K} at t = 0: the drawn balls are the recorded pre-shot state (${c0.why})`);
  if (placed) {
    const cue = drawn0.find((b) => b.id === 0);
    check(cue && cue.x === shotK.cue_x && cue.y === shotK.cue_y, `shot ${K}: cue ball at the recorded placement`);
  }
  const canvasData = await page.evaluate(() => {
    const c = document.getElementById("table");
    return { shot: c.dataset.shot, balls: JSON.parse(c.dataset.balls) };
  });
  check(canvasData.shot === String(K) && canvasData.balls.length === drawn0.length, "the canvas's data attributes carry the drawn balls");

  const duration = await page.evaluate((k) => window.ghostballViewer.duration(k), K);
  await page.evaluate(([k, t]) => window.ghostballViewer.goto(k, t), [K, duration]);
  const drawnEnd = await page.evaluate(() => window.ghostballViewer.drawnBalls());
  // The records' next state may differ only by a ball the rules spotted again.
  const respotted = new Set(post.balls.filter((b) => b[1] >= 1 && b[1] <= 4 && !drawnEnd.some((d) => d.id === b[0])).map((b) => b[0]));
  const cEnd = compareWithState(drawnEnd, post, MOTION_TOL_M, respotted);
  check(cEnd.ok, `shot ${K} at its end (t = ${duration.toFixed(3)} s, animated by motion.js): the drawn balls are the recorded next state (${cEnd.why}${respotted.size ? `, re-spotted ${[...respotted]}` : ""})`);

  // Pixels: the canvas shows each ball's colour at its centre (the cue ball is near white).
  const pixel = await page.evaluate(() => {
    const c = document.getElementById("table");
    const cue = window.ghostballViewer.drawnBalls().find((b) => b.id === 0);
    if (!cue) return null;
    const [px, py] = window.ghostballViewer.toPx(cue.x, cue.y);
    const d = c.getContext("2d").getImageData(Math.round(px - 3), Math.round(py), 1, 1).data;
    return [d[0], d[1], d[2]];
  });
  check(pixel === null || (pixel[0] > 200 && pixel[1] > 200 && pixel[2] > 200), `the cue ball's pixels are white (${pixel})`);

  // The page's motion (motion.js) against the C++ physics at sample times, on every 10th shot.
  let worstMotion = 0;
  let samples = 0;
  for (const s of simulated.filter((x, i) => i % 10 === 0 || x === shotK)) {
    const d = await page.evaluate((k) => window.ghostballViewer.duration(k), s.k);
    for (const f of [0, 0.013, 0.05, 0.11, 0.23, 0.37, 0.5, 0.71, 0.9, 0.999, 1.2]) {
      const t = f * d;
      const js = await page.evaluate(([k, tt]) => window.ghostballViewer.positionsAt(k, tt), [s.k, t]);
      const { body: cpp } = await api(`/api/games/${big.game_id}/shots/${s.k}/positions?t=${t}`);
      for (let i = 0; i < cpp.balls.length; ++i) {
        if (js[i][0] !== cpp.balls[i][0] || js[i][1] !== cpp.balls[i][1]) {
          worstMotion = Infinity;
          console.log(`  shot ${s.k} t=${t}: ball ${cpp.balls[i][0]} state ${js[i][1]} vs C++ ${cpp.balls[i][1]}`);
        }
        worstMotion = Math.max(worstMotion, maxDiff(js[i].slice(2, 4), cpp.balls[i].slice(2, 4)));
      }
      samples += 1;
    }
  }
  check(worstMotion <= MOTION_TOL_M, `motion.js = C++ physics at ${samples} sample times (max |Δposition| ${worstMotion.toExponential(2)} m, states equal)`);

  // A screenshot mid-shot: the busiest shot (most events), a third of the way through, with
  // the trajectories so far.
  const busiest = simulated.reduce((a, x) => (x.summary.events > a.summary.events ? x : a));
  const busyDuration = await page.evaluate((k) => window.ghostballViewer.duration(k), busiest.k);
  await page.evaluate(([k, t]) => window.ghostballViewer.goto(k, t), [busiest.k, busyDuration / 3]);
  const shotPath = join(outDir, "viewer-mid-shot.png");
  await page.screenshot({ path: shotPath });
  check(existsSync(shotPath), `screenshot of shot ${busiest.k} at t = ${(busyDuration / 3).toFixed(2)} s saved: ${shotPath}`);

  // Play: the animation runs on its own clock (shot K lasts over a second).
  await page.evaluate((k) => window.ghostballViewer.goto(k, 0), K);
  await page.evaluate(() => window.ghostballViewer.play());
  const f0 = await page.evaluate(() => window.ghostballViewer.timings.frames);
  await sleep(1000);
  const playing = await page.evaluate(() => window.ghostballViewer.state());
  const f1 = await page.evaluate(() => window.ghostballViewer.timings.frames);
  check(playing.playing && playing.k === K && playing.t > 0.5 && playing.t < 1.5,
    `play advances shot ${K} in real time (t = ${playing.t.toFixed(3)} s after 1 s, ${f1 - f0} frames)`);
  await page.evaluate(() => window.ghostballViewer.pause());

  // 9-ball: the match list and the title name the game; at every shot the canvas rings the
  // lowest object ball of the state the shot was played on (computed here from the records),
  // and the panel shows the fouls in a row the records hold for that state.
  const nineMatch = list.matches.find((m) => m.game === "nine");
  check(nineMatch && nineMatch.game_list.length === 1 && nineMatch.game_list[0].status === "finished",
    `/api/matches lists the 9-ball match with its game finished (${JSON.stringify(nineMatch?.game_list)})`);
  const { body: nine } = await api(`/api/games/${nineMatch.game_list[0].game_id}`);
  check(nine.game === "nine" && nine.states.every((s) => Number.isInteger(s.fouls) && Number.isInteger(s.fouls_opp)),
    "/api/games/ID of the 9-ball game: game nine, every state with its fouls in a row");
  await page.evaluate((id) => window.ghostballViewer.loadGame(id, 1), nine.game_id);
  let lowestOk = 0;
  let foulsOk = 0;
  const nineShots = nine.shots.filter((s, i) => i < 40);
  for (const s of nineShots) {
    const pre = nine.states.find((q) => q.seq === s.seq);
    const objects = pre.balls.filter((b) => b[0] > 0 && b[1] >= 1 && b[1] <= 4).map((b) => b[0]);
    const want = objects.length ? String(Math.min(...objects)) : "";
    await page.evaluate((k) => window.ghostballViewer.goto(k, 0), s.k);
    const shown = await page.evaluate(() => ({
      lowest: document.getElementById("table").dataset.lowest,
      turn: document.getElementById("nine-ball-turn")?.textContent ?? "",
    }));
    if (shown.lowest === want) lowestOk += 1;
    else console.log(`  9-ball shot ${s.k}: ringed ${shown.lowest}, lowest on the table ${want}`);
    if (shown.turn.includes(`lowest ball ${want}`) && shown.turn.includes(`fouls in a row: ${pre.fouls} (to shoot) / ${pre.fouls_opp}`)) foulsOk += 1;
    else console.log(`  9-ball shot ${s.k}: panel "${shown.turn}", records fouls ${pre.fouls}/${pre.fouls_opp}`);
  }
  check(nineShots.length > 0 && lowestOk === nineShots.length,
    `9-ball: the canvas rings the lowest ball at ${lowestOk} of ${nineShots.length} shots`);
  check(nineShots.length > 0 && foulsOk === nineShots.length,
    `9-ball: the panel shows the lowest ball and the recorded fouls in a row at ${foulsOk} of ${nineShots.length} shots`);
  const title = await page.evaluate(() => document.getElementById("game-title").textContent);
  check(title.includes("9-ball"), `9-ball: the game title names the game (${title})`);
  const ninePath = join(outDir, "viewer-nine-ball.png");
  await page.screenshot({ path: ninePath });

  // A game in progress: schedule a match on the running server's file, let agent 1 play until
  // it is agent 2's turn, open the viewer on it, then start agent 2: the page follows.
  const protoPort = readFileSync(protoPortFile, "utf8").trim();
  // New agents get their password at creation (from the environment, never argv).
  run(args.server, ["create-match", "--db", db, "--games", "1", "--seed", "7", "live-a", "live-b",
    "--credential", "live-a=LIVE_PW", "--credential", "live-b=LIVE_PW"],
    { ...process.env, LIVE_PW: "pw" });
  const agent = (name) => startProcess(args.agent, ["--port", protoPort, "--name", name,
    "--password", "pw", "--player", "random", "--seed", "3", "--quit-after", "1", "--log-level", "warn"]);
  agent("live-a");
  const liveId = await waitFor("the live game with agent 2 to move", async () => {
    const { body } = await api("/api/matches");
    const m = body.matches.find((x) => x.agent1 === "live-a");
    const g = m?.game_list[0];
    if (!g) return null;
    const { body: lg } = await api(`/api/games/${g.game_id}`);
    const last = lg.states[lg.states.length - 1];
    const b = lg.players.find((p) => p.name === "live-b");
    return lg.shots.length > 0 && last.to_move === b.agent_id ? g.game_id : null;
  });
  await page.evaluate((id) => window.ghostballViewer.loadGame(id, 1000000), liveId);
  const before = await page.evaluate(() => window.ghostballViewer.shots());
  const liveLink = await page.evaluate((id) => document.querySelector(`nav a[data-game-id="${id}"]`)?.className ?? "", liveId);
  check(liveLink.includes("live"), `the match list marks game ${liveId} live`);
  agent("live-b");
  const after = await waitFor("the page to show new shots", async () => {
    const n = await page.evaluate(() => window.ghostballViewer.shots());
    return n > before ? n : null;
  }, 10_000);
  check(after > before, `a game in progress updates live (${before} → ${after} shots without reloading)`);

  check(pageErrors.length === 0, `no page errors (${pageErrors.join("; ")})`);
} catch (e) {
  console.log(`FAIL ${e.stack ?? e}`);
  failures += 1;
} finally {
  if (browser) await browser.close();
  for (const c of children) c.kill("SIGTERM");
  await sleep(200);
  rmSync(work, { recursive: true, force: true });
}
console.log(failures ? `viewer.test: ${failures} failure(s)` : "viewer.test: all passed");
process.exit(failures ? 1 : 0);
