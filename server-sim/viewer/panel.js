// The viewer's side panel (game, clocks, the shot's call, parameters, result, events) and the
// match list.
import { isInPlay } from "./motion.js";

const $ = (id) => document.getElementById(id);
const POCKET_NAMES = ["SW", "W", "NW", "NE", "E", "SE"];
const TURN_TYPES = ["normal", "ball in hand", "behind the line", "reserved", "break", "win",
  "foul on break", "8 pocketed on break", "9-ball first shot", "push out"];
const DECISIONS = ["none", "keep shooting", "re-rack", "re-rack, opponent shoots", "concede",
  "push out"];

const GAME_NAMES = { eight: "8-ball", nine: "9-ball" };

// 9-ball: the lowest object ball of a recorded state (the one to hit first, spec §10.5).
export const lowestOf = (state) => {
  const ids = (state?.balls ?? []).filter((b) => b[0] > 0 && isInPlay(b[1])).map((b) => b[0]);
  return ids.length ? Math.min(...ids) : null;
};

// How a finished game ended, in words. A 9-ball game lost on a foul ended on the third foul in a
// row (the referee's only losing foul, spec §10.5).
function endText(g) {
  const last = g.shots[g.shots.length - 1];
  if (g.game === "nine" && last && last.foul && g.winner !== null && g.winner !== last.agent_id) {
    return "three fouls in a row";
  }
  return g.end_reason;
}

const fmt = (v, d = 3) => (v === null || v === undefined ? "–" : Number(v).toFixed(d));

// The game, the clocks, shot k's facts, parameters and events (those up to t marked past).
export function drawPanel(g, k, t, replay) {
  if (!g) return;
  const shot = (n) => (n >= 1 ? g.shots[n - 1] : null);
  const stateBySeq = (seq) => g.states.find((s) => s.seq === seq) ?? null;
  const playerName = (agentId) => g.players.find((q) => q.agent_id === agentId)?.name ?? `agent ${agentId}`;
  $("game-title").textContent =
    `Game ${g.game_id} (match ${g.match_id}, game ${g.game_no + 1}, ${GAME_NAMES[g.game] ?? g.game}): ` +
    `${g.players[0].name} vs ${g.players[1].name} — ${g.status}` +
    (g.status === "finished" ? `, winner ${g.winner ? playerName(g.winner) : "none"} (${endText(g)})` : "");
  const s = shot(k);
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
    const turn = `turn: ${TURN_TYPES[pre.turn_type] ?? pre.turn_type}`;
    if (g.game === "nine") {
      const lowest = lowestOf(pre);
      tt.textContent = `${turn}, lowest ball ${lowest ?? "none"}, ` +
        `fouls in a row: ${pre.fouls} (to shoot) / ${pre.fouls_opp}`;
      tt.id = "nine-ball-turn";
    } else {
      tt.textContent = turn +
        (pre.open_table ? ", open table" : `, shooter has ${pre.solids ? "solids" : "stripes"}`);
    }
    clocks.append(tt);
  }
  $("shot-title").textContent = s ? `Shot ${k} of ${g.shots.length}` : "No shot yet";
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
  if (g.game === "nine") add("called", "no call in 9-ball");
  else add("called", s.ball === 16 ? "no call (safety)" : `ball ${s.ball} in ${s.pocket}`);
  if (s.decision) add("decision", DECISIONS[s.decision] ?? s.decision);
  const played = stateBySeq(s.seq);
  // 9-ball's push-out (spec §10.5): a shot on the first shot after the break with the push-out
  // decision waives the contact rules; the answer to it is a decision turn.
  if (g.game === "nine" && played && played.turn_type === 8 && s.decision === 5) add("push-out", "yes");
  if (g.game === "nine" && played && played.turn_type === 9) {
    add("push-out answer", s.decision === 5 ? "hands the table back" : "plays on");
  }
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
      li.className = e.t <= t ? "past" : "future";
      list.append(li);
    }
  }
  $("clock-t").textContent = `t = ${fmt(t)} s`;
  $("scrub").value = replay && replay.duration > 0 ? String(Math.round((1000 * t) / replay.duration)) : "0";
}

function stateName(st) {
  return ["not in play", "stationary", "spinning", "sliding", "rolling"][st] ?? `pocketed`;
}


// The matches and their games as links (#game=ID); live games marked, the current one too.
export function drawMatchList(matches, currentId) {
  const nav = $("matches");
  nav.replaceChildren();
  if (!matches.length) nav.textContent = "no matches recorded yet";
  for (const m of matches) {
    const h = document.createElement("h3");
    h.textContent = `Match ${m.match_id}: ${m.agent1} vs ${m.agent2} (${GAME_NAMES[m.game] ?? m.game}, ${m.status})`;
    const ul = document.createElement("ul");
    for (const g of m.game_list) {
      const li = document.createElement("li");
      const a = document.createElement("a");
      a.href = `#game=${g.game_id}`;
      a.dataset.gameId = String(g.game_id);
      a.textContent = `game ${g.game_no + 1}: ${g.submissions} shots` +
        (g.status === "finished" ? `, ${g.winner ?? "no winner"}` : " — live");
      if (g.status !== "finished") a.classList.add("live");
      if (g.game_id === currentId) a.classList.add("current");
      li.append(a);
      ul.append(li);
    }
    nav.append(h, ul);
  }
}

