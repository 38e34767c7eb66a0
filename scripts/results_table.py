#!/usr/bin/env python3
"""Runs every world under worlds/ (headless, no render) and tabulates their metrics.json.

usage: scripts/results_table.py [--auvsim build/auvsim] [--out runs/results] [--update-readme]
                                [--only SUBSTRING] [--reuse]

The table lists, per world: controller, the MPC's solver (controller.mpc.solver), outcome
(expectations), tracking error (mean after the world's window), min hull clearance, collisions,
time to goal, MPC solve times, real-time factor, beside the paper's reported numbers where the
paper reports one.

A second table, "MPC vs GP-MPC on the same plant", puts each GP-MPC world beside its nominal-MPC
counterpart, from the same run directories: tracking error, min clearance, time to goal, median
solve ms and MPC failures/solves of both sides (plus the control steps the GP-MPC left to its
nominal fallback), the GP-MPC/MPC median solve ratio, the
horizon-end prediction error of both sides (RMS over all control steps of the 3-D distance
between plan.csv's last stage K at time t and trajectory.csv's position at t + K * control
period), and the paper's numbers where the MPC side is one of the paper's tracking worlds.
Pairing, from file names only: worlds/gp/NAME_gp_mpc.yaml and every variant
worlds/gp/NAME_gp_mpc_VARIANT.yaml are GP-MPC worlds; the counterpart of each is
worlds/gp/NAME_mpc.yaml if it exists, else worlds/paper/NAME.yaml; with neither, the row says
"no MPC counterpart". A pair is shown when both of its worlds were tabulated (so with --only,
both ids must contain the substring) and both runs have metrics.json.

With --update-readme the tables replace the blocks between the RESULTS and GP_RESULTS markers
in README.md (the script fails if either pair of markers is missing).
"""

import argparse
import bisect
import csv
import json
import math
import pathlib
import re
import subprocess
import sys

import yaml

ROOT = pathlib.Path(__file__).resolve().parent.parent
BEGIN = "<!-- RESULTS:BEGIN (scripts/results_table.py --update-readme) -->"
END = "<!-- RESULTS:END -->"
GP_BEGIN = "<!-- GP_RESULTS:BEGIN (scripts/results_table.py --update-readme) -->"
GP_END = "<!-- GP_RESULTS:END -->"

# worlds/gp/NAME_gp_mpc.yaml or worlds/gp/NAME_gp_mpc_VARIANT.yaml, as a world id.
GP_WORLD = re.compile(r"gp/(?P<name>[^/]+?)_gp_mpc(_[^/]+)?")
TIME_TOLERANCE_S = 1e-6  # matching plan.csv times to trajectory.csv times

# Liu et al. 2024, §4.1: mean tracking error after 20 s (spiral) and 50 s (sinusoid).
PAPER = {
    "paper/track_spiral": "MPC 0.227 m, GP-MPC 0.099 m",
    "paper/track_sinusoid": "MPC 0.577 m, GP-MPC 0.367 m",
    "paper/track_spiral_feasible": "(paper: 0.227 / 0.099 m on its spiral)",
    "paper/track_sinusoid_feasible": "(paper: 0.577 / 0.367 m on its sinusoid)",
}


def world_files():
    for path in sorted((ROOT / "worlds").rglob("*.yaml")):
        rel = path.relative_to(ROOT / "worlds")
        if "base" in rel.parts or "include" in rel.parts or path.name.endswith(".base.yaml"):
            continue
        yield rel.with_suffix("").as_posix(), path


def fmt(value, digits=3, unit=""):
    if value is None:
        return "–"
    return f"{value:.{digits}f}{unit}"


def tracking_mean(metrics):
    return metrics.get("tracking_error_m", {}).get("mean")


def solve_ms(metrics):
    return metrics.get("mpc", {}).get("solve_ms", {})


def failures(metrics):
    mpc = metrics.get("mpc", {})
    return f"{int(mpc['failures'])}/{int(mpc['solves'])}" if "solves" in mpc else "–"


def mpc_solver(run_dir):
    """controller.mpc.solver of the run's resolved world, or "–" for a controller without one."""
    resolved = yaml.safe_load((run_dir / "world.resolved.yaml").read_text())
    controller = resolved.get("controller", {})
    if controller.get("kind") not in ("mpc", "gp_mpc"):
        return "–"
    return controller.get("mpc", {}).get("solver", "–")


