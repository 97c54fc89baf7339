#!/usr/bin/env bash
# Report speed (docs/performance.md, "Clinical report"): `gaitkin report` of 10 trials (copies of
# the bundled Movement_trial) with norms, Plug-in-Gait included, on one core, against the same
# trials' Plug-in-Gait alone (`gaitkin angles`, one process each) in the same run.
#
#   bash scripts/bench_report.sh [TRIALS=10]
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:-10}
bash scripts/deps.sh >/dev/null
cmake -S . -B build/bench -G Ninja -DCMAKE_BUILD_TYPE=Release -DGAITKIN_BUILD_BENCHMARKS=ON >/dev/null
cmake --build build/bench --target gaitkin_cli >/dev/null
gk=$(pwd)/build/bench/examples/cli/gaitkin
data=$(pwd)/tests/data/vicon-pig
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
s3=tests/data/c3d-formats/sample_03
"$gk" norms build "$s3/gait-pig-nz.c3d" "$s3/gait-pig.c3d" -o "$work/norms.json" 2>/dev/null
trials=()
for i in $(seq "$n"); do cp "$data/Movement_trial.c3d" "$work/t$i.c3d"; trials+=("$work/t$i.c3d"); done
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'); one core used"
best=999
for k in 1 2 3; do
  t0=$(date +%s.%N)
  taskset -c 0 "$gk" report "${trials[@]}" --subject "$data/Test.vsk" --norms "$work/norms.json" \
    -o "$work/report.html" 2>/dev/null
  t1=$(date +%s.%N)
  best=$(python3 -c "print(min($best, $t1 - $t0))")
done
echo "gaitkin report, $n trials: best of 3 $best s ($(du -h "$work/report.html" | cut -f1) of HTML)"
t0=$(date +%s.%N)
for t in "${trials[@]}"; do
  taskset -c 0 "$gk" angles "$t" --subject "$data/Test.vsk" -o "$t.csv" 2>/dev/null
done
t1=$(date +%s.%N)
python3 -c "print(f'gaitkin angles, one process per trial, $n trials: {$t1 - $t0:.3f} s')"
