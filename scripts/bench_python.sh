#!/usr/bin/env bash
# The Python package's benchmark (benchmarks/python/bench_python.py) on a Release (-O3) build of
# the extension in build/bench, with the C++ baseline of the same trial (bench_plugin_gait's
# BM_pig_run_trial) measured in the same run. Figures go in docs/performance.md.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
py=/usr/bin/python3
[ -x "$py" ] || py=$(command -v python3)
cmake -S . -B build/bench -G Ninja -DCMAKE_BUILD_TYPE=Release -DGAITKIN_BUILD_BENCHMARKS=ON \
  -DGAITKIN_BUILD_TESTS=OFF -DGAITKIN_BUILD_EXAMPLES=OFF -DGAITKIN_HEADER_CHECK=OFF \
  -DGAITKIN_BUILD_PYTHON=ON -DGAITKIN_PYTHON_CXX_FLAGS= -DPython3_EXECUTABLE="$py" >/dev/null
cmake --build build/bench -j "$(nproc 2>/dev/null || echo 2)" --target gaitkin_python bench_plugin_gait
cpp_ns=$(build/bench/benchmarks/bench_plugin_gait --benchmark_filter='^BM_pig_run_trial$' \
           --benchmark_repetitions=5 --benchmark_format=csv 2>/dev/null |
         awk -F, '$1 ~ /BM_pig_run_trial_median/ { print $4 }')
PYTHONPATH=build/bench/python "$py" benchmarks/python/bench_python.py tests/data \
  --cpp-us "$(awk -v t="$cpp_ns" 'BEGIN { print t / 1000 }')"
