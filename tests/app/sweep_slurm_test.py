#!/usr/bin/env python3
"""`auvsim sweep --executor slurm` on the localhost cluster (scripts/slurm-local.sh up, ctest
fixture slurm/up):

1. a 24-run sweep through Slurm completes, its aggregation job writes results.csv, and that
   equals the local executor's apart from wall time;
2. scancel of one array task while it runs, then `sweep resume --executor slurm`, completes
   every run exactly once: runs finished before the resume are not run again (their commit
   marks keep their times), and the resubmission holds only the cancelled chunk.

    sweep_slurm_test.py AUVSIM_BINARY
"""

import csv
import json
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import time

# tests/app/data/noisy_turn.yaml, 4 s long.
TURN = (pathlib.Path(__file__).parent / "data" / "noisy_turn.yaml").read_text() + \
    "mission: {duration: 4}\n"

SWEEP_24 = """world: turn.yaml
replicates: 4
grid:
  environment.current.velocity[1]: [0, 0.1, 0.2]
  mission.duration: [3, 4]
"""

# Slow enough runs (2 kHz physics, 12 s) that a task can be cancelled while it runs.
SWEEP_SLOW = """world: turn.yaml
replicates: 12
set: {physics.rate: 2000, mission.duration: 12}
"""

WALL_COLUMNS = {"wall_time_s", "real_time_factor"}
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


def auvsim(binary, *args, cwd):
    result = subprocess.run([binary, *args], cwd=cwd, capture_output=True, text=True)
    return result.returncode, result.stdout + result.stderr


def wait_for(predicate, timeout, what):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if predicate():
            return True
        time.sleep(0.1)
    failures.append(f"timed out after {timeout} s waiting for {what}")
    print("FAIL: timed out waiting for", what)
    return False


def queue_empty(job_ids):
    out = subprocess.run(["squeue", "--noheader", "--jobs=" + ",".join(job_ids)],
                         capture_output=True, text=True).stdout
    return out.strip() == ""


def results_without_wall_time(path):
    rows = list(csv.DictReader(open(path, newline="")))
    return [{k: v for k, v in row.items() if k not in WALL_COLUMNS} for row in rows]


def jobs_of(sweep_dir):
    return json.loads((sweep_dir / "slurm" / "jobs.json").read_text())


def test_slurm_equals_local(binary, work):
    (work / "s.yaml").write_text(SWEEP_24)
    code, out = auvsim(binary, "sweep", "s.yaml", "--out", "slurm", "--executor", "slurm",
                       "--chunk-size", "5", cwd=work)
    check(code == 0, f"slurm sweep submission exit {code}: {out}")
    jobs = jobs_of(work / "slurm")[-1]
    check(jobs["tasks"] == [0, 1, 2, 3, 4], f"24 runs in chunks of 5 are tasks 0-4: {jobs}")
    wait_for(lambda: queue_empty([jobs["array_job"], jobs["report_job"]]), 180,
             "the array and report jobs")
    check((work / "slurm" / "results.csv").exists(), "the aggregation job wrote results.csv")
    code, out = auvsim(binary, "sweep", "status", "slurm", cwd=work)
    check("24 succeeded, 0 failed, 0 running, 0 pending" in out, f"status after slurm: {out}")
    code, out = auvsim(binary, "sweep", "s.yaml", "--out", "local", "--quiet", cwd=work)
    check(code == 0, f"local sweep exit {code}: {out}")
    auvsim(binary, "sweep", "report", "local", "--quiet", cwd=work)
    slurm_rows = results_without_wall_time(work / "slurm" / "results.csv")
    local_rows = results_without_wall_time(work / "local" / "results.csv")
    check(len(slurm_rows) == 24, f"24 result rows, got {len(slurm_rows)}")
    check(slurm_rows == local_rows, "slurm and local results.csv differ beyond wall time")
    for run in (work / "local" / "runs").iterdir():
        if run.is_dir():
            same = (run / "trajectory.csv").read_bytes() == \
                   (work / "slurm" / "runs" / run.name / "trajectory.csv").read_bytes()
            check(same, f"trajectory of run {run.name} differs between executors")


def test_scancel_then_resume(binary, work):
    (work / "slow.yaml").write_text(SWEEP_SLOW)
    # Tasks of 3 runs, one at a time, so task 1 can be caught running.
    code, out = auvsim(binary, "sweep", "slow.yaml", "--out", "cancel", "--executor", "slurm",
                       "--chunk-size", "3", "--max-parallel", "1", cwd=work)
    check(code == 0, f"submission exit {code}: {out}")
    first = jobs_of(work / "cancel")[-1]
    runs = work / "cancel" / "runs"
    if wait_for(lambda: (runs / "0003" / "world.resolved.yaml").exists(), 180,
                "task 1 to start its first run"):
        subprocess.run(["scancel", f"{first['array_job']}_1"], check=True)
    wait_for(lambda: queue_empty([first["array_job"], first["report_job"]]), 240,
             "the first submission to end")
    done_before = {}
    for run in sorted(p for p in runs.iterdir() if p.is_dir()):
        metrics = run / "metrics.json"
        if metrics.exists() and json.loads(metrics.read_text())["stop_reason"] != "interrupted":
            done_before[run.name] = metrics.stat().st_mtime_ns
    check(len(done_before) < 12, f"the cancelled task left runs undone: {sorted(done_before)}")
    check(all(f"{i:04d}" in done_before for i in (0, 1, 2, 6, 7, 8, 9, 10, 11)),
          f"the other tasks completed their runs: {sorted(done_before)}")

    code, out = auvsim(binary, "sweep", "resume", "cancel", "--executor", "slurm", cwd=work)
    check(code == 0, f"resume exit {code}: {out}")
    second = jobs_of(work / "cancel")[-1]
    check(second["tasks"] == [1], f"resume resubmits only the cancelled chunk: {second}")
    wait_for(lambda: queue_empty([second["array_job"], second["report_job"]]), 240,
             "the resubmission to end")
    code, out = auvsim(binary, "sweep", "status", "cancel", cwd=work)
    check("12 succeeded, 0 failed, 0 running, 0 pending" in out, f"status after resume: {out}")
    for name, mtime in done_before.items():
        check((runs / name / "metrics.json").stat().st_mtime_ns == mtime,
              f"run {name} ran again after resume")
    code, out = auvsim(binary, "sweep", "resume", "cancel", "--executor", "slurm", cwd=work)
    check("nothing to submit" in out, f"a complete sweep submits nothing: {out}")


def main():
    binary = os.path.abspath(sys.argv[1])
    if shutil.which("sbatch") is None:
        print("FAIL: sbatch not found (install slurm-wlm: scripts/install-deps.sh)")
        return 1
    work = pathlib.Path(tempfile.mkdtemp(prefix="auvsim_slurm_"))
    (work / "turn.yaml").write_text(TURN)
    try:
        test_slurm_equals_local(binary, work)
        test_scancel_then_resume(binary, work)
    finally:
        if not failures:
            shutil.rmtree(work, ignore_errors=True)
        else:
            print("kept", work)
    print("ok" if not failures else f"{len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
