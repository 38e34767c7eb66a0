#!/usr/bin/env python3
"""The closed-loop soak in CI: 20 of bench/soak_random_worlds.yaml's random worlds (MPC only,
so it stays short), run with `auvsim sweep`. Every run must end with a complete metrics.json
(completed, or failed with its reason: a fault names what went wrong), none may be left
without one (a crash or hang), and no value in any metrics.json may be NaN or infinite.

    soak_sweep_test.py AUVSIM_BINARY
"""

import json
import math
import pathlib
import shutil
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[2]


def numbers(value):
    if isinstance(value, dict):
        for v in value.values():
            yield from numbers(v)
    elif isinstance(value, list):
        for v in value:
            yield from numbers(v)
    elif isinstance(value, float):
        yield value


def main():
    binary = sys.argv[1]
    text = (ROOT / "bench" / "soak_random_worlds.yaml").read_text()
    assert "samples: 200" in text and "controller.kind: {choice: [mpc, gp_mpc]}" in text
    text = text.replace("samples: 200", "samples: 20")
    text = text.replace("controller.kind: {choice: [mpc, gp_mpc]}", "controller.kind: {choice: [mpc]}")
    # The sweep's world path is relative to its file: make it absolute, so that the copy lives in
    # the test's own folder and a killed test leaves nothing in the source tree.
    world_line = "world: ../worlds/paper/static_c.yaml"
    assert world_line in text
    text = text.replace(world_line, f"world: {ROOT / 'worlds/paper/static_c.yaml'}")
    work = pathlib.Path(tempfile.mkdtemp(prefix="auvsim_soak_"))
    sweep = work / "soak.yaml"
    sweep.write_text(text)
    failures = []
    try:
        result = subprocess.run([binary, "sweep", str(sweep), "--out", str(work / "out"), "--quiet"],
                                capture_output=True, text=True, timeout=900)
        if result.returncode not in (0, 1):
            failures.append(f"sweep exit {result.returncode}: {result.stdout}{result.stderr}")
        runs = sorted(p for p in (work / "out" / "runs").iterdir() if p.is_dir())
        if len(runs) != 20:
            failures.append(f"expected 20 run folders, got {len(runs)}")
        for run in runs:
            metrics_file = run / "metrics.json"
            if not metrics_file.exists():
                log = (work / "out" / "logs" / f"{run.name}.log").read_text()
                failures.append(f"run {run.name} left no metrics.json: {log[-500:]}")
                continue
            metrics = json.loads(metrics_file.read_text())
            if metrics["stop_reason"] == "fault" and not metrics.get("fault", {}).get("what"):
                failures.append(f"run {run.name} faulted without a reason")
            bad = [v for v in numbers(metrics) if not math.isfinite(v)]
            if bad:
                failures.append(f"run {run.name}: non-finite values in metrics.json: {bad}")
        status = subprocess.run([binary, "sweep", "status", str(work / "out")],
                                capture_output=True, text=True).stdout
        print(status)
        if " 0 pending" not in status:
            failures.append(f"runs left pending: {status}")
    finally:
        if not failures:
            shutil.rmtree(work, ignore_errors=True)
    for f in failures:
        print("FAIL:", f)
    print("ok" if not failures else f"{len(failures)} failure(s), kept {work}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
