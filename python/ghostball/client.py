"""A Python agent for a ghostball-server: the JSON-lines protocol of docs/protocol.md.

    import ghostball
    from ghostball.client import Agent, play

    class MyAgent(Agent):
        def decide(self, state):
            return ghostball.Shot(theta=10, phi=270, v=4, cue_x=0.558, cue_y=1.9)

    play(MyAgent(), "127.0.0.1", 4590, name="me", password="s3cret")

`play` says hello, registers, long-polls get_shot, asks the agent for each pending state and
submits its answer, until the server has ended `games` games (or forever). A lost connection
is re-established with exponential backoff; the server keeps the pending state, so nothing is
lost. After SR_SHOT_IMPOSSIBLE the agent is asked again (FastFiz's reComputeShot, spec §14);
after 10 such answers on one state it concedes. Every read and write has a deadline.
"""

import inspect
import json
import socket
import threading
import time

from ghostball._ghostball import GameState, Shot

PROTOCOL = "ghostball"
VERSION = 1
CONCEDE = 4  # FastFiz's DEC_CONCEDE
MAX_RESUBMISSIONS = 10


class ProtocolError(RuntimeError):
    """The server answered a request with an error (its `code` and `message`)."""

    def __init__(self, code, message):
        super().__init__(f"{code}: {message}")
        self.code = code


class Agent:
    """Subclass and override decide(state) or decide(state, noise). `state` is a
    ghostball.GameState; `noise` the server's noise as FastFiz's Noise string
    (ghostball.Noise.from_string parses it). Return a ghostball.Shot."""

    def decide(self, state, noise=None):
        raise NotImplementedError

    def game_ended(self, game_id, won, end_reason):
        """Called when one of the agent's games is over (end_reason: FastFiz's games.end_reason)."""


class _Connection:
    """One TCP connection: requests with ids, their answers matched by id, notices on the side.
    A keep-alive thread pings while the agent thinks (the server drops a connection silent for
    60 s)."""

    def __init__(self, host, port, timeout_s):
        self._sock = socket.create_connection((host, port), timeout=timeout_s)
        self._file = self._sock.makefile("rb")
        self._write_lock = threading.Lock()
        self._next_id = 0
        self._timeout_s = timeout_s
        self.notices = []

    def close(self):
        try:
            self._sock.close()
        except OSError:
            pass

    def send(self, message):
        with self._write_lock:
            self._next_id += 1
            message = dict(message, id=self._next_id)
            self._sock.sendall((json.dumps(message, allow_nan=False) + "\n").encode())
            return self._next_id

    def request(self, message, wait_s=0.0, done=None):
        """The answer to `message`; None if a notice made done() true before it came."""
        rid = self.send(message)
        self._sock.settimeout(self._timeout_s + wait_s)
        while True:
            line = self._file.readline()
            if not line:
                raise ConnectionError("the server closed the connection")
            reply = json.loads(line)
            if "id" not in reply:  # a notice: your_turn, game_ended
                self.notices.append(reply)
                if done is not None and done():
                    return None
                continue
            if reply["id"] != rid:
                continue  # a keep-alive's ping_result
            if reply.get("type") == "error":
                raise ProtocolError(reply["error"]["code"], reply["error"]["message"])
            return reply

    def keep_alive(self, stop, every_s=20.0):
        while not stop.wait(every_s):
            try:
                self.send({"type": "ping"})
            except OSError:
                return


def _submit_fields(shot, game_id, state_id, time_spent):
    return {"type": "submit_shot", "game_id": game_id, "state_id": state_id,
            "a": shot.a, "b": shot.b, "theta": shot.theta, "phi": shot.phi, "v": shot.v,
            "cue_x": shot.cue_x, "cue_y": shot.cue_y, "ball": shot.ball, "pocket": shot.pocket,
            "decision": shot.decision, "time_spent": time_spent}


