"""`ghostball eval` on Dask workers (issue 18).

    python3 -m ghostball.dist eval offbreak --player jpool --games 200 --noise 1 \\
        --cluster local:2 --json out.json

Every flag but --cluster, --chunks, --json and --lost-positions is the CLI's (`ghostball eval
offbreak --help`). The run is cut into shards (`--shard K/N`, games K, K+N, ... each seeded as in
the full run); each Dask task plays one shard with the C++ eval of the CLI itself
(`_ghostball.eval_command`) and returns its JSON, and the driver merges them with the CLI's merge
(`_ghostball.eval_merge`), so the result is the single-process run's (decision times aside).

--cluster local[:W]  an embedded cluster of W single-threaded worker processes (default: one per
                     CPU), nothing to set up;
--cluster tcp://HOST:PORT  a running `dask scheduler`, with `dask worker`s that can import this
                     package (docs/scaling.md).

The files the flags name (--params, --params-b, --positions) are read here and shipped with the
tasks, so workers on other hosts need the package but not the files.
"""

from __future__ import annotations

import argparse
import contextlib
import os
import sys
import time

from ghostball import _ghostball

KINDS = ("offbreak", "success", "match", "runout")
# The CLI's --games defaults (cli/eval_cli.cpp).
DEFAULT_GAMES = {"offbreak": 200, "success": 200, "match": 100}
# The flags naming files the tasks need: their contents travel with the tasks.
FILE_FLAGS = ("--params", "--params-b", "--positions")


def play_shard(args, files):
    """One Dask task: `ghostball ARGS` (with its --shard) in process; the shard's JSON text."""
    return _ghostball.eval_command(list(args), dict(files))["json"]


@contextlib.contextmanager
def cluster_client(spec="local"):
    """A dask.distributed Client for `spec`: "local" / "local:W" (an embedded cluster of W
    single-threaded worker processes, default one per CPU) or a scheduler address
    (tcp://HOST:PORT)."""
    from distributed import Client, LocalCluster

    if spec is None or spec == "local" or spec.startswith("local:"):
        workers = int(spec.split(":", 1)[1]) if spec and ":" in spec else (os.cpu_count() or 1)
        if workers < 1:
            raise ValueError(f"--cluster {spec}: at least one worker")
        # Processes, one thread each: a game is single-threaded C++ and the GIL is released,
        # but separate processes keep the workers' allocators and caches apart.
        with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                          dashboard_address=":0") as cluster, Client(cluster) as client:
            yield client
    else:
        with Client(spec) as client:
            yield client


def workers_of(client):
    """The cluster's worker threads (the tasks that run at once)."""
    return max(1, sum(w.get("nthreads", 1) for w in client.scheduler_info()["workers"].values()))


def _flag_value(args, flag):
    for k, a in enumerate(args):
        if a == flag and k + 1 < len(args):
            return args[k + 1]
        if a.startswith(flag + "="):
            return a.split("=", 1)[1]
    return None


def run_games(kind, args):
    """The games of the run `ghostball eval KIND ARGS` would play (runout: the positions)."""
    if kind == "runout":
        path = _flag_value(args, "--positions")
        with open(path, encoding="utf-8") as f:
            return sum(1 for line in f if line.strip() and not line.lstrip().startswith("#"))
    value = _flag_value(args, "--games")
    return int(value) if value is not None else DEFAULT_GAMES[kind]


def read_files(args):
    """The contents of the files ARGS name, by the names ARGS give them."""
    files = {}
    for flag in FILE_FLAGS:
        path = _flag_value(args, flag)
        if path:
            with open(path, encoding="utf-8") as f:
                files[path] = f.read()
    return files


class _Bar:
    """A progress bar on stderr: tqdm's when it is installed, a line per 10% otherwise."""

    def __init__(self, total, label, enabled=True):
        self.total, self.label, self.enabled, self.done, self.shown = total, label, enabled, 0, -1
        self.t0 = time.monotonic()
        self.tqdm = None
        if enabled:
            try:
                from tqdm import tqdm

                self.tqdm = tqdm(total=total, desc=label, unit="game", file=sys.stderr)
            except ImportError:
                pass

    def add(self, games):
        self.done += games
        if not self.enabled:
            return
        if self.tqdm is not None:
            self.tqdm.update(games)
            return
        tenth = self.done * 10 // max(1, self.total)
        if tenth != self.shown:
            self.shown = tenth
            print(f"{self.label}: {self.done}/{self.total} games, "
                  f"{time.monotonic() - self.t0:.0f} s", file=sys.stderr)

    def close(self):
        if self.tqdm is not None:
            self.tqdm.close()


