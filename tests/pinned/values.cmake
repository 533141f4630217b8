# Pinned behaviour (issue 13), as Box2D pins its determinism hash and Stockfish its bench
# signature. Each value is one line: a change that alters behaviour on purpose updates that line
# and says why in its commit message; a refactor proves it changed nothing by leaving them be.

# `ghostball bench physics --repeats 1` with the fixtures: a hash of the final state of every
# shot of the physics.json, break, typical and oracle-finals workloads. (The oracle workload's
# final states are also checked against FastFiz's own, bit for bit, by the conformance test.)
set(GHOSTBALL_PINNED_BENCH_PHYSICS "caa5f53344a73d6")

# `ghostball bench planner` (tests/data/runout_positions.txt, noise x1, seed 1, no deadline):
# a hash of jpool's 100 decisions — parameters, called ball and pocket, cue placement,
# decision — the same at 1 and 4 planning threads.
set(GHOSTBALL_PINNED_PLANNER_DECISIONS "8ca3ac67cbd041f5")
