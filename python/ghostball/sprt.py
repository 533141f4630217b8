"""A sequential probability ratio test of two parameter files, as fishtest runs it (issue 18).

    python3 -m ghostball.sprt --a new.json --b agent/planner/default_params.json \\
        --elo0 0 --elo1 5 --alpha 0.05 --beta 0.05 --noise 1 --cluster local:2

A plays B (both jpool) in pairs of games: game 2k and 2k+1 of a task share one seed (the same rack
and noise stream), A breaking the first and B the second (`eval match --paired`), so a pair's
score cancels most of the luck of the rack. The pairs are counted by A's score in the pair, 0, ½,
1, 1½ or 2 points (a draw is half a point): the pentanomial distribution.

The test is fishtest's current one: the generalized SPRT on the pentanomial distribution
(M. Van den Bergh, "Generalized SPRT", fishtest's LLRcalc.py). H0: A's Elo over B is elo0, H1: it
is elo1 (logistic Elo: score = 1 / (1 + 10^(-Elo/400))). For each hypothesis the pentanomial
distribution of the largest likelihood with that expected score is found (a one-dimensional root
in its Lagrange multiplier), and LLR = sum over outcomes of count * log(p1 / p0). The test stops
when LLR >= log((1 - beta) / alpha) (H1 accepted: A is better by about elo1) or LLR <=
log(beta / (1 - alpha)) (H0 accepted), or at --max-pairs (inconclusive). As fishtest does, an
empty outcome is counted as 1e-3 of a pair so the maximum-likelihood estimate stays inside the
simplex.

The tasks are processed in their order whatever order they finish in, so a run is reproducible
from its seed.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time

# A pair's score for A (points out of 2, halved): the pentanomial outcomes.
PAIR_SCORES = (0.0, 0.25, 0.5, 0.75, 1.0)


def logistic_score(elo):
    """The expected score of an Elo difference (logistic model)."""
    return 1.0 / (1.0 + 10.0 ** (-elo / 400.0))


def score_elo(score):
    """The Elo difference of an expected score; +-inf at 1 and 0."""
    if score <= 0.0:
        return -math.inf
    if score >= 1.0:
        return math.inf
    return 0.0 - 400.0 * math.log10(1.0 / score - 1.0)  # 0.0 -: no "-0.0" at an even score


def regularized(counts, epsilon=1e-3):
    """fishtest's regularisation: an empty outcome counts as `epsilon` of a pair."""
    return [c if c > 0 else epsilon for c in counts]


def mle_with_expected(probabilities, scores, s):
    """The distribution over `scores` of the largest likelihood for observed `probabilities`
    whose expected score is s: q_i = p_i / (1 + lam (a_i - s)) with lam the root of
    sum p_i (a_i - s) / (1 + lam (a_i - s)) = 0 (decreasing in lam on the interval where every
    q_i > 0), found by bisection."""
    d = [a - s for a in scores]
    if not (min(d) < 0.0 < max(d)):
        raise ValueError(f"expected score {s} outside the outcomes' range")
    lo, hi = -1.0 / max(d), -1.0 / min(d)

    def f(lam):
        return sum(p * x / (1.0 + lam * x) for p, x in zip(probabilities, d))

    # Shrink the open interval slightly: f is +inf at lo and -inf at hi.
    width = hi - lo
    lo, hi = lo + 1e-12 * width, hi - 1e-12 * width
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if f(mid) > 0.0:
            lo = mid
        else:
            hi = mid
    lam = 0.5 * (lo + hi)
    q = [p / (1.0 + lam * x) for p, x in zip(probabilities, d)]
    total = sum(q)
    return [x / total for x in q]


def llr(pentanomial, elo0, elo1):
    """The GSPRT log-likelihood ratio of H1 (elo1) over H0 (elo0) for pentanomial counts
    [pairs scoring 0, 1/2, 1, 3/2, 2 points for A]."""
    counts = regularized(pentanomial)
    n = sum(counts)
    p = [c / n for c in counts]
    q0 = mle_with_expected(p, PAIR_SCORES, logistic_score(elo0))
    q1 = mle_with_expected(p, PAIR_SCORES, logistic_score(elo1))
    return sum(c * math.log(b / a) for c, a, b in zip(counts, q0, q1))


