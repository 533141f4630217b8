"""The built-in players from Python: plan() (jpool), greedy, random, and a whole game driven
through execute_shot."""

import pathlib

import ghostball
import pytest

POSITIONS = pathlib.Path(__file__).resolve().parents[2] / "tests" / "data" / "runout_positions.txt"


def first_position():
    for line in POSITIONS.read_text().splitlines():
        if line and not line.startswith("#"):
            return ghostball.GameState.from_string(line)
    raise AssertionError("no position in " + str(POSITIONS))


def test_plan_breaks_and_pots():
    rack = ghostball.GameState.rack("eight", seed=3)
    shot, estimates = ghostball.plan(rack, noise=1.0)
    assert estimates["kind"] == "break"
    assert shot.cue_y >= 1.677  # behind the head string (spec §10)
    state = first_position()
    shot, estimates = ghostball.plan(state, noise=1.0, time_budget=60, seed=5)
    assert estimates["kind"] in ("pot", "safety")
    assert estimates["candidates"] > 0 and estimates["samples"] > 0
    assert 0.0 <= estimates["success"] <= 1.0
    # Ended on its sample budget, not the clock: the same seed gives the same shot.
    assert not estimates["deadline_hit"]
    again, _ = ghostball.plan(state, noise=1.0, time_budget=60, seed=5)
    assert (again.a, again.b, again.theta, again.phi, again.v, again.ball, again.pocket) == \
        (shot.a, shot.b, shot.theta, shot.phi, shot.v, shot.ball, shot.pocket)
    # The candidates with their estimates: the chosen shot among them, best value first.
    rated = estimates["rated"]
    assert len(rated) == estimates["variants"] and len(rated) > 1
    assert [r["value"] for r in rated] == sorted((r["value"] for r in rated), reverse=True)
    assert any(r["shot"].phi == shot.phi and r["shot"].v == shot.v for r in rated)
    assert all(0.0 <= r["success"] <= 1.0 and r["samples"] >= 0 for r in rated)
    if estimates["kind"] == "pot":
        # Without noise the planned pot drops its called ball.
        report = ghostball.execute_shot(state, shot)
        assert shot.ball in report.pocketed


def test_greedy_against_random_to_the_end():
    state = ghostball.GameState.rack("eight", seed=11)
    players = [ghostball.player("greedy", seed=1), ghostball.player("random", seed=2)]
    for turn in range(400):
        if state.terminal:
            break
        shooter = 0 if state.cur_player_started else 1
        shot = players[shooter].decide(state, noise=1.0)
        report = ghostball.execute_shot(state, shot, noise=1.0, seed=turn)
        assert report.result != "SR_BAD_PARAMS", (turn, state.to_string())
        state = report.state
    assert state.terminal


def test_players_refuse_bad_input():
    rack = ghostball.GameState.rack("eight", seed=1)
    with pytest.raises(ValueError, match="player"):
        ghostball.player("nobody")
    with pytest.raises(ValueError, match="only jpool"):
        ghostball.player("greedy", params={"unlimited_shot_seconds": 1})
    with pytest.raises(ValueError, match="unknown key"):
        ghostball.plan(rack, params={"no_such_parameter": 1})
    with pytest.raises(ValueError, match="time_budget"):
        ghostball.plan(rack, time_budget=0)
    won = ghostball.GameState.from_string(rack.to_string().replace("1 4 ", "1 5 ", 1))
    with pytest.raises(ValueError, match="terminal"):
        ghostball.greedy(won)