def play_shards(client, kind, args, shards, files=None, progress=True, label=None):
    """Plays the shards [(K, N), ...] of `ghostball eval KIND ARGS` on the cluster; their JSON
    texts, in the order given. Each task plays single-threaded (--jobs 1) without a bar."""
    from distributed import as_completed

    files = read_files(args) if files is None else files
    base = ["eval", kind, *args, "--jobs", "1", "--no-progress"]
    total = run_games(kind, args)
    sizes = [len(range(k, total, n)) for k, n in shards]
    futures = [client.submit(play_shard, base + ["--shard", f"{k}/{n}"], files, pure=False)
               for k, n in shards]
    index = {f.key: i for i, f in enumerate(futures)}
    out = [None] * len(futures)
    bar = _Bar(sum(sizes), label or f"dask eval {kind}", progress)
    try:
        for future in as_completed(futures):
            i = index[future.key]
            out[i] = future.result()  # re-raises a task's error (a bad flag, a bad params file)
            bar.add(sizes[i])
    finally:
        bar.close()
    return out


def default_chunks(games, workers):
    """Shards per run: several per worker, for load balance and a lively progress bar."""
    return max(1, min(games, 8 * workers))


def run_eval(client, kind, args, chunks=None, progress=True):
    """`ghostball eval KIND ARGS` on the cluster: the merged output {'table', 'json',
    'lost_positions'} and the games-per-second of the run."""
    if kind not in KINDS:
        raise ValueError(f"eval {kind}: one of {', '.join(KINDS)}")
    if _flag_value(args, "--shard") is not None:
        raise ValueError("--shard: the driver shards the run itself (see --chunks)")
    games = run_games(kind, args)
    n = chunks or default_chunks(games, workers_of(client))
    t0 = time.monotonic()
    texts = play_shards(client, kind, args, [(k, n) for k in range(n)], progress=progress)
    seconds = time.monotonic() - t0
    merged = _ghostball.eval_merge(texts)
    merged["games_per_second"] = games / seconds if seconds > 0 else float("inf")
    merged["seconds"] = seconds
    return merged


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    parser = argparse.ArgumentParser(
        prog="python3 -m ghostball.dist",
        description="ghostball eval offbreak|success|match|runout on Dask workers; the other "
                    "flags are the CLI's (ghostball eval KIND --help)")
    parser.add_argument("eval", choices=["eval"])
    parser.add_argument("kind", choices=KINDS)
    parser.add_argument("--cluster", default="local",
                        help="local[:W] (default: an embedded cluster, one worker per CPU) or "
                             "tcp://HOST:PORT of a dask scheduler")
    parser.add_argument("--chunks", type=int, default=None,
                        help="shards the run is cut into (default: 8 per worker)")
    parser.add_argument("--json", default=None, help="write the merged results as JSON here")
    parser.add_argument("--lost-positions", default=None,
                        help="write the merged lost positions here")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")
    ours, cli_args = parser.parse_known_args(argv)
    with cluster_client(ours.cluster) as client:
        out = run_eval(client, ours.kind, cli_args, ours.chunks, not ours.no_progress)
        workers = workers_of(client)
    sys.stdout.write(out["table"])
    print(f"dask: {workers} workers, {out['seconds']:.1f} s, "
          f"{out['games_per_second']:.3f} games/s")
    if ours.json:
        with open(ours.json, "w", encoding="utf-8") as f:
            f.write(out["json"] + "\n")
    if ours.lost_positions:
        with open(ours.lost_positions, "w", encoding="utf-8") as f:
            f.write(out["lost_positions"])
    return 0


if __name__ == "__main__":
    sys.exit(main())


__all__ = ["cluster_client", "play_shard", "play_shards", "run_eval", "workers_of"]
