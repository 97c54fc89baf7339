#!/usr/bin/env bash
# Start-up of the gaitkin command (docs/performance.md, "Start-up of the gaitkin command"): the
# whole-process wall time of `/bin/true`, `gaitkin version` and `gaitkin info` on the bundled
# Movement_trial.c3d, in interleaved rounds (each round runs every program N times as fresh
# processes: benchmarks/exec_time.cpp), so a busy minute disturbs all of them alike.
#
#   bash scripts/bench_startup.sh [ROUNDS=5] [N=60] [OTHER_GAITKIN...]
#
# Builds the command in build/bench (Release, -O3) first; any further gaitkin executables given
# (a build of another commit, say) are measured in the same rounds, as the baseline.
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=${1:-5} n=${2:-60}
shift $(($# < 2 ? $# : 2))
bash scripts/deps.sh >/dev/null
cmake -S . -B build/bench -G Ninja -DCMAKE_BUILD_TYPE=Release -DGAITKIN_BUILD_BENCHMARKS=ON >/dev/null
cmake --build build/bench --target gaitkin_cli >/dev/null
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
c++ -O2 -o "$work/exec_time" benchmarks/exec_time.cpp
trial=$(pwd)/tests/data/vicon-pig/Movement_trial.c3d
builds=("$(pwd)/build/bench/examples/cli/gaitkin" "$@")
echo "$(date -u '+%F %H:%M UTC'), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
for ((r = 1; r <= rounds; ++r)); do
  echo "round $r"
  printf '  %-60s %s\n' /bin/true "$("$work/exec_time" "$n" /bin/true)"
  for gk in "${builds[@]}"; do
    printf '  %-60s %s\n' "$gk version" "$("$work/exec_time" "$n" "$gk" version)"
    printf '  %-60s %s\n' "$gk info" "$("$work/exec_time" "$n" "$gk" info "$trial")"
  done
done
