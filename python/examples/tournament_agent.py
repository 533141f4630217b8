"""A tournament agent in 40 lines: pots the first ball ghostball.simulate says will drop.

    PYTHONPATH=build/release/python /usr/bin/python3 python/examples/tournament_agent.py \
        --port 4590 --name pyagent --password s3cret [--games N]
"""
import argparse, math
import ghostball
from ghostball.client import Agent, play

R, W, L = 0.028575, 1.116, 2.236
POCKETS = [(0, 0), (0, L / 2), (0, L), (W, L), (W, L / 2), (W, 0)]  # SW W NW NE E SE

class GhostBallAgent(Agent):
    def decide(self, state, noise):
        if not state.shot_required:
            return ghostball.Shot(decision=1)  # keep shooting: answers every decision turn
        balls = {int(b["id"]): (float(b["x"]), float(b["y"])) for b in state.table.balls if 1 <= b["state"] <= 4}
        cue = (0.558, 1.8) if state.position_required or 0 not in balls else balls[0]
        if state.turn_type_name == "TT_BREAK":
            return ghostball.Shot(theta=5, phi=270, v=6, cue_x=cue[0], cue_y=cue[1])
        mine = range(1, 8) if state.solids else range(9, 16)
        targets = ([state.lowest_ball] if state.game == "nine" else
                   [i for i in balls if i not in (0, 8) and (state.open_table or i in mine)] or [8])
        for ball in targets:
            for pocket, (px, py) in enumerate(POCKETS):
                bx, by = balls[ball]
                d = math.hypot(px - bx, py - by)
                gx, gy = bx - 2 * R * (px - bx) / d, by - 2 * R * (py - by) / d
                phi = math.degrees(math.atan2(gy - cue[1], gx - cue[0])) % 360
                shot = ghostball.Shot(theta=10, phi=phi, v=2.5, cue_x=cue[0], cue_y=cue[1], ball=ball, pocket=pocket)
                report = ghostball.execute_shot(state, shot)  # no noise: the intended outcome
                if report.result == "SR_OK" and not report.foul and ball in report.pocketed:
                    return shot
        return ghostball.Shot(theta=10, phi=270, v=3, cue_x=cue[0], cue_y=cue[1])  # no pot found

if __name__ == "__main__":
    ap = argparse.ArgumentParser(description="A Python agent for ghostball-server")
    for flag, default in (("--host", "127.0.0.1"), ("--port", 4590), ("--name", "pyagent"), ("--password", None), ("--games", None)):
        ap.add_argument(flag, default=default, required=default is None and flag == "--password")
    a = ap.parse_args()
    print(play(GhostBallAgent(), a.host, int(a.port), a.name, a.password, games=int(a.games) if a.games else None))
