#!/usr/bin/env bash
# Compile cost of every public header on its own: g++ -O2 -fsyntax-only on a translation unit
# that includes only that header (the measure of docs/performance.md, "Header compile cost").
# Prints a Markdown table: header, CPU seconds (user + system, best of RUNS: less disturbed by
# other work on the machine than wall time), peak memory (MB).
# usage: scripts/header_times.sh [RUNS]   (default 1; run on a quiet machine)
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-1}
cxx=${CXX:-g++}
flags=(-std=c++17 -O2 -fsyntax-only -Iinclude -isystem /usr/include/eigen3)
ceres_flags=(-isystem /usr/include/ceres -DGLOG_CUSTOM_PREFIX_SUPPORT)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf '| header | CPU s | MB |\n|---|---:|---:|\n'
baseline() {
  printf '#include <Eigen/Core>\n' >"$tmp/tu.cpp"
  /usr/bin/time -f '%U %S %M' -o "$tmp/t" "$cxx" "${flags[@]}" "$tmp/tu.cpp"
  read -r u y kb <"$tmp/t"
  s=$(awk "BEGIN{print $u + $y}")
  printf '| `<Eigen/Core>` alone | %s | %d |\n' "$s" $((kb / 1024))
}
baseline
for h in $(cd include && find gaitkin -name '*.hpp' | sort); do
  printf '#include "%s"\n' "$h" >"$tmp/tu.cpp"
  extra=()
  case "$h" in gaitkin/gom/*) extra=("${ceres_flags[@]}") ;; esac
  best=""
  for _ in $(seq "$runs"); do
    /usr/bin/time -f '%U %S %M' -o "$tmp/t" "$cxx" "${flags[@]}" "${extra[@]}" "$tmp/tu.cpp"
    read -r u y kb <"$tmp/t"
    s=$(awk "BEGIN{print $u + $y}")
    if [ -z "$best" ] || awk "BEGIN{exit !($s < $best)}"; then best=$s; mem=$kb; fi
  done
  printf '| `%s` | %s | %d |\n' "$h" "$best" $((mem / 1024))
done