def row(world_id, metrics, exit_code, run_dir):
    solve = solve_ms(metrics)
    failed = [k for k, v in metrics.get("expectations", {}).items() if not v["ok"]]
    outcome = "ok" if exit_code == 0 else ("FAILED: " + ", ".join(failed) if failed else f"exit {exit_code}")
    solves = (f"{fmt(solve.get('median'), 1)} / {fmt(solve.get('p95'), 1)} / {fmt(solve.get('max'), 0)}"
              if solve else "–")
    return (f"| `{world_id}` | {metrics['controller']} | {mpc_solver(run_dir)} | {outcome} "
            f"| {fmt(tracking_mean(metrics))} "
            f"| {fmt(metrics.get('min_clearance_m'))} | {metrics.get('collisions', 0)} "
            f"| {fmt(metrics.get('time_to_goal_s'), 1)} | {solves} | {failures(metrics)} "
            f"| {fmt(metrics.get('real_time_factor'), 0)} | {PAPER.get(world_id, '')} |")


def mpc_counterpart(gp_world_id, world_ids):
    """The nominal-MPC world a GP-MPC world is compared with, or None (see the docstring)."""
    name = GP_WORLD.fullmatch(gp_world_id)["name"]
    return next((w for w in (f"gp/{name}_mpc", f"paper/{name}") if w in world_ids), None)


def gp_pairs(world_ids):
    """(GP-MPC world id, MPC counterpart id or None) for every GP-MPC world, in id order."""
    return [(w, mpc_counterpart(w, world_ids)) for w in sorted(world_ids) if GP_WORLD.fullmatch(w)]


def read_columns(path, columns):
    """The rows of a run CSV as tuples of floats, in the order of `columns`."""
    with path.open(newline="") as f:
        reader = csv.DictReader(f)
        missing = [c for c in columns if c not in (reader.fieldnames or [])]
        if missing:
            raise SystemExit(f"{path}: missing column(s) {', '.join(missing)}")
        return [tuple(float(r[c]) for c in columns) for r in reader]


def control_period(plan_times, plan_file):
    """The spacing of the distinct plan.csv times; fails if they are not evenly spaced."""
    times = sorted(set(plan_times))
    if len(times) < 2:
        return None
    period = (times[-1] - times[0]) / (len(times) - 1)
    if any(abs(b - a - period) > TIME_TOLERANCE_S for a, b in zip(times, times[1:])):
        raise SystemExit(f"{plan_file}: control steps are not evenly spaced")
    return period


def horizon_end_error(run_dir):
    """RMS over control steps of |plan stage K at t - true position at t + K * period| (m), with K
    the last plan stage; plan rows whose target time is past the end of the run are skipped."""
    plan_file, trajectory_file = run_dir / "plan.csv", run_dir / "trajectory.csv"
    plan = read_columns(plan_file, ("t", "stage", "x", "y", "z"))
    trajectory = read_columns(trajectory_file, ("t", "x", "y", "z"))
    period = control_period([r[0] for r in plan], plan_file)
    if period is None or not trajectory:
        return None
    last = max(r[1] for r in plan)
    times = [r[0] for r in trajectory]
    squares = []
    for t, stage, *planned in plan:
        target = t + last * period
        if stage != last or target > times[-1] + TIME_TOLERANCE_S:
            continue
        i = bisect.bisect_left(times, target - TIME_TOLERANCE_S)
        if i == len(times) or times[i] > target + TIME_TOLERANCE_S:
            raise SystemExit(f"{trajectory_file}: no row within {TIME_TOLERANCE_S} s of t = "
                             f"{target:.6f} (plan stage {last:.0f} at t = {t:.6f})")
        squares.append(math.dist(planned, trajectory[i][1:]) ** 2)
    return math.sqrt(sum(squares) / len(squares)) if squares else None


def nominal_steps(gp_metrics):
    """' (+N nominal)' when the GP-MPC's nominal fallback steered N control steps."""
    steps = int(gp_metrics.get("gp", {}).get("nominal_steps", 0))
    return f" (+{steps} nominal)" if steps else ""


def side_by_side(mpc_value, gp_value, digits):
    return f"{fmt(mpc_value, digits)} / {fmt(gp_value, digits)}"