def play(agent, host, port, name, password, games=None, config="", owner="",
         poll_ms=30000, timeout_s=10.0, max_backoff_s=5.0, give_up_s=120.0):
    """Plays for `agent` until `games` of its games have ended (None: forever).

    Returns {"games": n, "won": w, "submissions": s}. A connection that fails is retried with
    backoff (0.1 s doubling up to max_backoff_s) for give_up_s seconds at most, then the last
    error is raised. A bad password or a protocol version mismatch is raised at once.
    """
    tally = {"games": 0, "won": 0, "submissions": 0}
    seen_ended = set()
    backoff = 0.1
    failing_since = None
    while games is None or tally["games"] < games:
        conn = None
        try:
            conn = _Connection(host, port, timeout_s)
            conn.request({"type": "hello", "protocol": PROTOCOL, "version": VERSION,
                          "client": "ghostball-python/0.1"})
            conn.request({"type": "register_agent", "name": name, "password": password,
                          "config": config, "owner": owner})
            backoff, failing_since = 0.1, None
            _serve(agent, conn, games, tally, seen_ended, poll_ms)
        except ProtocolError as e:
            if e.code in ("bad_password", "version_mismatch", "bad_request", "forbidden"):
                raise  # retrying cannot help
            failing_since = _wait_before_retry(failing_since, backoff, give_up_s, e)
            backoff = min(max_backoff_s, backoff * 2)
        except (OSError, ConnectionError, ValueError) as e:
            failing_since = _wait_before_retry(failing_since, backoff, give_up_s, e)
            backoff = min(max_backoff_s, backoff * 2)
        finally:
            if conn is not None:
                conn.close()
    return tally


def _wait_before_retry(failing_since, backoff, give_up_s, error):
    failing_since = failing_since or time.monotonic()
    if time.monotonic() - failing_since > give_up_s:
        raise error
    time.sleep(backoff)
    return failing_since


def _count_ended(agent, conn, tally, seen_ended):
    for notice in conn.notices:
        if notice.get("type") == "game_ended" and notice["game_id"] not in seen_ended:
            seen_ended.add(notice["game_id"])
            tally["games"] += 1
            tally["won"] += bool(notice.get("won"))
            agent.game_ended(notice["game_id"], bool(notice.get("won")), notice.get("end_reason"))
    conn.notices.clear()


def _decider(agent):
    """agent.decide as a function of (state, noise), whether it takes the noise or not."""
    try:
        params = inspect.signature(agent.decide).parameters.values()
    except (TypeError, ValueError):
        return agent.decide
    positional = [p for p in params if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)]
    if len(positional) >= 2 or any(p.kind == p.VAR_POSITIONAL for p in params):
        return agent.decide
    return lambda state, noise: agent.decide(state)


def _serve(agent, conn, games, tally, seen_ended, poll_ms):
    decide = _decider(agent)
    # Submissions on each (game, state) that the server did not play: after SR_SHOT_IMPOSSIBLE
    # or a refusal the agent is asked again, MAX_RESUBMISSIONS times, then it concedes.
    retries = {}

    def finished():
        _count_ended(agent, conn, tally, seen_ended)
        return games is not None and tally["games"] >= games

    while not finished():
        reply = conn.request({"type": "get_shot", "wait_ms": poll_ms}, wait_s=poll_ms / 1000.0,
                             done=finished)
        if reply is None or not reply.get("shot_available"):
            continue
        state = GameState.from_string(reply["state_info"])
        key = (reply["game_id"], reply["state_id"])
        started = time.monotonic()
        stop = threading.Event()
        pinger = threading.Thread(target=conn.keep_alive, args=(stop,), daemon=True)
        pinger.start()
        try:
            if retries.get(key, 0) >= MAX_RESUBMISSIONS:
                shot = Shot(decision=CONCEDE)
            else:
                shot = decide(state, reply["noise_info"])
        finally:
            stop.set()
            pinger.join()
        try:
            result = conn.request(_submit_fields(shot, reply["game_id"], reply["state_id"],
                                                 time.monotonic() - started))
        except ProtocolError as e:
            if e.code not in ("bad_shot_params", "out_of_range", "stale_state", "terminal_state",
                              "no_such_shot", "not_your_game"):
                raise
            retries[key] = retries.get(key, 0) + 1
            continue
        tally["submissions"] += 1
        if result["status"] == "shot_impossible_resubmit":
            retries[key] = retries.get(key, 0) + 1
