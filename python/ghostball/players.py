"""The built-in players from Python, and plan(): jpool's choice for one state."""

import json
import os

from ghostball._ghostball import Player as _Player


def _params_dict(params):
    """A params argument (None, a dict, or a params JSON file's path) as a dict."""
    if isinstance(params, (str, os.PathLike)):
        with open(params, encoding="utf-8") as f:
            return json.load(f)
    return dict(params or {})


def _params_json(params):
    params = _params_dict(params)
    return json.dumps(params) if params else ""


def player(name, seed=1, params=None, threads=1):
    """A built-in player ('random', 'greedy', 'jpool', 'conceder'). `params` (jpool only): a
    dict of PlannerParams keys or the path of a params JSON file (agent/planner/README.md)."""
    return _Player(name, seed, _params_json(params), threads)


def plan(state, noise=1.0, params=None, time_budget=None, seed=1, threads=1):
    """jpool's decision for `state`: (shot, estimates). `estimates` holds its kind ('pot',
    'safety', 'break', 'decision', ...), estimated success and foul chances, samples and
    candidates, and `rated`: every candidate variant the selection rated (shot, safety,
    position, samples, value, success, foul), best value first. time_budget: seconds for this one decision (default: the parameters'
    unlimited_shot_seconds, 2 s); the state's clocks are not used. The same seed and threads
    give the same shot whenever the search ends on its sample budget before the time budget.
    """
    params = _params_dict(params)
    if time_budget is not None:
        if not time_budget > 0:
            raise ValueError("time_budget: seconds > 0")
        params["unlimited_shot_seconds"] = float(time_budget)
    p = player("jpool", seed=seed, params=params or None, threads=threads)
    shot = p.decide(state, noise=noise, clock=float("inf"))
    return shot, p.last_plan


def greedy(state, noise=1.0, seed=1):
    """greedy's answer: the straight-in ghost-ball shot it rates best."""
    return player("greedy", seed=seed).decide(state, noise=noise)


def random(state, seed=1):
    """random's answer: a random legal-looking shot."""
    return player("random", seed=seed).decide(state, noise=None)
