"""Ghostball from Python: FastFiz's pool physics, bit for bit, and its 8- and 9-ball referee.

    >>> import ghostball
    >>> table = ghostball.TableState.rack(seed=1)
    >>> result = ghostball.simulate(table, (0, 0, 10, 270, 5))  # a, b mm; theta, phi deg; v m/s
    >>> result.events[0].type
    'CUE_STRIKE'

Units: metres, seconds, m/s, rad/s, degrees; the origin is the table's SW corner (spec §1).
"""

from ghostball._ghostball import (
    Event,
    GameState,
    ManyResult,
    Noise,
    Shot,
    ShotReport,
    SimResult,
    TableState,
    execute_shot,
    mix_seed,
    pixel_rating,
    simulate,
    simulate_many,
    trajectory,
)
from ghostball.errors import BadShot, SimulationError
from ghostball.players import greedy, plan, player, random
from ghostball import env  # noqa: E402  (ghostball.env.EightBallEnv)
from ghostball import svg as _svg

# simulate_many's outcome codes, by index.
OUTCOMES = ("ok", "bad_shot", "poolfiz_error", "zero_vector")

# A notebook draws a table (and the table of a game state) as SVG.
TableState._repr_svg_ = _svg.table_svg
GameState._repr_svg_ = lambda state: _svg.table_svg(state.table)

__all__ = [
    "BadShot",
    "Event",
    "GameState",
    "ManyResult",
    "Noise",
    "OUTCOMES",
    "Shot",
    "ShotReport",
    "SimResult",
    "SimulationError",
    "TableState",
    "execute_shot",
    "greedy",
    "mix_seed",
    "pixel_rating",
    "trajectory",
    "plan",
    "player",
    "random",
    "simulate",
    "simulate_many",
]
