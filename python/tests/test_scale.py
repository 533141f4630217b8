"""Issue 18: the eval on Dask workers against the CLI, a tiny Optuna run, the SPRT's statistics.

The Dask tests run a real local cluster of two worker processes; the CLI runs are the ghostball
executable of the same build (GHOSTBALL_CLI_EXE, set by the ctest)."""

import json
import math
import os
import shlex
import subprocess

import pytest

import ghostball
from ghostball import dist, sprt, tune

CLI = os.environ.get("GHOSTBALL_CLI_EXE")
needs_cli = pytest.mark.skipif(CLI is None, reason="GHOSTBALL_CLI_EXE: the ghostball executable")

# jpool made cheap for the tests (a few samples, few variants): the same code, less thinking.
# Its choices depend on the wall clock only when a decision reaches its deadline (the anytime
# search stops there); a generous per-shot budget keeps that from happening on a loaded machine.
FAST_JPOOL = {"samples_total": 24, "max_candidates": 3, "max_variants": 8,
              "samples_first_round": 4, "safety_variants": 2, "sweep_variants": 2,
              "placements": 2, "position_targets": 0, "unlimited_shot_seconds": 60}


def measured_removed(text):
    """An eval JSON without what a run measures rather than computes (cf. tests/eval_test.cpp):
    wall time, decision times, and the clocks (fields 3 and 4) of the lost positions."""
    j = json.loads(text)
    j.pop("seconds", None)
    j.pop("decision_time", None)
    for p in j.get("players", []):
        p.pop("decision_time", None)
    for g in j["per_game"]:
        for side in g["sides"]:
            side.pop("think_s")
            for pos in side["lost_positions"]:
                fields = pos[1].split()
                fields[2] = fields[3] = "T"
                pos[1] = " ".join(fields)
    return j


def cli_json(tmp_path, args):
    out = tmp_path / "cli.json"
    subprocess.run([CLI, *shlex.split(args), "--no-progress", "--json", str(out)], check=True,
                   capture_output=True)
    return out.read_text()


@pytest.fixture(scope="module")
def client():
    with dist.cluster_client("local:2") as c:
        yield c


@needs_cli
def test_dask_eval_equals_the_cli(tmp_path, client):
    assert dist.workers_of(client) == 2
    args = "eval offbreak --player greedy --games 7 --seed 5 --noise 1"
    want = measured_removed(cli_json(tmp_path, args))
    got = dist.run_eval(client, "offbreak", shlex.split(args)[2:], chunks=3, progress=False)
    assert measured_removed(got["json"]) == want
    assert want["games"] == 7 and len(want["per_game"]) == 7

    # match with B's own parameters, read by the driver and shipped to the workers.
    params = tmp_path / "b.json"
    params.write_text(json.dumps(FAST_JPOOL))
    margs = f"eval match --games 4 --paired --seed 3 --params-b {params} greedy jpool"
    want = measured_removed(cli_json(tmp_path, margs))
    got = dist.run_eval(client, "match", shlex.split(margs)[2:], chunks=4, progress=False)
    assert measured_removed(got["json"]) == want


@needs_cli
def test_the_dask_driver_writes_the_cli_result(tmp_path, capsys):
    args = "eval success --player greedy --games 6 --seed 9"
    want = measured_removed(cli_json(tmp_path, args))
    out = tmp_path / "dist.json"
    assert dist.main([*shlex.split(args), "--cluster", "local:2", "--json", str(out),
                      "--no-progress"]) == 0
    assert measured_removed(out.read_text()) == want
    printed = capsys.readouterr().out
    assert "dask: 2 workers" in printed and "games/s" in printed
    with pytest.raises(ValueError, match="--shard"):
        dist.run_eval(None, "offbreak", ["--shard", "0/2"])


@needs_cli
def test_a_tiny_tuning_run_writes_a_loadable_params_file(tmp_path, client):
    space = tmp_path / "space.json"
    space.write_text(json.dumps({"lambda_a": {"low": 4, "high": 40},
                                 "max_candidates": {"low": 2, "high": 4, "type": "int"}}))
    base = tmp_path / "base.json"
    base.write_text(json.dumps(FAST_JPOOL))
    best = tmp_path / "best.json"
    storage = f"sqlite:///{tmp_path / 'tune.db'}"
    argv = ["--space", str(space), "--objective", "offbreak", "--noise", "1", "--trials", "2",
            "--games", "2", "--steps", "2", "--cluster", "local:2", "--storage", storage,
            "--base", str(base), "--out", str(best), "--plots", str(tmp_path / "plots"),
            "--no-progress"]
    assert tune.main(argv) == 0
    params = json.loads(best.read_text())
    defaults = json.loads(ghostball._ghostball.default_params_json())
    assert set(params) == set(defaults)  # a full params file
    assert params["samples_total"] == FAST_JPOOL["samples_total"]  # the base under the tuned
    assert 4 <= params["lambda_a"] <= 40 and params["max_candidates"] in (2, 3, 4)
    # It loads where params files load: the CLI plays with it.
    subprocess.run([CLI, "eval", "offbreak", "--player", "jpool", "--params", str(best),
                    "--games", "1", "--no-progress"], check=True, capture_output=True)
    for png in ("history.png", "importances.png", "slice.png"):
        assert (tmp_path / "plots" / png).read_bytes()[:4] == b"\x89PNG"

    # The storage resumes: asking for 3 trials adds one to the two stored.
    study = tune.tune(client, tune.load_space(str(space)), "offbreak", noise=1.0, trials=3,
                      games=2, steps=2, storage=storage, base={**defaults, **FAST_JPOOL},
                      progress=False)
    assert len(study.trials) == 3
    # Trial 0 was the base's own values, on the same games as the others.
    assert study.trials[0].params["max_candidates"] == FAST_JPOOL["max_candidates"]


