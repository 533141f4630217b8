"""A Gymnasium-style environment: one game of 8-ball (or 9-ball) against a built-in player.

    from ghostball.env import EightBallEnv
    env = EightBallEnv(opponent="greedy", noise=1.0)
    obs, info = env.reset(seed=7)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

The API is Gymnasium's (reset(seed=...) → obs, info; step(action) → obs, reward, terminated,
truncated, info). When the `gymnasium` package is importable the spaces are gymnasium.spaces
and the environments are registered as "ghostball/EightBall-v0" and "ghostball/NineBall-v0";
without it the same spaces are described by the small classes below (shape, dtype, bounds,
contains(), sample()).

Observation (a dict of numpy arrays):
  balls      (16, 3) float64: per ball id 0..15, [on the table (1/0), x, y] in m (0 when off)
  turn_type  int: FastFiz's TurnType (spec §10; 1 ball in hand, 4 break, 8/9 9-ball ...)
  groups     (2,) int: 8-ball [open table, the agent has solids]; 9-ball [lowest ball, fouls]
Action: a ghostball.Shot, or a dict {"shot": (a, b, theta, phi, v), "cue": (x, y), "ball": id,
  "pocket": 0..6, "decision": 0..5} (missing keys: no call, no decision, the cue where it is).
  Units: a, b mm; theta, phi degrees; v m/s; cue m.
Reward: +1 when the agent wins, -1 when it loses, 0 otherwise (reward="win"); with
  reward="balls" also +0.1 per object ball the agent pockets legally.
The opponent's turns are played inside step(); noise (a factor of E_FastFiz) is applied to
both players' shots by the environment, as a server would, seeded from reset's seed.
"""

import numpy as np

import ghostball

try:  # pragma: no cover - gymnasium is optional
    import gymnasium
    from gymnasium import spaces as _spaces
except ImportError:  # pragma: no cover
    gymnasium = None
    _spaces = None

TABLE_WIDTH, TABLE_LENGTH = 1.116, 2.236  # m (spec §1)
MAX_V = 10.0  # m/s: FastFiz's precondition on v (spec §8)


class _Box:
    """A Gymnasium Box's description when gymnasium is not installed."""

    def __init__(self, low, high, shape, dtype=np.float64):
        self.low = np.full(shape, low, dtype=dtype) if np.isscalar(low) else np.asarray(low, dtype)
        self.high = np.full(shape, high, dtype=dtype) if np.isscalar(high) else np.asarray(high, dtype)
        self.shape, self.dtype = tuple(shape), np.dtype(dtype)
        self._rng = np.random.default_rng()

    def seed(self, seed):
        self._rng = np.random.default_rng(seed)

    def sample(self):
        return self._rng.uniform(self.low, self.high).astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))


class _Discrete:
    def __init__(self, n):
        self.n = n
        self._rng = np.random.default_rng()

    def seed(self, seed):
        self._rng = np.random.default_rng(seed)

    def sample(self):
        return int(self._rng.integers(self.n))

    def contains(self, x):
        return isinstance(x, (int, np.integer)) and 0 <= int(x) < self.n


class _Dict:
    def __init__(self, spaces):
        self.spaces = dict(spaces)

    def __getitem__(self, key):
        return self.spaces[key]

    def seed(self, seed):
        for k, s in enumerate(self.spaces.values()):
            s.seed(None if seed is None else seed + k)

    def sample(self):
        return {k: s.sample() for k, s in self.spaces.items()}

    def contains(self, x):
        return isinstance(x, dict) and all(k in x and s.contains(x[k]) for k, s in self.spaces.items())


def _box(low, high, shape):
    return _spaces.Box(low, high, shape, dtype=np.float64) if _spaces else _Box(low, high, shape)


def _discrete(n):
    return _spaces.Discrete(n) if _spaces else _Discrete(n)


def _dict(d):
    return _spaces.Dict(d) if _spaces else _Dict(d)


