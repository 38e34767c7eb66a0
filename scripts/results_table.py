#!/usr/bin/env python3
"""Runs every world under worlds/ (headless, no render) and tabulates their metrics.json.

usage: scripts/results_table.py [--auvsim build/auvsim] [--out runs/results] [--update-readme]
                                [--only SUBSTRING] [--reuse]

The table lists, per world: controller, outcome (expectations), tracking error (mean after the
world's window), min hull clearance, collisions, time to goal, MPC solve times, real-time factor,
beside the paper's reported numbers where the paper reports one. With --update-readme the table
replaces the block between the RESULTS markers in README.md.
"""

import argparse
import json
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
BEGIN = "<!-- RESULTS:BEGIN (scripts/results_table.py --update-readme) -->"
END = "<!-- RESULTS:END -->"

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


def row(world_id, metrics, exit_code):
    mpc = metrics.get("mpc", {})
    solve = mpc.get("solve_ms", {})
    tracking = metrics.get("tracking_error_m", {})
    failed = [k for k, v in metrics.get("expectations", {}).items() if not v["ok"]]
    outcome = "ok" if exit_code == 0 else ("FAILED: " + ", ".join(failed) if failed else f"exit {exit_code}")
    solves = (f"{fmt(solve.get('median'), 1)} / {fmt(solve.get('p95'), 1)} / {fmt(solve.get('max'), 0)}"
              if solve else "–")
    failures = f"{int(mpc['failures'])}/{int(mpc['solves'])}" if "solves" in mpc else "–"
    return (f"| `{world_id}` | {metrics['controller']} | {outcome} | {fmt(tracking.get('mean'))} "
            f"| {fmt(metrics.get('min_clearance_m'))} | {metrics.get('collisions', 0)} "
            f"| {fmt(metrics.get('time_to_goal_s'), 1)} | {solves} | {failures} "
            f"| {fmt(metrics.get('real_time_factor'), 0)} | {PAPER.get(world_id, '')} |")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--auvsim", default=str(ROOT / "build" / "auvsim"))
    parser.add_argument("--out", default=str(ROOT / "runs" / "results"))
    parser.add_argument("--update-readme", action="store_true")
    parser.add_argument("--only", default="")
    parser.add_argument("--reuse", action="store_true", help="tabulate existing runs, do not run")
    args = parser.parse_args()

    lines = [
        "| world | controller | outcome | tracking error (m) | min clearance (m) | collisions "
        "| time to goal (s) | solve ms median / p95 / max | MPC failures | real-time factor | paper |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for world_id, path in world_files():
        if args.only not in world_id:
            continue
        out = pathlib.Path(args.out) / world_id
        exit_code = 0
        if not args.reuse:
            exit_code = subprocess.run([args.auvsim, "run", str(path), "--out", str(out),
                                        "--no-render", "--quiet"]).returncode
        metrics_file = out / "metrics.json"
        if not metrics_file.exists():
            lines.append(f"| `{world_id}` | – | no metrics (exit {exit_code}) | | | | | | | | |")
            continue
        metrics = json.loads(metrics_file.read_text())
        if args.reuse:
            exit_code = 0 if all(v["ok"] for v in metrics["expectations"].values()) else 1
        lines.append(row(world_id, metrics, exit_code))
        print(lines[-1], file=sys.stderr)

    table = "\n".join(lines)
    if args.update_readme:
        readme = ROOT / "README.md"
        text = readme.read_text()
        start, end = text.index(BEGIN) + len(BEGIN), text.index(END)
        readme.write_text(text[:start] + "\n" + table + "\n" + text[end:])
    print(table)


if __name__ == "__main__":
    main()
