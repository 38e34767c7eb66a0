"""A user's own controller: a depth-and-heading PD steering a REMUS 100 to the goal of
worlds/paper/static_c.yaml with its obstacles taken out. Writes the standard run folder.

    PYTHONPATH=build/python python3 examples/python/pd_controller.py --out runs/pd
"""
import argparse
import math
import pathlib

import numpy as np

import auvsim

ROOT = pathlib.Path(__file__).resolve().parents[2]


def pd_controller(goal, thrust=3.0):
    def control(state, t, obstacles):
        x, y, z, phi, theta, psi, u, v, w, p, q, r = state
        bearing = math.atan2(goal[1] - y, goal[0] - x)
        heading_error = math.atan2(math.sin(bearing - psi), math.cos(bearing - psi))
        rudder = -(1.2 * heading_error - 0.8 * r)  # positive rudder turns to port
        pitch_wanted = np.clip(-0.3 * (goal[2] - z), -0.3, 0.3)
        stern = 1.5 * (theta - pitch_wanted) + 0.8 * q
        return np.array([thrust, rudder, stern])
    return control


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="runs/pd_controller")
    args = parser.parse_args()
    world = auvsim.load_world(ROOT / "worlds/paper/static_c.yaml",
                              {"obstacles": [], "controller.kind": "open_loop", "expect": {}})
    metrics = auvsim.run(world, controller=pd_controller(world.goal), out=args.out)
    print(f"goal reached: {metrics['goal_reached']} at t = {metrics.get('time_to_goal_s')} s, "
          f"final distance {metrics['final_goal_distance_m']:.2f} m; run folder {args.out}")
    if not metrics["goal_reached"]:
        raise SystemExit("the PD controller did not reach the goal")


if __name__ == "__main__":
    main()
