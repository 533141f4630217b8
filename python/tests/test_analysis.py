"""trajectory() and pixel_rating(), and the plotting example that draws them."""

import pathlib
import subprocess
import sys

import ghostball
import numpy as np
import pytest

EXAMPLES = pathlib.Path(__file__).resolve().parents[1] / "examples"


def test_trajectory_starts_and_ends_where_simulate_says():
    table = ghostball.TableState.rack(seed=2)
    shot = (0, 0, 10, 270, 5)
    times, positions, states = ghostball.trajectory(table, shot, step=0.02)
    final = ghostball.simulate(table, shot)
    assert times[0] == 0 and times[-1] == final.duration and np.all(np.diff(times) > 0)
    assert positions.shape == (len(times), 16, 2) and states.shape == (len(times), 16)
    assert positions[0].tolist() == [[float(b["x"]), float(b["y"])] for b in table.balls]
    assert positions[-1].tolist() == [[float(b["x"]), float(b["y"])] for b in final.table.balls]
    assert states[-1].tolist() == [int(b["state"]) for b in final.table.balls]
    # Every event time is sampled.
    assert set(e.time for e in final.events) <= set(times.tolist())
    with pytest.raises(ghostball.BadShot):
        ghostball.trajectory(table, (100, 0, 10, 270, 5))


def test_pixel_rating_is_nan_under_balls_and_rates_open_cloth():
    table = ghostball.TableState.from_string(
        "2 0.028575 1 0 0.5 1.5 0.028575 1 1 0.3 0.3 ")  # the cue ball, the 1 near the SW pocket
    state = ghostball.GameState.from_string("1 0 0 0 1 " + table.to_string() + " 1 1")
    margins, (x0, x1, y0, y1) = ghostball.pixel_rating(state, cell=0.02)
    assert margins.shape == (round((y1 - y0) / 0.02), round((x1 - x0) / 0.02))
    j, i = int((0.3 - y0) / 0.02), int((0.3 - x0) / 0.02)
    assert np.isnan(margins[j, i])  # a cue ball there would overlap the 1
    jj, ii = int((0.7 - y0) / 0.02), int((0.7 - x0) / 0.02)
    assert margins[jj, ii] > 0  # straight behind the 1 towards the SW pocket: a pot
    with pytest.raises(ValueError, match="cell"):
        ghostball.pixel_rating(state, cell=1.0)


def test_the_plotting_example_writes_a_png(tmp_path):
    pytest.importorskip("matplotlib")
    out = tmp_path / "shot.png"
    r = subprocess.run([sys.executable, str(EXAMPLES / "plot_shot.py"), "--out", str(out)],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and out.stat().st_size > 10_000
