"""A Python agent (python/examples/tournament_agent.py over ghostball.client) plays a whole match
against a ghostball-agent process on a real ghostball-server over loopback."""

import json
import os
import pathlib
import subprocess
import sys
import time

import pytest

from ghostball.client import ProtocolError, play

HERE = pathlib.Path(__file__).resolve()
sys.path.insert(0, str(HERE.parents[1] / "examples"))
from tournament_agent import GhostBallAgent  # noqa: E402

SERVER = os.environ.get("GHOSTBALL_SERVER_EXE")
AGENT = os.environ.get("GHOSTBALL_AGENT_EXE")
pytestmark = pytest.mark.skipif(not SERVER or not AGENT,
                                reason="GHOSTBALL_SERVER_EXE / GHOSTBALL_AGENT_EXE not set")


@pytest.fixture()
def server(tmp_path):
    db = tmp_path / "games.db"
    port_file = tmp_path / "port"
    proc = subprocess.Popen([SERVER, "serve", "--db", str(db), "--port", "0", "--port-file",
                             str(port_file), "--fast-kdf", "--log-level", "warn"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 20
    while not (port_file.exists() and port_file.read_text().strip()):
        assert proc.poll() is None and time.monotonic() < deadline, "the server did not start"
        time.sleep(0.05)
    yield db, int(port_file.read_text())
    proc.terminate()
    proc.wait(timeout=20)


def admin(*args, env=None):
    r = subprocess.run([SERVER, *args], capture_output=True, text=True, timeout=60,
                       env={**os.environ, **(env or {})})
    assert r.returncode == 0, r.stderr
    return r.stdout


def test_a_python_agent_plays_a_whole_match(server):
    db, port = server
    admin("create-match", "--db", str(db), "--games", "2", "--clock", "120", "--seed", "3",
          "pyagent", "bot", "--credential", "pyagent=PW", "--credential", "bot=PW",
          env={"PW": "pw"})
    bot = subprocess.Popen([AGENT, "--port", str(port), "--name", "bot", "--password", "pw",
                            "--player", "random", "--seed", "2", "--quit-after", "2",
                            "--log-level", "warn"], stdout=subprocess.DEVNULL,
                           stderr=subprocess.DEVNULL)
    try:
        tally = play(GhostBallAgent(), "127.0.0.1", port, "pyagent", "pw", games=2, give_up_s=30)
    finally:
        bot.wait(timeout=120)
    assert tally["games"] == 2 and tally["submissions"] > 0
    results = admin("results", "--db", str(db))
    assert "match 1: pyagent vs bot, 2/2 games, finished" in results, results
    wins = 0
    for game in (1, 2):
        exported = json.loads(admin("export-game", "--db", str(db), str(game)))
        assert exported["status"] == "finished"
        me = next(p["agent_id"] for p in (exported["player1"], exported["player2"])
                  if p["name"] == "pyagent")
        mine = [s for s in exported["shots"] if s["agent_id"] == me]
        assert mine and all(s["result"] != "bad_params" for s in mine)
        wins += exported["winner"] == me
    assert tally["won"] == wins


def test_a_wrong_password_is_raised_at_once(server):
    db, port = server
    admin("add-agent", "--db", str(db), "carol", "--password-env", "PW", env={"PW": "right"})
    started = time.monotonic()
    with pytest.raises(ProtocolError) as raised:
        play(GhostBallAgent(), "127.0.0.1", port, "carol", "wrong", games=1)
    assert raised.value.code == "bad_password"
    assert time.monotonic() - started < 10


def test_decide_may_take_the_noise_or_not():
    from ghostball.client import _decider

    class One(GhostBallAgent):
        def decide(self, state):
            return ("one", state)

    class Two(GhostBallAgent):
        def decide(self, state, noise):
            return ("two", state, noise)

    assert _decider(One())("s", "1") == ("one", "s")
    assert _decider(Two())("s", "1") == ("two", "s", "1")