def test_trial_objectives_from_the_games():
    side = {"shots": 4, "kept": 3}
    games = [{"game": 0, "winner": 0, "off_break_win": True, "sides": [side, side]},
             {"game": 1, "winner": 0, "off_break_win": False, "sides": [side, side]},
             {"game": 2, "winner": -1, "off_break_win": False, "sides": [side, side]}]
    assert tune.objective_of("offbreak", games) == pytest.approx(1 / 3)
    assert tune.objective_of("success", games) == pytest.approx(0.75)
    # A breaks games 0 and 2, B game 1 (B won it): A scores 1 + 0 + 1/2.
    assert tune.objective_of("match", games) == pytest.approx(0.5)


def constrained_mle_llr(counts, elo0, elo1):
    """The GSPRT LLR computed independently of ghostball.sprt: the two constrained maximum-
    likelihood pentanomial distributions by scipy's SLSQP on the simplex, directly."""
    import numpy as np
    from scipy.optimize import minimize

    a = np.array([0, 0.25, 0.5, 0.75, 1.0])
    n = np.array([c if c > 0 else 1e-3 for c in counts], dtype=float)

    def mle(s):
        res = minimize(lambda q: -np.dot(n, np.log(q)), np.full(5, 0.2), method="SLSQP",
                       bounds=[(1e-12, 1)] * 5,
                       constraints=[{"type": "eq", "fun": lambda q: q.sum() - 1},
                                    {"type": "eq", "fun": lambda q: np.dot(q, a) - s}],
                       options={"ftol": 1e-15, "maxiter": 1000})
        assert res.success, res.message
        return res.x

    s0 = 1 / (1 + 10 ** (-elo0 / 400))
    s1 = 1 / (1 + 10 ** (-elo1 / 400))
    return float(np.dot(n, np.log(mle(s1)) - np.log(mle(s0))))


@pytest.mark.parametrize("counts,elo0,elo1", [
    ([10, 40, 90, 45, 15], 0, 5),
    ([3, 17, 50, 22, 8], 0, 10),
    ([0, 12, 30, 20, 6], -5, 5),   # an empty outcome: regularised as fishtest does
    ([25, 30, 20, 15, 10], 0, 5),  # A worse: negative LLR
])
def test_sprt_llr_against_a_direct_constrained_maximum_likelihood(counts, elo0, elo1):
    assert sprt.llr(counts, elo0, elo1) == pytest.approx(
        constrained_mle_llr(counts, elo0, elo1), rel=1e-5, abs=1e-6)


def test_sprt_statistics():
    lower, upper = sprt.bounds(0.05, 0.05)
    assert lower == pytest.approx(-2.944438979) and upper == pytest.approx(2.944438979)
    assert sprt.llr([10, 20, 30, 20, 10], 3, 3) == pytest.approx(0.0, abs=1e-9)
    # A symmetric pentanomial: Elo 0, its interval symmetric about 0.
    elo, (lo, hi) = sprt.elo_estimate([10, 20, 30, 20, 10])
    assert elo == pytest.approx(0.0, abs=1e-9) and lo == pytest.approx(-hi)
    # Every pair scoring 1.5 of 2: a score of 0.75, 190.8 Elo.
    assert sprt.elo_estimate([0, 0, 0, 9, 0])[0] == pytest.approx(400 * math.log10(3))
    # Pairs from games: A breaks the even games (side 0), B the odd ones.
    per_game = [{"game": 0, "winner": 0}, {"game": 1, "winner": 1},   # A wins both: 2
                {"game": 2, "winner": 1}, {"game": 3, "winner": 1},   # 0 + 1: 1
                {"game": 4, "winner": -1}, {"game": 5, "winner": 0}]  # 1/2 + 0: 1/2
    assert sprt.pairs_of_match({"per_game": per_game}) == [0, 1, 1, 0, 1]


def test_an_sprt_run_stops_at_its_cap(client, tmp_path):
    a = tmp_path / "a.json"
    a.write_text("{}")
    record = sprt.run_sprt(client, str(a), str(a), 0, 5, 0.05, 0.05, noise=1.0, seed=2,
                           pairs_per_task=2, max_pairs=4, player="greedy", progress=False)
    assert record["verdict"] == "inconclusive (game cap)"
    assert record["pairs"] == 4 and record["games"] == 8 and sum(record["pentanomial"]) == 4
    assert record["llr"] == pytest.approx(sprt.llr(record["pentanomial"], 0, 5))
    sprt.plot_llr(record, tmp_path / "llr.png")
    assert (tmp_path / "llr.png").read_bytes()[:4] == b"\x89PNG"
