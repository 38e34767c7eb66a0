#!/usr/bin/env python3
"""Fails on any `#include "..."` that breaks the layer graph drawn in ARCHITECTURE.md.

The graph is the fenced ```layers block there: one line per unit, `unit: allowed units`. A
file belongs to the longest unit that prefixes its path; an include of a project header is
allowed when it names the file's own unit, or a unit that an allowed entry prefixes (`engine`
allows every engine/ unit). Headers outside the project (<...>, "Eigen/...") are not checked.
Usage: check_layers.py SOURCE_DIR"""
import pathlib
import re
import sys

root = pathlib.Path(sys.argv[1])
text = (root / "ARCHITECTURE.md").read_text()
block = re.search(r"```layers\n(.*?)```", text, re.S)
if not block:
    sys.exit("ARCHITECTURE.md: no ```layers block")
graph = {}
for number, line in enumerate(block.group(1).splitlines(), 1):
    line = line.split("#")[0].strip()
    if not line:
        continue
    unit, _, allowed = line.partition(":")
    graph[unit.strip()] = allowed.split()
units = sorted(graph, key=len, reverse=True)


def unit_of(path):
    for unit in units:
        if path == unit or path.startswith(unit + "/"):
            return unit
    return None


def covered(target, allowed):
    return any(target == a or target.startswith(a + "/") for a in allowed)


include = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)
violations, checked = [], 0
for source in sorted(p for p in root.rglob("*") if p.suffix in (".h", ".cc")):
    relative = source.relative_to(root).as_posix()
    if relative.startswith(("build", ".git")) or "/build" in relative:
        continue
    own = unit_of(relative)
    if own is None:
        continue
    for lineno, match in enumerate(include.finditer(source.read_text()), 1):
        target_path = match.group(1)
        target = unit_of(target_path)
        if target is None:
            continue  # not a project header (Eigen, fcl, ...)
        checked += 1
        if target == own or covered(target, graph[own]):
            continue
        line = source.read_text()[: match.start()].count("\n") + 1
        violations.append(f"{relative}:{line}: includes \"{target_path}\" ({target}), "
                          f"but {own} may include only {' '.join(graph[own]) or 'itself'}")
print("\n".join(violations))
print(f"{checked} project includes checked, {len(violations)} break the layers")
sys.exit(1 if violations else 0)
