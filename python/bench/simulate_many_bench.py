"""simulate_many's throughput against the C++ bench (issue 17 item 4), and simulate()'s overhead.

    PYTHONPATH=build/release/python /usr/bin/python3 python/bench/simulate_many_bench.py \
        [--fixtures ../shared/fixtures/fastfiz/physics.json] [--repeats 3]

For each physics.json category (the break tables, the random tables, ...) the category's shots
from their own tables, 1 and 2 threads; shots/s is per wall second, best of the repeats. Compare
with `ghostball bench physics` (its figures are per CPU second of one thread).
"""

import argparse
import json
import pathlib
import time

import numpy as np

import ghostball

HERE = pathlib.Path(__file__).resolve()
DEFAULT_FIXTURES = HERE.parents[3] / "shared" / "fixtures" / "fastfiz" / "physics.json"


def best_rate(fn, shots, repeats):
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return shots / best


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fixtures", default=str(DEFAULT_FIXTURES))
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--copies", type=int, default=40, help="times each shot is repeated")
    args = ap.parse_args()
    cases = json.load(open(args.fixtures, encoding="utf-8"))["cases"]
    by_table = {}
    for c in cases:
        if c["outcome"] != "ok" or c["category"] != "break":
            continue
        s = c["shot"]
        by_table.setdefault(c["input"]["table_state"], []).append(
            [s["a"], s["b"], s["theta"], s["phi"], s["v"]])
    groups = [(ghostball.TableState.from_string(t), np.array(sh * args.copies, dtype=float))
              for t, sh in by_table.items()]
    total = sum(len(sh) for _, sh in groups)
    print(f"breaks from physics.json: {len(groups)} tables, {total} shots per run")
    for threads in (1, 2):
        rate = best_rate(lambda: [ghostball.simulate_many(t, sh, threads=threads)
                                  for t, sh in groups], total, args.repeats)
        print(f"simulate_many, {threads} thread{'s' if threads > 1 else ''}: {rate:,.0f} shots/s")
    table = ghostball.TableState.from_string("1 0.028575 1 0 0.5 1.0 ")
    shot = (0.0, 0.0, 10.0, 90.0, 0.01)  # a tap: the engine's work is negligible
    n = 20000
    rate = best_rate(lambda: [ghostball.simulate(table, shot) for _ in range(n)], n, args.repeats)
    print(f"simulate() per call on a one-ball tap: {1e6 / rate:.2f} us")


if __name__ == "__main__":
    main()
