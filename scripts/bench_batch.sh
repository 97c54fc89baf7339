#!/usr/bin/env bash
# Batch throughput (docs/performance.md, "Batch processing"): N distinct trials made from the
# bundled Movement_trial (each copy with one marker sample changed, so no two hash alike and
# none is skipped) through `gaitkin batch` (Plug-in-Gait, events, cycles, spatiotemporal
# parameters, database writes) on every core, against the same work as one `gaitkin` process
# per trial step (angles, then cycles with its summary; two processes at a time, as many as the
# cores), timed in the same run on the first M trials.
#
#   bash scripts/bench_batch.sh [N=1000] [M=100]
#
# Builds the command in build/bench (Release, -O3) first. The copies go to a temporary folder
# (about 2 MB each) that is removed afterwards.
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:-1000} m=${2:-100}
bash scripts/deps.sh >/dev/null
py=/usr/bin/python3
[ -x "$py" ] || py=$(command -v python3)
cmake -S . -B build/bench -G Ninja -DCMAKE_BUILD_TYPE=Release -DGAITKIN_BUILD_BENCHMARKS=ON \
  -DPython3_EXECUTABLE="$py" >/dev/null
cmake --build build/bench --target gaitkin_cli >/dev/null
gk=$(pwd)/build/bench/examples/cli/gaitkin
data=$(pwd)/tests/data/vicon-pig
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$py" - "$data/Movement_trial.c3d" "$work" "$n" "$data/Test.vsk" <<'PY'
import struct, sys
src, work, n, vsk = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
data = bytearray(open(src, "rb").read())
# The C3D header's word 9 is the first data block (1-based, 512 bytes); the file is Intel real,
# so the first frame's first marker X is the float32 there.
start = (struct.unpack_from("<H", data, 16)[0] - 1) * 512
x = struct.unpack_from("<f", data, start)[0]
with open(f"{work}/manifest.csv", "w") as m:
    m.write("trial,subject,static,visit,condition\n")
    for i in range(n):
        struct.pack_into("<f", data, start, x + 0.001 * (i + 1))
        name = f"{work}/trial{i:04d}.c3d"
        open(name, "wb").write(data)
        m.write(f"{name},{vsk},,V{i % 10},C{i % 2}\n")
PY
cores=$(nproc)
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
t0=$(date +%s.%N)
"$gk" batch "$work/manifest.csv" -o "$work/results.sqlite" --jobs "$cores" 2>"$work/batch.log"
t1=$(date +%s.%N)
tail -n 1 "$work/batch.log"
"$py" -c "import sys; n, s = int(sys.argv[1]), float(sys.argv[3]) - float(sys.argv[2]); print(f'gaitkin batch: {n} trials in {s:.2f} s: {n / s:.0f} trials/s')" "$n" "$t0" "$t1"
rows=$(sqlite3 "$work/results.sqlite" "SELECT COUNT(*) FROM cycles")
echo "database: $(du -h "$work/results.sqlite" | cut -f1), $rows cycle rows"
# The baseline: per trial `gaitkin angles` then `gaitkin cycles --summary`, cores at a time.
head -n $((m + 1)) "$work/manifest.csv" | tail -n "$m" | cut -d, -f1 > "$work/first.txt"
t0=$(date +%s.%N)
xargs -P "$cores" -I{} sh -c "\"$gk\" angles {} --subject \"$data/Test.vsk\" -o {}.angles.csv 2>/dev/null && \"$gk\" cycles {}.angles.csv --trial {} -o {}.cycles.csv --summary {}.summary.json 2>/dev/null" < "$work/first.txt"
t1=$(date +%s.%N)
"$py" -c "import sys; n, s = int(sys.argv[1]), float(sys.argv[3]) - float(sys.argv[2]); print(f'one process per step: {n} trials in {s:.2f} s: {n / s:.0f} trials/s')" "$m" "$t0" "$t1"
