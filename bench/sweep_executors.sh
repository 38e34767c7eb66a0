#!/usr/bin/env bash
# Sweep executor figures (docs/sweeps.md), wall times of the real thing:
#   1. local executor: 24 runs of the paper's static_c (MPC), 40 s simulated each, with -j 1
#      (one after another) and -j $(nproc); the speed-up is the throughput ratio (goal >= 1.8x
#      on 2 cores); next to it, the machine's own ceiling for two processes: two 12-run -j 1
#      sweeps started at once (no executor between them), whose speed-up over -j 1 the executor
#      can at best match (on a virtual machine it varies with the host's load);
#   2. Slurm: the same 24 runs through `--executor slurm` on the localhost cluster
#      (scripts/slurm-local.sh up), chunks of 12 runs, two tasks at once; the overhead per run
#      is (slurm wall - local -j N wall) / 24, submission to the report job's end (goal <= 0.5 s).
# Medians over REPEAT repetitions (default 3). States the load average before and after.
#   bench/sweep_executors.sh [AUVSIM_BINARY]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
binary=$(realpath "${1:-$root/build/auvsim}")
repeat=${REPEAT:-3}
jobs=$(nproc)
work=$(mktemp -d /tmp/auvsim_sweep_bench.XXXXXX)
trap 'rm -rf "$work"' EXIT
cat > "$work/s.yaml" <<YAML
world: $root/worlds/paper/static_c.yaml
replicates: 24
set: {mission.duration: 40, noise.measurement_variance: 1.0e-5}
YAML
sed 's/^replicates: 24$/replicates: 12/' "$work/s.yaml" > "$work/half.yaml"

now() { date +%s.%N; }
median() { sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }

echo "load before: $(cut -d' ' -f1-3 /proc/loadavg), $jobs cores"
serial=() parallel=() halves=() slurm=()
for i in $(seq "$repeat"); do
  t0=$(now); "$binary" sweep "$work/s.yaml" --out "$work/serial$i" -j 1 --quiet || true; t1=$(now)
  serial+=("$(echo "$t1 - $t0" | bc)")
  t0=$(now); "$binary" sweep "$work/s.yaml" --out "$work/parallel$i" -j "$jobs" --quiet || true; t1=$(now)
  parallel+=("$(echo "$t1 - $t0" | bc)")
  t0=$(now)
  "$binary" sweep "$work/half.yaml" --out "$work/half_a$i" -j 1 --quiet &
  "$binary" sweep "$work/half.yaml" --out "$work/half_b$i" -j 1 --quiet || true
  wait || true
  t1=$(now)
  halves+=("$(echo "$t1 - $t0" | bc)")
  if command -v sbatch >/dev/null && "$root/scripts/slurm-local.sh" up >/dev/null; then
    export SLURM_CONF=${AUVSIM_SLURM_DIR:-/tmp/auvsim-slurm}/slurm.conf
    t0=$(now)
    "$binary" sweep "$work/s.yaml" --out "$work/slurm$i" --executor slurm --chunk-size 12 \
      --max-parallel "$jobs" --quiet 2>/dev/null
    report_job=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))[-1]['report_job'])" \
      "$work/slurm$i/slurm/jobs.json")
    while squeue --noheader --jobs="$report_job" 2>/dev/null | grep -q .; do sleep 0.2; done
    t1=$(now)
    slurm+=("$(echo "$t1 - $t0" | bc)")
  fi
done
s=$(printf '%s\n' "${serial[@]}" | median)
p=$(printf '%s\n' "${parallel[@]}" | median)
echo "local -j 1:       median $s s for 24 runs (${serial[*]})"
echo "local -j $jobs:       median $p s (${parallel[*]})"
echo "speed-up:         $(echo "scale=2; $s / $p" | bc)x"
h=$(printf '%s\n' "${halves[@]}" | median)
echo "two -j 1 halves:  median $h s (${halves[*]}): the machine's two-process ceiling $(echo "scale=2; $s / $h" | bc)x"
if [ ${#slurm[@]} -gt 0 ]; then
  q=$(printf '%s\n' "${slurm[@]}" | median)
  echo "slurm (2 tasks):  median $q s, submission to report job end (${slurm[*]})"
  echo "overhead per run: $(echo "scale=3; ($q - $p) / 24" | bc) s"
fi
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
