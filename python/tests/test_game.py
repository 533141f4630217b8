"""GameState and execute_shot against FastFiz's rules fixtures, and 9-ball from Python."""

import pickle

import ghostball
import pytest


def shot_of(case):
    s = case["shot"]
    p = s["params"]
    return ghostball.Shot(a=p["a"], b=p["b"], theta=p["theta"], phi=p["phi"], v=p["v"],
                          cue_x=s["cue_x"], cue_y=s["cue_y"], ball=s["ball"],
                          pocket=s["pocket"], decision=s["decision"],
                          time_spent=s["timeSpent"])


def test_rules_fixtures_from_python(rules_cases):
    checked = 0
    for case in rules_cases:
        if case["exception"] is not None or case["randomized_after"]:
            continue
        if case["result"]["name"] == "SR_SHOT_IMPOSSIBLE":
            continue  # FastFiz leaves a half-simulated table; the server rolls it back
        before = ghostball.GameState.from_string(case["state_before"])
        assert before.to_string() == case["state_before"], case["id"]
        report = ghostball.execute_shot(before, shot_of(case))
        assert report.result == case["result"]["name"], case["id"]
        assert report.state.to_string() == case["state_after"], case["id"]
        assert before.to_string() == case["state_before"]  # not modified
        checked += 1
    assert checked > 300


def test_a_rules_error_is_reported_not_raised(rules_cases):
    case = next(c for c in rules_cases if c["exception"] is not None
                and "No case" in c["exception"]["message"])
    report = ghostball.execute_shot(ghostball.GameState.from_string(case["state_before"]),
                                    shot_of(case))
    assert report.result == "rules_error"


def test_nine_ball_from_python():
    rack = ghostball.GameState.rack("nine", seed=3)
    assert rack.game == "nine" and rack.turn_type_name == "TT_BREAK"
    assert rack.lowest_ball == 1 and rack.shot_required and rack.position_required
    text = rack.to_string()
    assert text.startswith("2 4 ") and text.endswith(" 0 0")
    assert ghostball.GameState.from_string(text).to_string() == text
    # A break away from the rack hits nothing: a foul, ball in hand, the breaker's count 1 (N3).
    miss = ghostball.Shot(theta=10, phi=0, v=0.3, cue_x=0.3, cue_y=1.9)
    report = ghostball.execute_shot(rack, miss)
    assert report.result == "SR_OK_LOST_TURN" and report.foul and report.switched_sides
    assert report.state.turn_type_name == "TT_BALL_IN_HAND"
    assert (report.state.fouls, report.state.fouls_opp) == (0, 1)
    assert report.shooter_fouls == 1
    # B, A, B, A foul from ball in hand in turn: A's third foul in a row loses (N12, N13).
    state = report.state
    for _ in range(4):
        state = ghostball.execute_shot(state, miss).state
    assert state.terminal and state.turn_type_name == "TT_WIN"  # the third foul in a row lost


def test_noise_only_where_a_shot_is_required():
    rack = ghostball.GameState.rack("eight", seed=1)
    brk = ghostball.Shot(theta=5, phi=270, v=7, cue_x=0.558, cue_y=1.9)
    a = ghostball.execute_shot(rack, brk, noise=1.0, seed=5)
    b = ghostball.execute_shot(rack, brk, noise=1.0, seed=5)
    c = ghostball.execute_shot(rack, brk, noise=1.0, seed=6)
    assert a.executed == b.executed and a.state == b.state
    assert a.executed != c.executed
    assert ghostball.execute_shot(rack, brk).executed == (0.0, 0.0, 5.0, 270.0, 7.0)


def test_game_state_pickles_losslessly_and_bad_input_raises():
    state = ghostball.GameState.rack("nine", seed=2)
    assert pickle.loads(pickle.dumps(state)) == state
    with pytest.raises(ValueError, match="not a FastFiz GameState"):
        ghostball.GameState.from_string("3 4 0 0 1 0")
    with pytest.raises(ValueError, match="game"):
        ghostball.GameState.rack("snooker")
    with pytest.raises(ValueError, match="finite"):
        ghostball.Shot(phi=float("nan"))
    # An out-of-range call is the referee's to judge, as FastFiz does (the rules fixtures'
    # call_values cases above), so a Shot holds it.
    assert ghostball.Shot(ball=40, pocket=-1).ball == 40
    with pytest.raises(ValueError, match="ruleset"):
        ghostball.execute_shot(state, ghostball.Shot(), ruleset="wpa")
