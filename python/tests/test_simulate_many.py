"""simulate_many: equal to simulate shot by shot, and to itself at every thread count."""

import ghostball
import numpy as np
import pytest


def random_shots(n, seed):
    rng = np.random.default_rng(seed)
    return np.column_stack([
        rng.uniform(-5, 5, n), rng.uniform(-5, 5, n), rng.uniform(5, 25, n),
        rng.uniform(0, 360, n), rng.uniform(0.5, 6, n)])


def test_equals_simulate_shot_by_shot():
    table = ghostball.TableState.rack(seed=2)
    shots = random_shots(200, 1)
    shots[7] = (100, 0, 10, 270, 5)  # fails the preconditions: BAD_A_VAL
    many = ghostball.simulate_many(table, shots, threads=2)
    assert many.positions.shape == (200, 16, 2)
    for i, shot in enumerate(shots):
        try:
            one = ghostball.simulate(table, tuple(shot))
        except ghostball.BadShot as e:
            assert ghostball.OUTCOMES[many.outcomes[i]] == "bad_shot"
            assert many.precondition_bits[i] == e.bits
            continue
        assert ghostball.OUTCOMES[many.outcomes[i]] == "ok"
        assert many.table(i) == one.table
        assert many.tables[i].to_string() == one.table.to_string()
        assert many.positions[i].tolist() == [[float(b["x"]), float(b["y"])] for b in one.table.balls]
        assert many.states[i].tolist() == [int(b["state"]) for b in one.table.balls]
    assert many.outcomes[7] == 1 and many.precondition_bits[7] == 1
    # Without noise the shots simulated are the shots given.
    assert (many.executed == shots).all()


@pytest.mark.parametrize("threads", [1, 3, 0])
def test_results_do_not_depend_on_threads(threads):
    table = ghostball.TableState.rack(seed=5)
    shots = random_shots(300, 2)
    reference = ghostball.simulate_many(table, shots, noise=1.0, seed=9, threads=2)
    other = ghostball.simulate_many(table, shots, noise=1.0, seed=9, threads=threads)
    assert (other.positions == reference.positions).all()
    assert (other.states == reference.states).all()
    assert (other.executed == reference.executed).all()


def test_noise_is_seeded_per_shot():
    table = ghostball.TableState.rack(seed=5)
    shots = np.tile([0.0, 0.0, 10.0, 270.0, 5.0], (50, 1))
    a = ghostball.simulate_many(table, shots, noise=ghostball.Noise.fastfiz(1.0), seed=1)
    b = ghostball.simulate_many(table, shots, noise=1.0, seed=1)
    c = ghostball.simulate_many(table, shots, noise=1.0, seed=2)
    assert (a.executed == b.executed).all()
    assert not (a.executed == c.executed).all()
    # Each row drew its own noise: the same shot, fifty different executions.
    assert len({tuple(row) for row in a.executed}) == 50
    # The first shot's noise is Noise.apply with the documented per-shot seed? Only its spread
    # is checked here: phi's sigma is 0.125 degrees.
    assert abs(float(np.std(a.executed[:, 3])) - 0.125) < 0.06
    none = ghostball.simulate_many(table, shots, noise=None)
    assert (none.executed == shots).all()


def test_bad_input_raises():
    table = ghostball.TableState.rack(seed=1)
    with pytest.raises(ValueError, match=r"\(N, 5\)"):
        ghostball.simulate_many(table, np.zeros((3, 4)))
    with pytest.raises(ValueError):
        ghostball.simulate_many(table, np.zeros(5))
    with pytest.raises(ValueError, match="threads"):
        ghostball.simulate_many(table, np.zeros((1, 5)), threads=-1)
    with pytest.raises(TypeError, match="noise"):
        ghostball.simulate_many(table, np.zeros((1, 5)), noise="loud")
    with pytest.raises(ValueError, match="factor"):
        ghostball.simulate_many(table, np.zeros((1, 5)), noise=-1.0)
    with pytest.raises(ValueError, match="row 1 is not finite"):
        ghostball.simulate_many(table, np.array([[0, 0, 10, 270, 5], [0, 0, 10, np.inf, 5]]))
    empty = ghostball.simulate_many(table, np.zeros((0, 5)))
    assert empty.positions.shape == (0, 16, 2)


def test_one_table_per_shot(physics_cases):
    cases = [c for c in physics_cases[::30] if c["outcome"] == "ok"]
    tables = [ghostball.TableState.from_string(c["input"]["table_state"]) for c in cases]
    shots = np.array([[c["shot"][k] for k in ("a", "b", "theta", "phi", "v")] for c in cases])
    many = ghostball.simulate_many(tables, shots, threads=2)
    widest = max(len(t) for t in tables)
    assert many.positions.shape == (len(cases), widest, 2)
    for i, case in enumerate(cases):
        assert many.table(i).to_string() == case["output"]["table_state"], case["id"]
        n = len(tables[i])
        assert np.isnan(many.positions[i, n:]).all() and (many.states[i, n:] == 0).all()
    with pytest.raises(ValueError, match="one per shot"):
        ghostball.simulate_many(tables[:2], shots)
    with pytest.raises(TypeError, match="TableState"):
        ghostball.simulate_many([tables[0], "x"], shots[:2])


def test_mix_seed_is_splitmix64_chained():
    mask = (1 << 64) - 1

    def splitmix64(x):  # SplitMix64's finaliser, written out independently
        x = (x + 0x9E3779B97F4A7C15) & mask
        x = ((x ^ (x >> 30)) * 0xBF58476D1CE4E5B9) & mask
        x = ((x ^ (x >> 27)) * 0x94D049BB133111EB) & mask
        return x ^ (x >> 31)

    assert ghostball.mix_seed(7, []) == splitmix64(7)
    assert ghostball.mix_seed(7, [1, 2]) == splitmix64(splitmix64(splitmix64(7) ^ 1) ^ 2)
