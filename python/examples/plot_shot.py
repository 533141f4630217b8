"""A shot's trajectories over the pixel-rating heat map, as a PNG (matplotlib, no display).

    PYTHONPATH=build/release/python /usr/bin/python3 python/examples/plot_shot.py [--seed 7] \
        [--out shot.png]

It racks, breaks with jpool's stored break, then plans jpool's next shot for the player to move
and draws: the heat map (the easiest direct pot's margin from each cue-ball cell), every ball's
path during that shot, and the balls where they started.
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import numpy as np  # noqa: E402

import ghostball  # noqa: E402

def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, default=7)
    ap.add_argument("--out", default="shot.png")
    args = ap.parse_args()
    state = ghostball.GameState.rack("eight", seed=args.seed)
    while not state.terminal and state.turn_type_name == "TT_BREAK" or not state.shot_required:
        shot, _ = ghostball.plan(state, noise=1.0, seed=args.seed)
        state = ghostball.execute_shot(state, shot, noise=1.0, seed=args.seed).state
    shot, plan = ghostball.plan(state, noise=1.0, seed=args.seed, time_budget=2)
    margins, extent = ghostball.pixel_rating(state, cell=0.02)
    fig, ax = plt.subplots(figsize=(4, 8))
    ax.set_facecolor("#0f6b3a")
    # Cells touching a ball see huge windows; scale to the open cloth's range.
    heat = ax.imshow(margins, origin="lower", extent=extent, cmap="magma", alpha=0.8,
                     vmin=0, vmax=float(np.nanpercentile(margins, 98)))
    fig.colorbar(heat, ax=ax, label="easiest pot's margin (degrees)")
    _, positions, _ = ghostball.trajectory(state.table, shot)
    for k, ball in enumerate(state.table.balls):
        colour = ghostball.svg.ball_colour(int(ball["id"]))
        ax.plot(positions[:, k, 0], positions[:, k, 1], color=colour, lw=1.2)
        if 1 <= ball["state"] <= 4:  # stripes: white with a band of their colour as the rim
            stripe = ball["id"] >= 9
            ax.add_patch(plt.Circle((ball["x"], ball["y"]), 0.028575,
                                    fc=ghostball.svg.ball_colour(0) if stripe else colour,
                                    ec=colour if stripe else "k", lw=2.0 if stripe else 0.4))
    ax.set(xlim=(0, 1.116), ylim=(0, 2.236), aspect="equal", xlabel="x (m)", ylabel="y (m)",
           title=f"jpool: {plan['kind']}, ball {shot.ball}, est. success {plan['success']:.2f}")
    fig.savefig(args.out, dpi=100, bbox_inches="tight")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
