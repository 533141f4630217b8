# Type stubs of the extension (python/src/*.cpp). Units: m, s, m/s, degrees; a, b in mm.
from typing import Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

ShotLike = Union[Sequence[float], "Shot"]
NoiseLike = Union[None, float, "Noise"]

class TableState:
    def __init__(self) -> None: ...
    @staticmethod
    def from_string(text: str) -> TableState: ...
    def to_string(self) -> str: ...
    @staticmethod
    def rack(seed: int = 0, game: str = "eight") -> TableState: ...
    @property
    def balls(self) -> npt.NDArray[np.void]: ...  # fields id u1, state u1, x f8, y f8
    def set_ball(self, id: int, state: int, x: float, y: float) -> None: ...
    def __len__(self) -> int: ...
    def _repr_svg_(self) -> str: ...

class Noise:
    @staticmethod
    def none() -> Noise: ...
    @staticmethod
    def fastfiz(factor: float = 1.0) -> Noise: ...
    @staticmethod
    def gaussian(a: float, b: float, theta: float, phi: float, v: float) -> Noise: ...
    @staticmethod
    def from_string(text: str) -> Noise: ...
    def to_string(self) -> str: ...
    @property
    def sigmas(self) -> Tuple[float, float, float, float, float]: ...
    def apply(self, shot: ShotLike, seed: int = 0) -> Tuple[float, float, float, float, float]: ...

class Event:
    time: float
    type: str  # CUE_STRIKE, BALL_COLLISION, RAIL_COLLISION, POCKETED, STATE_CHANGE
    ball1: int
    ball2: Optional[int]
    rail: Optional[str]
    pocket: Optional[str]
    ball1_state: int
    ball2_state: Optional[int]

class SimResult:
    outcome: str
    table: TableState
    events: list[Event]
    pocketed: list[Tuple[int, str]]
    first_ball_hit: Optional[int]
    duration: float

class ManyResult:
    positions: npt.NDArray[np.float64]  # (N, balls, 2)
    states: npt.NDArray[np.uint8]  # (N, balls)
    outcomes: npt.NDArray[np.uint8]  # (N,), indices into ghostball.OUTCOMES
    precondition_bits: npt.NDArray[np.uint32]
    executed: npt.NDArray[np.float64]  # (N, 5)
    tables: list[TableState]
    def table(self, i: int) -> TableState: ...

def mix_seed(base: int, parts: Sequence[int]) -> int: ...
def simulate(table: TableState, shot: ShotLike) -> SimResult: ...
def simulate_many(table: TableState, shots: npt.ArrayLike, noise: NoiseLike = None, seed: int = 0,
                  threads: int = 0) -> ManyResult: ...

class Shot:
    def __init__(self, *, a: float = 0.0, b: float = 0.0, theta: float = 0.0, phi: float = 0.0,
                 v: float = 0.0, cue_x: float = 0.0, cue_y: float = 0.0, ball: int = 16,
                 pocket: int = 6, decision: int = 0, time_spent: float = 0.0) -> None: ...
    a: float
    b: float
    theta: float
    phi: float
    v: float
    cue_x: float
    cue_y: float
    ball: int
    pocket: int
    decision: int
    time_spent: float

class GameState:
    @staticmethod
    def from_string(text: str) -> GameState: ...
    def to_string(self) -> str: ...
    @staticmethod
    def rack(game: str = "eight", seed: int = 0) -> GameState: ...
    game: str
    turn_type: int
    turn_type_name: str
    time_left: float
    time_left_opp: float
    cur_player_started: bool
    open_table: bool
    solids: bool
    fouls: int
    fouls_opp: int
    table: TableState
    terminal: bool
    shot_required: bool
    position_required: bool
    lowest_ball: Optional[int]

class ShotReport:
    result: str  # SR_OK, SR_OK_LOST_TURN, SR_BAD_PARAMS, SR_SHOT_IMPOSSIBLE, SR_TIMEOUT, rules_error
    state: GameState
    executed: Tuple[float, float, float, float, float]
    simulated: bool
    foul: bool
    turn_type: int
    switched_sides: bool
    game_over: bool
    shooter_wins: bool
    shooter_fouls: int
    pocketed: list[int]
    first_ball_hit: Optional[int]

def execute_shot(state: GameState, shot: Shot, noise: NoiseLike = None, seed: int = 0,
                 ruleset: str = "fastfiz") -> ShotReport: ...

class Player:
    def __init__(self, name: str, seed: int = 1, params_json: str = "", threads: int = 1) -> None: ...
    def decide(self, state: GameState, noise: NoiseLike = 1.0,
               clock: Optional[float] = None) -> Shot: ...
    @property
    def last_plan(self) -> Optional[dict]: ...
    @property
    def name(self) -> str: ...

# `ghostball eval` in process (issue 18): the CLI's own parser and C++ eval.
def eval_command(args: list[str], files: dict[str, str] = ...) -> dict[str, str]: ...
def eval_merge(shard_json: list[str]) -> dict[str, str]: ...
def default_params_json() -> str: ...
