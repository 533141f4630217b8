"""simulate() against FastFiz's own outcomes: a sample of physics.json, every category."""

import ghostball
import pytest


def shot_of(case):
    s = case["shot"]
    return (s["a"], s["b"], s["theta"], s["phi"], s["v"])


def test_fixture_sample_is_bit_identical(physics_cases):
    sample = physics_cases[::6]  # 300 cases, every category
    assert {c["category"] for c in sample} == {c["category"] for c in physics_cases}
    finals = 0
    for case in sample:
        table = ghostball.TableState.from_string(case["input"]["table_state"])
        if case["outcome"] == "ok":
            result = ghostball.simulate(table, shot_of(case))
            # FastFiz's final string, byte for byte: the same doubles.
            assert result.table.to_string() == case["output"]["table_state"], case["id"]
            assert [e.type for e in result.events] == [e["type"] for e in case["events"]], case["id"]
            finals += 1
        elif case["exception"]["kind"] == "BadShotException" and \
                case["exception"]["type"] == "INVALID_CUE_PARAMS":
            with pytest.raises(ghostball.BadShot) as raised:
                ghostball.simulate(table, shot_of(case))
            assert raised.value.bits == case["precondition"]["bits"], case["id"]
            assert raised.value.flags == case["precondition"]["flags"], case["id"]
        else:
            with pytest.raises(ghostball.SimulationError):
                ghostball.simulate(table, shot_of(case))
    assert finals > 200


def test_table_string_round_trips_byte_for_byte(physics_cases):
    for case in physics_cases[::10]:
        text = case["input"]["table_state"]
        assert ghostball.TableState.from_string(text).to_string() == text


def test_balls_array_matches_the_fixture(physics_cases):
    case = next(c for c in physics_cases if c["category"] == "break")
    balls = ghostball.TableState.from_string(case["input"]["table_state"]).balls
    assert balls.dtype.names == ("id", "state", "x", "y")
    assert [int(b) for b in balls["id"]] == [b["id"] for b in case["input"]["balls"]]
    assert [float(x) for x in balls["x"]] == [b["x"] for b in case["input"]["balls"]]
    assert [int(s) for s in balls["state"]] == [b["state_int"] for b in case["input"]["balls"]]


def test_events_carry_their_balls_and_places(physics_cases):
    case = next(c for c in physics_cases if c["category"] == "break" and c["outcome"] == "ok")
    result = ghostball.simulate(ghostball.TableState.from_string(case["input"]["table_state"]),
                                shot_of(case))
    assert len(result.events) == len(case["events"])
    for mine, theirs in zip(result.events, case["events"]):
        assert mine.time == theirs["t"]
        assert mine.type == theirs["type"]
        assert mine.ball1 == theirs["b1"]
        assert mine.ball2 == theirs["b2"]
        assert mine.ball1_state == theirs["d1"][0]
        if mine.type == "BALL_COLLISION":
            assert mine.ball2_state == theirs["d2"][0]
        assert mine.rail == theirs.get("rail")
        assert mine.pocket == theirs.get("pocket")
    assert result.duration == result.events[-1].time


def test_bad_input_raises_python_errors():
    table = ghostball.TableState.rack(seed=1)
    with pytest.raises(ValueError, match="not a FastFiz TableState"):
        ghostball.TableState.from_string("16 0.028575 1 0 nope")
    with pytest.raises(ValueError):
        ghostball.TableState.from_string("")
    with pytest.raises(TypeError, match="five numbers"):
        ghostball.simulate(table, (1, 2, 3))
    with pytest.raises(TypeError):
        ghostball.simulate(table, "0 0 10 270 5")
    with pytest.raises(ValueError, match="finite"):
        ghostball.simulate(table, (0, 0, 10, 270, float("nan")))
    with pytest.raises(ghostball.BadShot) as raised:
        ghostball.simulate(table, (0, 0, 10, 270, -1.0))
    assert "BAD_V_VAL" in raised.value.flags
    with pytest.raises(ValueError, match="game"):
        ghostball.TableState.rack(seed=1, game="ten")
    assert isinstance(ghostball.BadShot("x", 1), ValueError)


def test_racks_and_pickling():
    import pickle

    eight = ghostball.TableState.rack(seed=3)
    nine = ghostball.TableState.rack(seed=3, game="nine")
    assert len(eight) == 16 and len(nine) == 10
    # Spec §9: the 9-ball vector order.
    assert [int(i) for i in nine.balls["id"]] == [0, 1, 2, 3, 4, 9, 5, 6, 7, 8]
    assert ghostball.TableState.rack(seed=3) == eight
    assert ghostball.TableState.rack(seed=4) != eight
    assert pickle.loads(pickle.dumps(eight)) == eight
    svg = eight._repr_svg_()
    assert svg.startswith("<svg") and svg.count('class="ball"') == 16