def bounds(alpha, beta):
    """(lower, upper): accept H0 at or below lower, H1 at or above upper (Wald's)."""
    return math.log(beta / (1.0 - alpha)), math.log((1.0 - beta) / alpha)


def elo_estimate(pentanomial, z=1.959963984540054):
    """A's Elo over B from the pairs, with its 95% interval: the mean pair score and its
    standard error from the pairs' variance (fishtest's pentanomial estimate), mapped through
    the logistic model."""
    n = sum(pentanomial)
    if n == 0:
        return 0.0, (-math.inf, math.inf)
    mean = sum(c * a for c, a in zip(pentanomial, PAIR_SCORES)) / n
    var = sum(c * (a - mean) ** 2 for c, a in zip(pentanomial, PAIR_SCORES)) / n
    half = z * math.sqrt(var / n)
    return score_elo(mean), (score_elo(mean - half), score_elo(mean + half))


def pairs_of_match(match_json):
    """The pentanomial counts of an `eval match --paired` JSON (a whole run or a merge): A's
    points in games 2k and 2k+1 (side 0 of a game is its breaker; A breaks the even games)."""
    games = {g["game"]: g for g in match_json["per_game"]}
    counts = [0] * 5
    for k in range(len(games) // 2):
        points = 0.0
        for i in (2 * k, 2 * k + 1):
            winner = games[i]["winner"]
            a_side = 0 if i % 2 == 0 else 1
            points += 0.5 if winner < 0 else (1.0 if winner == a_side else 0.0)
        counts[int(round(points * 2))] += 1
    return counts


def _task_args(params_a, params_b, pairs, seed, noise, game, player, extra):
    return ["--paired", "--games", str(2 * pairs), "--seed", str(seed), "--noise", str(noise),
            "--game", game, "--params", params_a, "--params-b", params_b, *extra, player, player]


def run_sprt(client, params_a, params_b, elo0, elo1, alpha, beta, noise, game="eight",
             seed=1, pairs_per_task=2, max_pairs=1000, player="jpool", extra=(), progress=True,
             on_update=None, override=None, max_seconds=None):
    """Plays paired tasks on the cluster until the test decides or max_pairs; the record
    {'verdict', 'llr', 'bounds', 'pentanomial', 'pairs', 'games', 'elo', 'elo_ci95', 'path'}.
    Task t plays `pairs_per_task` pairs on seed (seed, t); as many tasks as the cluster has
    workers (twice over) are in flight, processed in task order."""
    from distributed import as_completed

    from ghostball.dist import play_shard, read_files, workers_of

    started = time.monotonic()
    files = read_files(["--params", params_a, "--params-b", params_b])
    if override:
        # Both players get the same overrides (e.g. untimed decisions on a loaded machine).
        files = {name: json.dumps({**json.loads(text), **override}) for name, text in files.items()}
    lower, upper = bounds(alpha, beta)
    counts = [0] * 5
    path = [(0, 0.0)]
    in_flight = 2 * workers_of(client)
    max_tasks = max(1, math.ceil(max_pairs / pairs_per_task))
    submitted = {}
    done = {}
    next_task = 0
    processed = 0
    verdict = None

    def submit(t):
        # Each task's seed: the run's seed mixed with the task number, so tasks are unrelated.
        task_seed = (seed * 1_000_003 + t) % (2 ** 63)
        args = ["eval", "match", *_task_args(params_a, params_b, pairs_per_task, task_seed,
                                             noise, game, player, extra),
                "--jobs", "1", "--no-progress"]
        future = client.submit(play_shard, args, files, pure=False)
        submitted[future.key] = t
        return future

    futures = as_completed()
    while next_task < min(in_flight, max_tasks):
        futures.add(submit(next_task))
        next_task += 1
    for future in futures:
        t = submitted.pop(future.key)
        done[t] = json.loads(future.result())
        while processed in done and verdict is None:
            counts = [c + d for c, d in zip(counts, pairs_of_match(done.pop(processed)))]
            processed += 1
            value = llr(counts, elo0, elo1)
            path.append((sum(counts), value))
            if on_update:
                on_update(counts, value)
            if progress:
                elo, ci = elo_estimate(counts)
                print(f"sprt: {sum(counts)} pairs {counts} LLR {value:.3f} "
                      f"[{lower:.2f}, {upper:.2f}] Elo {elo:+.1f} [{ci[0]:+.1f}, {ci[1]:+.1f}]",
                      file=sys.stderr)
            if value >= upper:
                verdict = "H1 accepted"
            elif value <= lower:
                verdict = "H0 accepted"
            elif processed >= max_tasks:
                verdict = "inconclusive (game cap)"
            elif max_seconds is not None and time.monotonic() - started >= max_seconds:
                verdict = "inconclusive (time cap)"
        if verdict is not None:
            for f in list(futures.futures):
                f.cancel()
            break
        if next_task < max_tasks:
            futures.add(submit(next_task))
            next_task += 1
    elo, ci = elo_estimate(counts)
    return {"verdict": verdict, "llr": path[-1][1], "bounds": [lower, upper],
            "elo0": elo0, "elo1": elo1, "alpha": alpha, "beta": beta,
            "pentanomial": counts, "pairs": sum(counts), "games": 2 * sum(counts),
            "elo": elo, "elo_ci95": list(ci), "path": path,
            "a": params_a, "b": params_b, "noise": noise, "game": game, "seed": seed,
            "override": override or {}}


def plot_llr(record, png):
    """The LLR against the pairs played, with the two bounds."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    xs = [p for p, _ in record["path"]]
    ys = [v for _, v in record["path"]]
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(xs, ys, marker=".", label="LLR")
    lower, upper = record["bounds"]
    ax.axhline(upper, color="green", linestyle="--", label=f"accept H1 ({upper:.2f})")
    ax.axhline(lower, color="red", linestyle="--", label=f"accept H0 ({lower:.2f})")
    ax.set_xlabel("game pairs")
    ax.set_ylabel("log-likelihood ratio")
    ax.set_title(f"SPRT elo0={record['elo0']} elo1={record['elo1']}: {record['verdict']}")
    ax.legend(loc="best")
    fig.tight_layout()
    fig.savefig(png, dpi=100)
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m ghostball.sprt", description=__doc__.split(
        "\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--a", required=True, help="the candidate's params JSON")
    parser.add_argument("--b", required=True, help="the base's params JSON")
    parser.add_argument("--elo0", type=float, default=0.0)
    parser.add_argument("--elo1", type=float, default=5.0)
    parser.add_argument("--alpha", type=float, default=0.05)
    parser.add_argument("--beta", type=float, default=0.05)
    parser.add_argument("--noise", type=float, default=1.0, help="noise as a multiple of E_FastFiz")
    parser.add_argument("--game", default="eight", choices=["eight", "nine"])
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--pairs-per-task", type=int, default=2)
    parser.add_argument("--max-pairs", type=int, default=1000, help="the game cap, in pairs")
    parser.add_argument("--override", default=None,
                        help="JSON of parameters both players play with, e.g. "
                             "'{\"unlimited_shot_seconds\": 60}' (decisions untimed)")
    parser.add_argument("--max-minutes", type=float, default=None, help="a wall-time cap")
    parser.add_argument("--cluster", default="local")
    parser.add_argument("--json", default=None, help="write the record here")
    parser.add_argument("--plot", default="sprt_llr.png", help="the LLR path as PNG")
    parser.add_argument("--no-progress", action="store_true")
    o = parser.parse_args(argv)
    from ghostball.dist import cluster_client

    with cluster_client(o.cluster) as client:
        record = run_sprt(client, o.a, o.b, o.elo0, o.elo1, o.alpha, o.beta, o.noise, o.game,
                          o.seed, o.pairs_per_task, o.max_pairs, progress=not o.no_progress,
                          override=json.loads(o.override) if o.override else None,
                          max_seconds=60 * o.max_minutes if o.max_minutes else None)
    lo, hi = record["elo_ci95"]
    print(f"SPRT({o.elo0}, {o.elo1}) alpha {o.alpha} beta {o.beta}: {record['verdict']}")
    print(f"LLR {record['llr']:.3f} (bounds {record['bounds'][0]:.3f}, {record['bounds'][1]:.3f})")
    print(f"Elo {record['elo']:+.1f} [{lo:+.1f}, {hi:+.1f}] 95%")
    print(f"games {record['games']} ({record['pairs']} pairs; pentanomial {record['pentanomial']})")
    if o.json:
        with open(o.json, "w", encoding="utf-8") as f:
            json.dump(record, f, indent=2)
            f.write("\n")
    if o.plot:
        plot_llr(record, o.plot)
    return 0


if __name__ == "__main__":
    sys.exit(main())
