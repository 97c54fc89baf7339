#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (build/fuzz) and fuzzes each for a bounded time:
# scripts/fuzz.sh [SECONDS [TARGET...]] (default 120 s each; targets fuzz_c3d, the C3D reader,
# and fuzz_text, the text and small binary readers). Installs clang and libclang-rt-dev with
# apt-get when they are missing. New inputs go to build/fuzz/corpus_<name> (the seed corpus in
# tests/fuzz/corpus_<name> is read, never written); crashes to build/fuzz/artifacts/.
# Not part of scripts/test.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-120}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_c3d fuzz_text)

need=()
command -v clang++ >/dev/null 2>&1 || need+=(clang)
if ! ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a >/dev/null 2>&1; then
  need+=(libclang-rt-dev)
fi
if [ ${#need[@]} -gt 0 ]; then
  echo "fuzz: installing ${need[*]}"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${need[@]}"
fi

cmake -S . -B build/fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DGAITKIN_BUILD_FUZZERS=ON -DGAITKIN_BUILD_TESTS=OFF -DGAITKIN_BUILD_CLI=OFF \
  -DGAITKIN_BUILD_EXAMPLES=OFF -DGAITKIN_HEADER_CHECK=OFF -DGAITKIN_INSTALL=OFF
cmake --build build/fuzz --target "${targets[@]}"

mkdir -p build/fuzz/artifacts
export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
for t in "${targets[@]}"; do
  name=${t#fuzz_}
  echo "== $t, $seconds s"
  mkdir -p "build/fuzz/corpus_$name"
  # -rss_limit_mb: a reader that allocates by an unchecked count is caught as a failure.
  "build/fuzz/tests/fuzz/$t" "build/fuzz/corpus_$name" "tests/fuzz/corpus_$name" \
    -max_total_time="$seconds" -max_len=65536 -rss_limit_mb=1024 -timeout=10 \
    -artifact_prefix=build/fuzz/artifacts/ -print_final_stats=1
done
