"""Optuna over jpool's PlannerParams (issue 18).

    python3 -m ghostball.tune --space space.json --objective offbreak --noise 1 --trials 20 \\
        --games 40 --cluster local:2 --storage sqlite:///tune.db --out tuned.json

space.json names the parameters searched and their ranges, e.g.
    {"lambda_a": {"low": 8, "high": 32},
     "max_candidates": {"low": 6, "high": 16, "type": "int"},
     "value_keep_turn": {"low": 10, "high": 60, "log": true}}
(scalar parameters only; the list-valued ones, speeds and spins, are not searched).

Every trial plays the same games (the same --seed: common random numbers, so two trials differ by
their parameters, not by their racks). The games are played in --steps steps, step k being shard
k/steps of the run; after each step the trial reports its running objective and Optuna's
MedianPruner stops a trial whose running figure is below the median of the earlier trials at that
step. Objectives (jpool with the trial's parameters):
    offbreak  the share of games won off the break against the conceder (eval offbreak)
    success   shot success, kept turns / shots (eval success)
    match     the score against jpool with the base parameters (eval match --paired: the same
              racks broken by each side), draws half
The study lives in --storage (resumable: the same --study-name continues it) and the best trial's
parameters are written to --out as a full params file (the base overlaid by the tuned values),
loadable by `--params`. PNG plots go to --plots: the optimisation history, parameter importances
and the objective against each searched parameter.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import warnings

from ghostball import _ghostball

OBJECTIVES = ("offbreak", "success", "match")


def load_space(path):
    with open(path, encoding="utf-8") as f:
        space = json.load(f)
    base = json.loads(_ghostball.default_params_json())
    for name, spec in space.items():
        if name not in base:
            raise ValueError(f"{path}: {name} is not a PlannerParams parameter")
        if isinstance(base[name], list):
            raise ValueError(f"{path}: {name} is a list; only scalar parameters are searched")
        if not spec.get("low", 0) < spec.get("high", 0):
            raise ValueError(f"{path}: {name} needs low < high")
    return space


def suggest(trial, space):
    """The trial's values of the searched parameters."""
    values = {}
    for name, spec in space.items():
        if spec.get("type") == "int":
            values[name] = trial.suggest_int(name, int(spec["low"]), int(spec["high"]),
                                             log=bool(spec.get("log", False)))
        else:
            values[name] = trial.suggest_float(name, float(spec["low"]), float(spec["high"]),
                                               log=bool(spec.get("log", False)))
    return values


def full_params(base, values):
    """The base parameters overlaid by `values`, as a params file's dict."""
    params = dict(base)
    params.update(values)
    return params


def objective_of(kind, games):
    """The objective's figure from per_game tallies (the measured jpool is side 0, or A)."""
    if not games:
        return 0.0
    if kind == "offbreak":
        return sum(1 for g in games if g["off_break_win"]) / len(games)
    if kind == "success":
        shots = sum(g["sides"][0]["shots"] for g in games)
        return sum(g["sides"][0]["kept"] for g in games) / shots if shots else 0.0
    points = 0.0
    for g in games:
        a_side = 0 if g["game"] % 2 == 0 else 1  # A breaks the even games
        points += 0.5 if g["winner"] < 0 else (1.0 if g["winner"] == a_side else 0.0)
    return points / len(games)


def eval_args(kind, games, noise, seed, game, trial_file, base_file):
    common = ["--games", str(games), "--noise", str(noise), "--seed", str(seed), "--game", game,
              "--params", trial_file]
    if kind == "match":
        return "match", [*common, "--paired", "--params-b", base_file, "jpool", "jpool"]
    return kind, [*common, "--player", "jpool"]


def make_sampler(name, seed):
    import optuna

    if name == "tpe":
        return optuna.samplers.TPESampler(seed=seed)
    if name == "cmaes":
        return optuna.samplers.CmaEsSampler(seed=seed)
    raise ValueError(f"--sampler {name}: tpe or cmaes")


