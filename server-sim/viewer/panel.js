// The viewer's side panel (game, clocks, the shot's call, parameters, result, events) and the
// match list.
const $ = (id) => document.getElementById(id);
const POCKET_NAMES = ["SW", "W", "NW", "NE", "E", "SE"];
const TURN_TYPES = ["normal", "ball in hand", "behind the line", "reserved", "break", "win",
  "foul on break", "8 pocketed on break", "9-ball first shot", "push out"];
const DECISIONS = ["none", "keep shooting", "re-rack", "re-rack, opponent shoots", "concede",
  "push out"];

const fmt = (v, d = 3) => (v === null || v === undefined ? "–" : Number(v).toFixed(d));

// The game, the clocks, shot k's facts, parameters and events (those up to t marked past).
export function drawPanel(g, k, t, replay) {
  if (!g) return;
  const shot = (n) => (n >= 1 ? g.shots[n - 1] : null);
  const stateBySeq = (seq) => g.states.find((s) => s.seq === seq) ?? null;
  const playerName = (agentId) => g.players.find((q) => q.agent_id === agentId)?.name ?? `agent ${agentId}`;
  $("game-title").textContent =
    `Game ${g.game_id} (match ${g.match_id}, game ${g.game_no + 1}): ` +
    `${g.players[0].name} vs ${g.players[1].name} — ${g.status}` +
    (g.status === "finished" ? `, winner ${g.winner ? playerName(g.winner) : "none"} (${g.end_reason})` : "");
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
    tt.textContent = `turn: ${TURN_TYPES[pre.turn_type] ?? pre.turn_type}` +
      (pre.open_table ? ", open table" : `, shooter has ${pre.solids ? "solids" : "stripes"}`);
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
      if (g.game_id === currentId) a.classList.add("current");
      li.append(a);
      ul.append(li);
    }
    nav.append(h, ul);
  }
}

