#!/usr/bin/env bash
# A test of tests/check_includes.sh: on a copy of the headers it must pass, and fail, naming the
# header, once each deliberately wrong include below is added to the copy.
# usage: check_includes_selftest.sh SOURCE_DIR WORK_DIR
set -u
src="$1"
work="$2"
check="$src/tests/check_includes.sh"
rm -rf "$work" && mkdir -p "$work"
fail=0

fresh() { rm -rf "$work/include" && cp -r "$src/include" "$work/include"; }

fresh
if ! bash "$check" "$work" >"$work/out.txt"; then
  echo "FAIL: the unmodified copy breaks the rules:"; cat "$work/out.txt"; fail=1
fi

# header|line added after its #pragma once|text the report must contain
cases=(
  'pig/joint_centres.hpp|#include "gaitkin/io/c3d.hpp"|pig/joint_centres.hpp'
  'signal/filter.hpp|#include "gaitkin/kinect/camera.hpp"|signal/filter.hpp (signal) includes gaitkin/kinect/camera.hpp'
  'pig/lower_body.hpp|#include "gaitkin/signal/filter.hpp"|pig/lower_body.hpp (pig) includes'
  'rotation.hpp|#include <fstream>|core header touches files or I/O libraries: rotation.hpp'
  'stats/measures.hpp|#include <ceres/ceres.h>|Ceres outside gom/: stats/measures.hpp'
  'gaitkin.hpp|#include "gaitkin/gom.hpp"|core header includes io/ or gom/: gaitkin.hpp'
  'gom.hpp|#include <ceres/ceres.h>|Ceres outside gom/: gom.hpp'
  'trial.hpp|#include "gaitkin/pig/lower_body.hpp"|trial.hpp (foundation) includes'
)
for c in "${cases[@]}"; do
  IFS='|' read -r header line expect <<<"$c"
  fresh
  sed -i "0,/#pragma once/s@#pragma once@#pragma once\n$line@" "$work/include/gaitkin/$header"
  if bash "$check" "$work" >"$work/out.txt"; then
    echo "FAIL: '$line' in $header was not reported"; fail=1
  elif ! grep -qF "$expect" "$work/out.txt"; then
    echo "FAIL: '$line' in $header: report lacks '$expect':"; cat "$work/out.txt"; fail=1
  else
    echo "ok: $line in $header reported"
  fi
done
rm -rf "$work"
exit $fail