def tune(client, space, objective="offbreak", noise=1.0, trials=20, games=40, steps=4,
         storage=None, study_name="ghostball", sampler="tpe", seed=1, sampler_seed=1,
         game="eight", base=None, progress=True, chunks_per_step=None, override=None):
    """Runs (or continues) the study; the optuna Study. `base`: the params dict the searched
    values overlay (default: jpool's built-in parameters). `override`: parameters played with
    but not tuned nor written (e.g. a long unlimited_shot_seconds, so that on a loaded machine
    no decision is cut by its deadline and the games depend on the parameters alone)."""
    import optuna

    from ghostball.dist import play_shards, workers_of

    base = json.loads(_ghostball.default_params_json()) if base is None else base
    base_text = json.dumps(base, indent=2, sort_keys=True)
    steps = max(1, min(steps, games))
    per_step = chunks_per_step or max(1, min(games // steps, 2 * workers_of(client)))
    study = optuna.create_study(
        study_name=study_name, storage=storage, direction="maximize", load_if_exists=True,
        sampler=make_sampler(sampler, sampler_seed),
        pruner=optuna.pruners.MedianPruner(n_startup_trials=3, n_warmup_steps=0))
    study.set_user_attr("objective", objective)
    study.set_user_attr("games", games)
    study.set_user_attr("noise", noise)
    study.set_user_attr("seed", seed)
    study.set_user_attr("game", game)

    def run_trial(trial):
        values = suggest(trial, space)
        params = full_params(full_params(base, values), override or {})
        # The files travel with the tasks by these names; nothing is written to disk.
        trial_file, base_file = f"trial-{trial.number}.json", "base.json"
        files = {trial_file: json.dumps(params, indent=2, sort_keys=True), base_file: base_text}
        kind, args = eval_args(objective, games, noise, seed, game, trial_file, base_file)
        played = []
        n = steps * per_step
        for step in range(steps):
            # Step k: shard k/steps of the run, itself cut into per_step shards of /n.
            shards = [(step + steps * r, n) for r in range(per_step)]
            texts = play_shards(client, kind, args, shards, files=files, progress=progress,
                                label=f"trial {trial.number} step {step + 1}/{steps}")
            for t in texts:
                played.extend(json.loads(t)["per_game"])
            value = objective_of(objective, played)
            trial.report(value, step)
            if step + 1 < steps and trial.should_prune():
                raise optuna.TrialPruned()
        return objective_of(objective, played)

    if not study.trials:
        # Trial 0 is the base itself (its values of the searched parameters, where inside the
        # space), so the study measures what it starts from on the very same games.
        start = {n: base[n] for n, spec in space.items()
                 if spec["low"] <= base[n] <= spec["high"]}
        study.enqueue_trial(start)
    remaining = trials - len([t for t in study.trials if t.state.is_finished()])
    if remaining > 0:
        study.optimize(run_trial, n_trials=remaining)
    return study


def write_best(study, base, path):
    """The best trial's parameters over `base` as a params file; the dict written."""
    params = full_params(base, study.best_trial.params)
    with open(path, "w", encoding="utf-8") as f:
        json.dump(params, f, indent=2, sort_keys=True)
        f.write("\n")
    return params


def importances(study):
    """Each searched parameter's |Spearman rank correlation| with the objective over the
    complete trials, normalised to sum 1. (Optuna's fANOVA and impurity evaluators need
    scikit-learn, which Debian's python3-optuna does not pull in; this needs nothing.)"""
    import numpy as np

    done = [t for t in study.trials if t.state.name == "COMPLETE"]
    names = sorted({k for t in done for k in t.params})
    if len(done) < 3 or not names:
        return {n: 0.0 for n in names}

    def ranks(x):
        order = np.argsort(x, kind="stable")
        r = np.empty(len(x))
        r[order] = np.arange(len(x))
        # Ties share their mean rank.
        for v in np.unique(x):
            r[x == v] = r[x == v].mean()
        return r

    y = ranks(np.array([t.value for t in done], dtype=float))
    out = {}
    for n in names:
        x = ranks(np.array([t.params.get(n, math.nan) for t in done], dtype=float))
        rho = 0.0 if np.std(x) == 0 or np.std(y) == 0 else float(np.corrcoef(x, y)[0, 1])
        out[n] = abs(rho)
    total = sum(out.values())
    return {n: (v / total if total > 0 else 0.0) for n, v in out.items()}


def write_plots(study, directory):
    """history.png, importances.png and slice.png in `directory`; the paths written."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import optuna

    os.makedirs(directory, exist_ok=True)
    written = []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
        ax = optuna.visualization.matplotlib.plot_optimization_history(study)
        path = os.path.join(directory, "history.png")
        ax.figure.savefig(path, dpi=100, bbox_inches="tight")
        plt.close(ax.figure)
        written.append(path)

        imp = importances(study)
        fig, ax = plt.subplots(figsize=(6, 0.4 * len(imp) + 1.5))
        names = sorted(imp, key=imp.get)
        ax.barh(names, [imp[n] for n in names])
        ax.set_xlabel("importance (|Spearman rho| with the objective, normalised)")
        ax.set_title("Parameter importances")
        path = os.path.join(directory, "importances.png")
        fig.savefig(path, dpi=100, bbox_inches="tight")
        plt.close(fig)
        written.append(path)

        axes = optuna.visualization.matplotlib.plot_slice(study)
        first = axes.flatten()[0] if hasattr(axes, "flatten") else axes
        path = os.path.join(directory, "slice.png")
        first.figure.savefig(path, dpi=100, bbox_inches="tight")
        plt.close(first.figure)
        written.append(path)
    return written


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m ghostball.tune", description=__doc__.split(
        "\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--space", required=True, help="the searched parameters (JSON)")
    parser.add_argument("--objective", choices=OBJECTIVES, default="offbreak")
    parser.add_argument("--noise", type=float, default=1.0)
    parser.add_argument("--trials", type=int, default=20, help="complete the study to this many")
    parser.add_argument("--games", type=int, default=40, help="games per trial (match: even)")
    parser.add_argument("--steps", type=int, default=4, help="pruning steps per trial")
    parser.add_argument("--seed", type=int, default=1, help="the eval seed of every trial")
    parser.add_argument("--sampler", choices=["tpe", "cmaes"], default="tpe")
    parser.add_argument("--sampler-seed", type=int, default=1)
    parser.add_argument("--game", choices=["eight", "nine"], default="eight")
    parser.add_argument("--base", default=None,
                        help="params file the tuned values overlay (default: jpool's built-in)")
    parser.add_argument("--override", default=None,
                        help="JSON of parameters played with but neither tuned nor written, e.g. "
                             "'{\"unlimited_shot_seconds\": 60}' (decisions untimed)")
    parser.add_argument("--cluster", default="local")
    parser.add_argument("--storage", default=None, help="e.g. sqlite:///tune.db (resumable)")
    parser.add_argument("--study-name", default="ghostball")
    parser.add_argument("--out", default="tuned_params.json", help="the best params file")
    parser.add_argument("--plots", default="tune_plots", help="directory of the PNG plots")
    parser.add_argument("--no-progress", action="store_true")
    o = parser.parse_args(argv)
    if o.objective == "match" and o.games % 2:
        parser.error("--objective match plays pairs: --games must be even")
    space = load_space(o.space)
    base = json.loads(_ghostball.default_params_json())
    if o.base:
        with open(o.base, encoding="utf-8") as f:
            base.update(json.load(f))
    from ghostball.dist import cluster_client

    import optuna

    optuna.logging.set_verbosity(optuna.logging.WARNING if o.no_progress else optuna.logging.INFO)
    with cluster_client(o.cluster) as client:
        study = tune(client, space, o.objective, o.noise, o.trials, o.games, o.steps, o.storage,
                     o.study_name, o.sampler, o.seed, o.sampler_seed, o.game, base,
                     not o.no_progress, override=json.loads(o.override) if o.override else None)
    states = [t.state.name for t in study.trials]
    best = study.best_trial
    write_best(study, base, o.out)
    print(f"study {o.study_name}: {len(states)} trials ({states.count('COMPLETE')} complete, "
          f"{states.count('PRUNED')} pruned), {o.games} games each, objective {o.objective} "
          f"at noise x{o.noise}")
    print(f"best: trial {best.number}, {o.objective} {best.value:.4f}, {best.params}")
    print(f"wrote {o.out}")
    if o.plots and states.count("COMPLETE") > 0:
        for path in write_plots(study, o.plots):
            print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
