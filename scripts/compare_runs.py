#!/usr/bin/env python3
"""Compares trajectory.csv of every run under two run roots (made by scripts/run_all_worlds.sh),
cell by cell as text, so equal means byte-identical values. Prints the first difference of each
run that differs and "N of M identical".

--inputs-shifted compares the actuator input columns of NEW at row i with OLD's at row i + 1
(the last row with OLD's last): the one-time move of trajectory.csv to the (x_t, u_t) -> x_{t+1}
convention (row t holds the inputs applied from t on)."""
import argparse
import csv
import pathlib
import sys

INPUTS = {"thrust", "rudder", "stern", "tau_x", "tau_y", "tau_z", "tau_k", "tau_m", "tau_n"}

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("old", type=pathlib.Path)
parser.add_argument("new", type=pathlib.Path)
parser.add_argument("--inputs-shifted", action="store_true")
args = parser.parse_args()

runs = sorted(p.parent.relative_to(args.old) for p in args.old.rglob("trajectory.csv"))
identical = 0
for run in runs:
    old_file, new_file = args.old / run / "trajectory.csv", args.new / run / "trajectory.csv"
    if not new_file.exists():
        print(f"{run}: no trajectory.csv in {args.new}")
        continue
    old = list(csv.reader(old_file.open()))
    new = list(csv.reader(new_file.open()))
    if old[0] != new[0]:
        print(f"{run}: columns differ: {old[0]} vs {new[0]}")
        continue
    difference = None if len(old) == len(new) else f"{len(old) - 1} vs {len(new) - 1} rows"
    for row in range(1, min(len(old), len(new))):
        for column, name in enumerate(old[0]):
            shifted = args.inputs_shifted and name in INPUTS
            expected = old[min(row + 1, len(old) - 1)][column] if shifted else old[row][column]
            if new[row][column] != expected:
                difference = difference or (f"row {row} (t = {new[row][0]}) {name}: "
                                            f"{expected} vs {new[row][column]}")
    if difference:
        print(f"{run}: {difference}")
    else:
        identical += 1
print(f"{identical} of {len(runs)} identical")
sys.exit(0 if identical == len(runs) else 1)
