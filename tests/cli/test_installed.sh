#!/usr/bin/env bash
# The installed gaitkin command and its gom module, run by ctest:
#   test_installed.sh BUILD_DIR DATA_DIR WORK_DIR
# `cmake --install` into a temporary prefix; the installed executable finds the gom module in
# <libdir>/gaitkin/ for --method gom|segment, and says clearly when the module is missing.
set -u
build=$1; data=$2; work=$3
rm -rf "$work"; mkdir -p "$work"; cd "$work" || exit 1
fail=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAILED: $1"; fail=1; fi; }
s="$data/synthetic/clean"

cmake --install "$build" --prefix "$work/prefix" > install.log 2>&1; rc=$?
check "cmake --install succeeds" '[ $rc -eq 0 ]'
gk="$work/prefix/bin/gaitkin"
"$gk" version > v.txt; rc=$?
check "the installed gaitkin runs" '[ $rc -eq 0 ] && grep -q "^gaitkin " v.txt'
module=$(find "$work/prefix" -name gaitkin-gom.so)
check "the gom module is installed in <libdir>/gaitkin/" '[ -n "$module" ] && [ "$(basename "$(dirname "$module")")" = gaitkin ]'
"$gk" angles "$s/markers.csv" --method segment --model "$s/model.json" -o q.csv 2>err.txt; rc=$?
check "the installed gaitkin runs --method segment through the installed module" '[ $rc -eq 0 ] && [ $(wc -l < q.csv) -eq 1001 ]'
mkdir -p alone && cp "$gk" alone/gaitkin
alone/gaitkin angles "$s/markers.csv" --method gom --model "$s/model.json" -o a.csv 2>err.txt; rc=$?
check "without its module, --method gom fails with one line naming it" '[ $rc -eq 1 ] && [ $(wc -l < err.txt) -eq 1 ] && grep -q "needs the gom module gaitkin-gom.so" err.txt && [ ! -e a.csv ]'
alone/gaitkin info "$data/vicon-pig/Movement_trial.c3d" > info.txt; rc=$?
check "without its module, every other subcommand works" '[ $rc -eq 0 ] && grep -q "120 Hz" info.txt'
exit $fail