class PoolEnv:
    """One game against `opponent` (a built-in player name) with `noise` × E_FastFiz."""

    metadata = {"render_modes": ["svg"]}

    def __init__(self, game="eight", opponent="greedy", noise=1.0, reward="win",
                 agent_breaks=True, max_shots=200, render_mode=None):
        if game not in ("eight", "nine"):
            raise ValueError("game: 'eight' or 'nine'")
        if reward not in ("win", "balls"):
            raise ValueError("reward: 'win' or 'balls'")
        self.game, self.opponent_name, self.noise = game, opponent, float(noise)
        self.reward_kind, self.agent_breaks, self.max_shots = reward, agent_breaks, max_shots
        self.render_mode = render_mode
        ghostball.player(opponent)  # fails now, not at reset, on an unknown name
        self.observation_space = _dict({
            "balls": _box(np.zeros((16, 3)), np.tile([1.0, TABLE_WIDTH, TABLE_LENGTH], (16, 1)),
                          (16, 3)),
            "turn_type": _discrete(10),
            "groups": _box(0, 15, (2,)),
        })
        self.action_space = _dict({
            "shot": _box([-20.0, -20.0, 0.0, 0.0, 0.0], [20.0, 20.0, 70.0, 360.0, MAX_V], (5,)),
            "cue": _box([0.0, 0.0], [TABLE_WIDTH, TABLE_LENGTH], (2,)),
            "ball": _discrete(17),
            "pocket": _discrete(7),
            "decision": _discrete(6),
        })
        self.state = None

    # --- Gymnasium API ---

    def reset(self, seed=None, options=None):
        seed = int(np.random.SeedSequence().entropy % (2**63)) if seed is None else int(seed)
        self._seed, self._draws, self._shots = seed, 0, 0
        self.action_space.seed(seed)
        self._opponent = ghostball.player(self.opponent_name, seed=ghostball.mix_seed(seed, [1]))
        self.state = ghostball.GameState.rack(self.game, seed=seed)
        # The agent is player A (who breaks) unless agent_breaks is False.
        self._agent_is_a = bool((options or {}).get("agent_breaks", self.agent_breaks))
        self._play_opponent()
        return self._observation(), self._info()

    def step(self, action):
        if self.state is None:
            raise RuntimeError("call reset() first")
        if self.state.terminal:
            raise RuntimeError("the game is over: call reset()")
        before = self._object_balls()
        report = self._execute(self._shot_from(action))
        reward = 0.0
        if self.reward_kind == "balls" and not report.foul:
            reward += 0.1 * len(before - self._object_balls())
        self._play_opponent()
        terminated = self.state.terminal
        if terminated:
            reward += 1.0 if self._agent_won() else -1.0
        truncated = not terminated and self._shots >= self.max_shots
        return self._observation(), reward, terminated, truncated, self._info(report)

    def render(self):
        return ghostball.svg.table_svg(self.state.table) if self.state is not None else None

    def close(self):
        self.state = None

    # --- internals ---

    def _agent_to_move(self):
        return self.state.cur_player_started == self._agent_is_a

    def _agent_won(self):
        # TT_WIN: the player to move is the winner (spec §10.1).
        return self._agent_to_move()

    def _execute(self, shot):
        self._draws += 1
        self._shots += 1
        report = ghostball.execute_shot(self.state, shot, noise=self.noise,
                                        seed=ghostball.mix_seed(self._seed, [2, self._draws]))
        self.state = report.state
        return report

    def _play_opponent(self):
        while not self.state.terminal and not self._agent_to_move() and self._shots < self.max_shots:
            self._execute(self._opponent.decide(self.state, noise=self.noise, clock=float("inf")))

    def _object_balls(self):
        return {int(b["id"]) for b in self.state.table.balls if b["id"] > 0 and 1 <= b["state"] <= 4}

    def _shot_from(self, action):
        if isinstance(action, ghostball.Shot):
            return action
        if not isinstance(action, dict):
            raise TypeError("action: a ghostball.Shot or a dict (see ghostball.env)")
        a, b, theta, phi, v = (float(x) for x in action.get("shot", (0, 0, 0, 0, 0)))
        cue = action.get("cue")
        if cue is None:
            balls = self.state.table.balls
            here = [(float(r["x"]), float(r["y"])) for r in balls if r["id"] == 0]
            cue = here[0] if here else (TABLE_WIDTH / 2, 0.75 * TABLE_LENGTH)
        return ghostball.Shot(a=a, b=b, theta=theta, phi=phi, v=v, cue_x=float(cue[0]),
                              cue_y=float(cue[1]), ball=int(action.get("ball", 16)),
                              pocket=int(action.get("pocket", 6)),
                              decision=int(action.get("decision", 0)))

    def _observation(self):
        balls = np.zeros((16, 3))
        for row in self.state.table.balls:
            if 1 <= row["state"] <= 4:
                balls[int(row["id"])] = (1.0, float(row["x"]), float(row["y"]))
        s = self.state
        if self.game == "nine":
            groups = np.array([float(s.lowest_ball or 0), float(s.fouls)])
        else:
            groups = np.array([float(s.open_table), float(s.solids)])
        return {"balls": balls, "turn_type": int(s.turn_type), "groups": groups}

    def _info(self, report=None):
        info = {"state": self.state.to_string(), "shots": self._shots,
                "agent_to_move": (not self.state.terminal) and self._agent_to_move()}
        if report is not None:
            info.update(result=report.result, foul=report.foul, pocketed=report.pocketed,
                        executed=report.executed)
        return info


class EightBallEnv(PoolEnv):
    def __init__(self, **kwargs):
        super().__init__(game="eight", **kwargs)


class NineBallEnv(PoolEnv):
    def __init__(self, **kwargs):
        super().__init__(game="nine", **kwargs)


if gymnasium is not None:  # pragma: no cover
    for _id, _entry in (("ghostball/EightBall-v0", "ghostball.env:EightBallEnv"),
                        ("ghostball/NineBall-v0", "ghostball.env:NineBallEnv")):
        if _id not in gymnasium.registry:
            gymnasium.register(id=_id, entry_point=_entry)