def pair_row(gp_id, mpc_id, runs):
    """One row of the MPC vs GP-MPC table; runs maps world id -> (metrics, run directory)."""
    if mpc_id is None:
        return f"| `{gp_id}` vs – | no MPC counterpart | | | | | | | |"
    (mpc, mpc_dir), (gp, gp_dir) = runs[mpc_id], runs[gp_id]
    mpc_solve, gp_solve = solve_ms(mpc).get("median"), solve_ms(gp).get("median")
    ratio = gp_solve / mpc_solve if mpc_solve and gp_solve is not None else None
    cells = [
        f"`{gp_id}` vs `{mpc_id}`",
        side_by_side(tracking_mean(mpc), tracking_mean(gp), 4),
        side_by_side(mpc.get("min_clearance_m"), gp.get("min_clearance_m"), 3),
        side_by_side(mpc.get("time_to_goal_s"), gp.get("time_to_goal_s"), 1),
        side_by_side(mpc_solve, gp_solve, 1),
        f"{failures(mpc)} / {failures(gp)}{nominal_steps(gp)}",
        fmt(ratio, 2),
        side_by_side(horizon_end_error(mpc_dir), horizon_end_error(gp_dir), 3),
        PAPER.get(mpc_id, ""),
    ]
    return "| " + " | ".join(cells) + " |"


def pair_table(world_ids, runs, only):
    """The MPC vs GP-MPC table (markdown) of the pairs whose worlds are both in `runs`."""
    lines = [
        "| GP-MPC world vs MPC world | tracking error m, MPC / GP-MPC "
        "| min clearance m, MPC / GP-MPC | time to goal s, MPC / GP-MPC "
        "| solve ms median, MPC / GP-MPC | failed/solves, MPC / GP-MPC (+ steps on the nominal fallback) "
        "| solve median GP-MPC/MPC | horizon-end prediction error m, MPC / GP-MPC | paper |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for gp_id, mpc_id in gp_pairs(world_ids):
        if only not in gp_id:
            continue
        missing = [w for w in (gp_id, mpc_id) if w is not None and w not in runs]
        if missing:
            print(f"pair {gp_id} vs {mpc_id} left out: {', '.join(missing)} not tabulated "
                  "(no metrics.json, or filtered out by --only)", file=sys.stderr)
            continue
        lines.append(pair_row(gp_id, mpc_id, runs))
    return "\n".join(lines)


def replace_block(text, begin, end, table):
    """`text` with the lines between the markers `begin` and `end` replaced by `table`."""
    start, stop = text.find(begin), text.find(end)
    if start < 0 or stop < start:
        raise SystemExit(f"README.md has no block between the markers\n  {begin}\n  {end}\n"
                         "add them (in that order) where the table should go")
    return text[:start + len(begin)] + "\n" + table + "\n" + text[stop:]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--auvsim", default=str(ROOT / "build" / "auvsim"))
    parser.add_argument("--out", default=str(ROOT / "runs" / "results"))
    parser.add_argument("--update-readme", action="store_true")
    parser.add_argument("--only", default="")
    parser.add_argument("--reuse", action="store_true", help="tabulate existing runs, do not run")
    args = parser.parse_args()

    lines = [
        "| world | controller | solver | outcome | tracking error (m) | min clearance (m) "
        "| collisions | time to goal (s) | solve ms median / p95 / max | MPC failures "
        "| real-time factor | paper |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    world_ids = set()
    runs = {}  # world id -> (metrics, run directory), for the worlds tabulated
    for world_id, path in world_files():
        world_ids.add(world_id)
        if args.only not in world_id:
            continue
        out = pathlib.Path(args.out) / world_id
        exit_code = 0
        if not args.reuse:
            exit_code = subprocess.run([args.auvsim, "run", str(path), "--out", str(out),
                                        "--no-render", "--quiet"]).returncode
        metrics_file = out / "metrics.json"
        if not metrics_file.exists():
            lines.append(f"| `{world_id}` | – | – | no metrics (exit {exit_code}) | | | | | | | | |")
            continue
        metrics = json.loads(metrics_file.read_text())
        if args.reuse:
            exit_code = 0 if all(v["ok"] for v in metrics["expectations"].values()) else 1
        runs[world_id] = (metrics, out)
        lines.append(row(world_id, metrics, exit_code, out))
        print(lines[-1], file=sys.stderr)

    table = "\n".join(lines)
    gp_table = pair_table(world_ids, runs, args.only)
    if args.update_readme:
        readme = ROOT / "README.md"
        text = replace_block(readme.read_text(), BEGIN, END, table)
        readme.write_text(replace_block(text, GP_BEGIN, GP_END, gp_table))
    print(table)
    print()
    print("MPC vs GP-MPC on the same plant")
    print()
    print(gp_table)


if __name__ == "__main__":
    main()
