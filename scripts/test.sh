#!/usr/bin/env bash
# The README's test command: installs what is missing, then configures, builds and runs the
# whole test suite twice, as a Release build and as an AddressSanitizer + UBSan build.
# Exits non-zero on any failure. Build trees: build/release and build/sanitize.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)

bash scripts/deps.sh

jobs=$(nproc 2>/dev/null || echo 2)
status=0

echo "== style: clang-format"
if command -v clang-format >/dev/null 2>&1; then
  files=$(git ls-files '*.hpp' '*.cpp' 2>/dev/null || find include tests examples benchmarks -name '*.[ch]pp')
  if ! echo "$files" | xargs clang-format --dry-run --Werror 2>/tmp/gaitkin-format.log; then
    echo "clang-format would change these files:"; grep -o '^[^:]*' /tmp/gaitkin-format.log | sort -u
    status=1
  fi
fi

echo "== Release build (tests, CLI, examples, header check; benchmarks: scripts/bench.sh)"
# The test programs and the gaitkin command at -O1 (docs/performance.md, "The test run itself":
# half their -O3 compile time, about five minutes of CPU); the library's -O3 code runs in the
# examples here, and in scripts/demo.sh and the benchmarks, which keep the Release flags.
# The Python package (python/) for the distribution's interpreter, whose numpy, scipy and pytest
# scripts/deps.sh installs (another python3 first on PATH, e.g. pyenv's, lacks them); its
# extension at -O1 as well (the speed figures come from scripts/bench_python.sh, at -O3).
py=/usr/bin/python3
[ -x "$py" ] || py=$(command -v python3)
cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DGAITKIN_BUILD_BENCHMARKS=OFF -DGAITKIN_HEADER_CHECK=ON -DGAITKIN_TEST_CXX_FLAGS=-O1 \
  -DGAITKIN_CLI_CXX_FLAGS=-O1 -DGAITKIN_PYTHON_CXX_FLAGS=-O1 -DPython3_EXECUTABLE="$py"
cmake --build build/release -j "$jobs"
(cd build/release && ctest --output-on-failure -j "$jobs") || status=1

echo "== Sanitizer build (ASan + UBSan, -O0 (-O1 for the IR tracker's test): the library's tests, not the ceres::Jet ones nor gom's Plug-in-Gait model; no CLI, Python package, benchmarks or examples)"
san="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
# Debug keeps assertions on; its default -g is replaced by -g1 (line tables only: a third less
# compile time and a quarter of the object size of full debug information, same stack traces).
# -O0: 590 s of compile CPU instead of 884 s at -O1 (docs/performance.md); the sanitizers see
# every access; test_ir_tracking alone keeps -O1 (tests/CMakeLists.txt).
cmake -S . -B build/sanitize -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-g1 \
  -DCMAKE_CXX_FLAGS="-O0 $san" -DCMAKE_EXE_LINKER_FLAGS="$san" \
  -DGAITKIN_BUILD_BENCHMARKS=OFF -DGAITKIN_BUILD_EXAMPLES=OFF -DGAITKIN_HEADER_CHECK=OFF \
  -DGAITKIN_BUILD_CLI=OFF -DGAITKIN_BUILD_PYTHON=OFF -DGAITKIN_SANITIZE=ON
cmake --build build/sanitize -j "$jobs"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Release only (docs/performance.md, "The test command"): the consumer tests (they build outside
# our flags), the include-rule scripts and the compile-failure test (no C++ runs), and the
# command line's end-to-end tests
# (the CLI is not built here; its code is the library's, which the tests above run under the
# sanitizers). Heavy end-to-end tests added later (Python, the browser, batch kills) belong here.
(cd build/sanitize && ctest --output-on-failure -j "$jobs" -E '^(consumer_|include_rules|compile_fail_)') || status=1

if [ $status -ne 0 ]; then
  echo "test.sh: FAILED"
else
  echo "test.sh: all checks passed"
fi
exit $status
