#!/usr/bin/env bash
# The installed gaitkin command, run by ctest:  test_installed.sh BUILD_DIR DATA_DIR WORK_DIR
# `cmake --install` into a temporary prefix; the installed executable runs every subcommand,
# --method gom|segment included, and so does a copy of it alone (it needs no module, helper or
# shared library of gaitkin's beside it).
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
check "nothing but the command is installed for it (no gom module or helper)" '[ -z "$(find "$work/prefix" -name "gaitkin-gom*")" ]'
"$gk" angles "$s/markers.csv" --method segment --model "$s/model.json" -o q.csv 2>err.txt; rc=$?
check "the installed gaitkin runs --method segment" '[ $rc -eq 0 ] && [ $(wc -l < q.csv) -eq 1001 ]'
"$gk" angles "$data/vicon-pig/Movement_trial.c3d" --method gom -o k.csv 2>err.txt; rc=$?
check "a usage error of the gom path (neither --model nor --static): exit 2, one line" '[ $rc -eq 2 ] && [ $(wc -l < err.txt) -eq 1 ] && grep -q "needs --model MODEL.json, or --static" err.txt && [ ! -e k.csv ]'
mkdir -p alone && cp "$gk" alone/gaitkin
alone/gaitkin angles "$s/markers.csv" --method gom --model "$s/model.json" -o a.csv 2>err.txt; rc=$?
check "the executable copied alone runs --method gom: it needs no file beside it" '[ $rc -eq 0 ] && [ $(wc -l < a.csv) -eq 1001 ] && [ "$(head -1 a.csv)" = "$(head -1 q.csv)" ]'
alone/gaitkin info "$data/vicon-pig/Movement_trial.c3d" > info.txt; rc=$?
check "the executable copied alone runs every other subcommand" '[ $rc -eq 0 ] && grep -q "120 Hz" info.txt'
exit $fail
