"""The built-in MPC against a user's PD controller on the same world (worlds/paper/static_c:
three cylinders between start and goal), with the project's comparison plots (PLplot).

    PYTHONPATH=build/python python3 examples/python/mpc_vs_pd.py --out runs/mpc_vs_pd
"""
import argparse
import pathlib

import auvsim
from pd_controller import pd_controller

ROOT = pathlib.Path(__file__).resolve().parents[2]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="runs/mpc_vs_pd")
    args = parser.parse_args()
    out = pathlib.Path(args.out)
    world = auvsim.load_world(ROOT / "worlds/paper/static_c.yaml")

    results = {
        "mpc": auvsim.run(world, out=out / "mpc"),
        # the PD knows nothing of the obstacles: it heads straight for the goal
        "pd": auvsim.run(world, controller=pd_controller(world.goal), out=out / "pd"),
    }
    files = auvsim.plot_runs([out / "mpc", out / "pd"], out / "compare")
    print(f"{'':4} {'goal':>5} {'time to goal s':>15} {'min clearance m':>16} {'collisions':>10}")
    for name, m in results.items():
        print(f"{name:4} {str(m['goal_reached']):>5} {m.get('time_to_goal_s') or float('nan'):15.1f} "
              f"{m['min_clearance_m']:16.3f} {m['collisions']:10d}")
    print(f"{len(files)} comparison plot files in {out / 'compare'}")
    assert results["mpc"]["collisions"] == 0 and results["mpc"]["goal_reached"]
    assert any(f.suffix == ".png" for f in map(pathlib.Path, files))


if __name__ == "__main__":
    main()
