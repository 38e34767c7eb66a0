#!/usr/bin/env python3
"""Closed-loop quality of the MPC's two solvers on the same worlds (issue 14, item 3).

usage: scripts/solver_quality_table.py [--auvsim build/auvsim] [--out runs/solver_quality]
                                       [--worlds paper showcase] [--only SUBSTRING] [--reuse]
                                       [--jobs 2] [--update-readme] [--linear-solvers]

Runs every world under worlds/<dir>/ for each --worlds dir (every paper and showcase world is an
MPC world; headless, no render) twice: controller.mpc.solver=ipopt into OUT/ipopt/<world id>,
sqp_rti into OUT/sqp_rti/<world id>. Prints one markdown row per world: collisions, goal
reached, min hull clearance, time to goal and mean tracking error of both solvers, and the
sqp_rti / ipopt ratios; a ratio outside [0.9, 1.1] is marked "!". A figure a world does not
have (no obstacles, no goal, no reference) is "-".

--linear-solvers compares Ipopt's two linear solvers instead
(controller.mpc.ipopt.linear_solver=mumps into OUT/mumps/<world id>, ldlt into OUT/ldlt/...).

--reuse keeps a run whose metrics.json exists. With --update-readme the table replaces the
block between the SOLVER_QUALITY markers in README.md (the script fails if they are missing).
"""

import argparse
import concurrent.futures
import json
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
BEGIN = "<!-- SOLVER_QUALITY:BEGIN (scripts/solver_quality_table.py --update-readme) -->"
END = "<!-- SOLVER_QUALITY:END -->"
# What is compared: the key set, its reference value and the alternative.
SOLVER_AXIS = ("controller.mpc.solver", ("ipopt", "sqp_rti"))
LINEAR_SOLVER_AXIS = ("controller.mpc.ipopt.linear_solver", ("mumps", "ldlt"))
TOLERANCE = 0.10  # issue 14: clearance and goal time within 10 % of Ipopt's


def world_ids(dirs, only):
    for d in dirs:
        for path in sorted((ROOT / "worlds" / d).glob("*.yaml")):
            if path.name.endswith(".base.yaml"):
                continue
            wid = f"{d}/{path.stem}"
            if only is None or only in wid:
                yield wid


def run(auvsim, wid, key, solver, out, reuse):
    folder = out / solver / wid
    metrics = folder / "metrics.json"
    if reuse and metrics.exists():
        return folder
    folder.parent.mkdir(parents=True, exist_ok=True)
    cmd = [auvsim, "run", str(ROOT / "worlds" / f"{wid}.yaml"), "--out", str(folder),
           "--no-render", "--quiet", "--set", f"{key}={solver}"]
    subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False)
    return folder


def load(folder):
    path = folder / "metrics.json"
    if not path.exists():
        return None
    return json.loads(path.read_text())


def fmt(v, digits=3):
    return "-" if v is None else f"{v:.{digits}f}"


def ratio(a, b):
    if a is None or b is None or b == 0:
        return "-"
    r = a / b
    mark = "" if abs(r - 1.0) <= TOLERANCE else " !"
    return f"{r:.2f}{mark}"


def goal_cell(m):
    g = m.get("goal_reached")
    return "-" if g is None else ("yes" if g else "no")


def table(rows, names):
    pair = f"{names[0]} / {names[1]}"
    head = (f"| world | collisions {pair} | goal {pair} | min clearance m {pair} | ratio | "
            f"goal time s {pair} | ratio | tracking error m {pair} | ratio |")
    lines = [head, "|---|---|---|---|---|---|---|---|---|"]
    for wid, mi, ms in rows:
        if mi is None or ms is None:
            lines.append(f"| `{wid}` | run failed: {names[0] if mi is None else names[1]} "
                         "| | | | | | | |")
            continue
        ci, cs = mi.get("min_clearance_m"), ms.get("min_clearance_m")
        ti, ts = mi.get("time_to_goal_s"), ms.get("time_to_goal_s")
        ei, es = mi["tracking_error_m"]["mean"], ms["tracking_error_m"]["mean"]
        lines.append(
            f"| `{wid}` | {mi['collisions']} / {ms['collisions']} | "
            f"{goal_cell(mi)} / {goal_cell(ms)} | {fmt(ci)} / {fmt(cs)} | {ratio(cs, ci)} | "
            f"{fmt(ti, 1)} / {fmt(ts, 1)} | {ratio(ts, ti)} | {fmt(ei)} / {fmt(es)} | "
            f"{ratio(es, ei)} |")
    return "\n".join(lines)


def update_readme(text_table):
    readme = ROOT / "README.md"
    text = readme.read_text()
    if BEGIN not in text or END not in text:
        sys.exit(f"README.md: markers {BEGIN!r} / {END!r} not found")
    head, rest = text.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    readme.write_text(head + BEGIN + "\n" + text_table + "\n" + END + tail)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--auvsim", default=str(ROOT / "build" / "auvsim"))
    ap.add_argument("--out", default=str(ROOT / "runs" / "solver_quality"))
    ap.add_argument("--worlds", nargs="+", default=["paper", "showcase"])
    ap.add_argument("--only")
    ap.add_argument("--reuse", action="store_true")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--update-readme", action="store_true")
    ap.add_argument("--linear-solvers", action="store_true")
    args = ap.parse_args()
    key, names = LINEAR_SOLVER_AXIS if args.linear_solvers else SOLVER_AXIS
    if args.update_readme and args.linear_solvers:
        sys.exit("--update-readme holds the solver table only")
    out = pathlib.Path(args.out).resolve()
    auvsim = str(pathlib.Path(args.auvsim).resolve())
    wids = list(world_ids(args.worlds, args.only))
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = [pool.submit(run, auvsim, w, key, s, out, args.reuse) for w in wids
                   for s in names]
        for f in futures:
            f.result()
    rows = [(w, load(out / names[0] / w), load(out / names[1] / w)) for w in wids]
    text = table(rows, names)
    print(text)
    if args.update_readme:
        update_readme(text)


if __name__ == "__main__":
    main()
