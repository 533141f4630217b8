"""simulate_many's throughput against the C++ bench (issue 17 item 4), and simulate()'s overhead.

    PYTHONPATH=build/release/python /usr/bin/python3 python/bench/simulate_many_bench.py \
        [--fixtures ../shared/fixtures/fastfiz/physics.json] [--repeats 3]

The 1800 shots of physics.json, each from its own table (the 'fixtures' workload of
`ghostball bench physics`), in one simulate_many call at 1 and 2 threads; shots/s per wall
second, best of the repeats. `bench physics` reports per CPU second of its one thread.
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
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    cases = json.load(open(args.fixtures, encoding="utf-8"))["cases"]
    # The workload of `ghostball bench physics --only fixtures`: every case from its own table.
    tables = [ghostball.TableState.from_string(c["input"]["table_state"]) for c in cases]
    shots = np.array([[c["shot"][k] for k in ("a", "b", "theta", "phi", "v")] for c in cases])
    print(f"physics.json: {len(cases)} shots, each from its own table (bench physics' 'fixtures')")
    for threads in (1, 2):
        rate = best_rate(lambda: ghostball.simulate_many(tables, shots, threads=threads),
                         len(cases), args.repeats)
        print(f"simulate_many, {threads} thread{'s' if threads > 1 else ''}: {rate:,.0f} shots/s "
              "(wall clock)")
    table = ghostball.TableState.from_string("1 0.028575 1 0 0.5 1.0 ")
    shot = (0.0, 0.0, 10.0, 90.0, 0.01)  # a tap: the engine's work is negligible
    n = 20000
    rate = best_rate(lambda: [ghostball.simulate(table, shot) for _ in range(n)], n, args.repeats)
    print(f"simulate() per call on a one-ball tap: {1e6 / rate:.2f} us")


if __name__ == "__main__":
    main()
