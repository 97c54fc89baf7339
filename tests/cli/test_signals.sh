#!/usr/bin/env bash
# CLI tests of `gaitkin filter`, `gaitkin events` and `gaitkin cycles`, run by ctest:
#   test_signals.sh GAITKIN DATA_DIR WORK_DIR
# Checks outputs against the trials' own stored events and against values worked from them,
# and the error behaviour (one line on stderr, non-zero exit, nothing half-written).
set -u
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh" "$@"

nz="$data/c3d-formats/sample_03/gait-pig-nz.c3d"
pig="$data/c3d-formats/sample_03/gait-pig.c3d"
raw="$data/c3d-formats/sample_03/gait-raw.c3d"
mv="$data/vicon-pig/Movement_trial.c3d"

# ---- events ------------------------------------------------------------------------------
"$gk" events "$nz" > ev.csv
check "stored events as CSV, sorted, frame = time x rate + 1" '[ "$(head -1 ev.csv)" = "side,label,frame,time,source" ] && [ "$(sed -n 2p ev.csv)" = "Right,Foot Strike,377,3.133333,stored" ] && [ "$(tail -1 ev.csv)" = "Left,Foot Strike,567.5,4.720833,stored" ] && [ $(wc -l < ev.csv) -eq 8 ]'
"$gk" events "$pig" --out ev_pig.csv
check "fractional frames of the 50 Hz trial" 'grep -q "^Left,Foot Strike,29.5,0.57,stored$" ev_pig.csv'
"$gk" events "$raw" > ev_raw.csv 2>err.txt
check "a trial without stored events is detected, and says so" 'grep -q "no events stored; detected" err.txt && [ $(grep -c "Foot Strike" ev_raw.csv) -eq 6 ] && [ $(grep -c "Foot Off" ev_raw.csv) -eq 5 ]'
"$gk" events "$nz" --detect > det.csv 2>err.txt
check "--detect ignores the stored events" 'grep -q "^detected\|events: detected" err.txt && [ $(wc -l < det.csv) -eq 11 ]'
"$gk" events "$nz" --detect --out det.c3d 2>err.txt && "$gk" events det.c3d > det_back.csv
check "a .c3d output holds the detected events in its EVENT group" 'cmp -s <(cut -d, -f1-4 det.csv) <(cut -d, -f1-4 det_back.csv) && grep -q ",stored$" det_back.csv'
"$gk" info det.c3d --json > det.json
check "the .c3d copy keeps the markers" 'grep -q "\"rate_hz\": 120" det.json && grep -q "\"RTOE\"" det.json'
"$gk" events "$nz" --detect --up +Z > det_z.csv 2>err.txt
check "--up +Z on a Z-up trial detects the same events" 'cmp -s det.csv det_z.csv && grep -q "vertical +Z)" err.txt'
"$gk" events "$nz" --detect --up +Y > det_y.csv 2>err.txt; rc=$?
check "--up +Y on a Z-up trial is refused: the pelvis says +Z" '[ $rc -eq 1 ] && grep -q "the data look +Z-up" err.txt'
# Force-plate events: gait-pig's four stored plate events, to the analog sample (Vicon's rule:
# the first sample above 20 N, the first at or below it after the contact).
"$gk" events "$pig" --detect > det_pig.csv 2>err.txt
check "plate events of gait-pig equal its stored ones" 'grep -q "^Left,Foot Strike,29.5,0.57,plate$" det_pig.csv && grep -q "^Right,Foot Strike,52.8125,1.03625,plate$" det_pig.csv && grep -q "^Left,Foot Off,58.625,1.1525,plate$" det_pig.csv && grep -q "^Right,Foot Off,81.5625,1.61125,plate$" det_pig.csv'
check "the cycles off the plates are propagated, the rest from the markers; stderr counts each" '[ $(grep -c ",propagated$" det_pig.csv) -eq 5 ] && [ $(grep -c ",markers$" det_pig.csv) -eq 3 ] && grep -q "4 events from force plates (20 N), 0 from foot switches, 5 propagated, 3 from the markers" err.txt'
check "gait-pig's foot switches carry no contact signal, and stderr says so" 'grep -q "foot switch LFS gives no events: no contact signal" err.txt && grep -q "foot switch RFS gives no events" err.txt'
check "the propagated events are gait-pig's stored ones within 20 ms" 'grep -q "^Left,Foot Strike,76.8064,1.516128,propagated$" det_pig.csv && grep -q "^Right,Foot Off,130.5933,2.591866,propagated$" det_pig.csv'
"$gk" events "$mv" --detect --match velocity > mv_ev.csv 2>err.txt
check "--match velocity on the stair trial: the plates give 7 events" '[ $(grep -c ",plate$" mv_ev.csv) -eq 7 ] && grep -q "7 events from force plates" err.txt'
"$gk" events "$mv" --detect --match stairs 2>err.txt; rc=$?
check "--match takes height or velocity" '[ $rc -eq 2 ] && grep -q "expected one of height, velocity" err.txt'
"$gk" events "$pig" --source plates > pl_pig.csv 2>/dev/null
check "--source plates: the plate events only" '[ $(wc -l < pl_pig.csv) -eq 5 ] && [ $(grep -c ",plate$" pl_pig.csv) -eq 4 ]'
"$gk" events "$pig" --source markers > mk_pig.csv 2>/dev/null
check "--source markers: the marker rule only" '[ $(grep -c ",plate$" mk_pig.csv) -eq 0 ] && [ $(grep -c ",markers$" mk_pig.csv) -ge 9 ]'
"$gk" events "$nz" --source plates > pl_nz.csv 2>err.txt
check "gait-pig-nz: the right strike on plate 2 within a frame of its stored 377" 'awk -F, "\$1==\"Right\" && \$2==\"Foot Strike\" { d=\$3-377; if (d<0) d=-d; ok = d<1 } END { exit !ok }" pl_nz.csv'
check "gait-pig-nz: a plate carrying crosstalk gives no events, and says why" 'grep -q "plate 1 frames 437-451 gives no events: its peak is under 100 N" err.txt'
"$gk" events "$raw" --source plates 2>err.txt; rc=$?
check "--source plates on a trial without plates is refused" '[ $rc -eq 2 ] && grep -q "no force-plate contact" err.txt'
"$gk" events "$nz" --out "$nz" 2>err.txt; rc=$?
check "events refuses to overwrite its input" '[ $rc -eq 2 ]'
"$gk" events "$nz" --out ev.trc 2>err.txt; rc=$?
check "events refuses a .trc output" '[ $rc -eq 2 ] && [ $(wc -l < err.txt) -eq 1 ]'

# ---- filter ------------------------------------------------------------------------------
"$gk" filter "$nz" f.csv --cutoff 6 2>err.txt
check "filter succeeds and reports" '[ -s f.csv ] && grep -q "6 Hz at 120 Hz" err.txt'
"$gk" convert "$nz" o.csv 2>/dev/null
check "markers change, model outputs are copied" '[ "$(column LASI_X f.csv)" != "$(column LASI_X o.csv)" ] && [ "$(column LHipAngles_X f.csv)" = "$(column LHipAngles_X o.csv)" ]'
"$gk" filter "$nz" fa.csv --cutoff 6 --all-points 2>/dev/null
check "--all-points filters model outputs too" '[ "$(column LHipAngles_X fa.csv)" != "$(column LHipAngles_X o.csv)" ]'
"$gk" filter "$nz" fh.csv --cutoff 1 --type high --order 3 2>/dev/null
check "high-pass takes the walking offset away" 'column LASI_X fh.csv | awk "{s+=\$1} END {exit !(s/NR < 50 && s/NR > -50)}"'
"$gk" filter "$pig" fg.c3d --cutoff 6 --fill-gaps 10 2>err.txt
check "gaps at the ends are not filled, and the report says so" 'grep -q "filled 0 marker frames" err.txt && [ -s fg.c3d ]'
"$gk" filter "$nz" bad.csv --cutoff 60 2>err.txt; rc=$?
# (besides the reader's warning: the file's unlabelled points *5 and *10 are (0, 0, 0) throughout)
check "a cut-off at Nyquist fails with one line, nothing written" '[ $rc -eq 1 ] && [ $(grep -vc "^warning: " err.txt) -eq 1 ] && grep -q Nyquist err.txt && [ ! -e bad.csv ]'
"$gk" filter "$nz" bad.csv --cutoff 1e-7 2>err.txt; rc=$?
check "a cut-off within rounding of z = 1 is refused, not filtered to NaN" '[ $rc -eq 1 ] && grep -q "within rounding of z = 1" err.txt && [ ! -e bad.csv ]'
"$gk" filter "$nz" slow.csv --cutoff 0.1 2>err.txt; rc=$?
check "a cut-off period longer than the trial is a warning" '[ $rc -eq 0 ] && grep -q "longer than the trial" err.txt && [ -s slow.csv ]'
"$gk" filter "$nz" bad.csv 2>err.txt; rc=$?
check "--cutoff is required" '[ $rc -eq 2 ]'
"$gk" filter "$nz" bad.csv --cutoff 6 --order 2.5 2>err.txt; rc=$?
check "a fractional order is a usage error" '[ $rc -eq 2 ]'

# ---- cycles ------------------------------------------------------------------------------
"$gk" cycles o.csv --trial "$nz" --out cyc_y.csv --summary sum_y.json --up -Y 2>err.txt; rc=$?
check "cycles --up -Y on a Z-up trial is refused" '[ $rc -eq 1 ] && grep -q "the data look +Z-up" err.txt'
"$gk" cycles o.csv --trial "$nz" --out cyc.csv --plot cyc.svg --summary sum.json 2>err.txt
check "cycles succeeds" '[ -s cyc.csv ] && [ -s cyc.svg ] && [ -s sum.json ]'
check "long layout: side,cycle,percent then angles" 'head -1 cyc.csv | grep -q "^side,cycle,percent,LHipAngles_X,"'
check "one cycle per side, 101 points, then mean and sd" '[ $(grep -c "^Left,1," cyc.csv) -eq 101 ] && [ $(grep -c "^Right,mean," cyc.csv) -eq 101 ] && [ $(grep -c "^Left,sd," cyc.csv) -eq 101 ]'
check "left rows leave right columns empty" 'grep "^Left,1,0," cyc.csv | awk -F, "{exit !(\$4 != \"\" && \$18 == \"\")}"'
check "percent runs 0..100" '[ "$(grep "^Right,1," cyc.csv | head -1 | cut -d, -f3)" = 0 ] && [ "$(grep "^Right,1," cyc.csv | tail -1 | cut -d, -f3)" = 100 ]'
# The first point of the right cycle is the angle at frame 377 (the cycle's foot strike;
# the stored time gives frame 377.00001).
at377=$(awk -F, 'NR==1{for(i=1;i<=NF;i++) if($i=="RHipAngles_X") c=i; next} $1==377 {print $c}' o.csv)
first=$(grep "^Right,1,0," cyc.csv > r0.csv; column RHipAngles_X <(head -1 cyc.csv; cat r0.csv))
check "the cycle starts at the foot strike's angle" '[ -n "$at377" ] && [ -n "$first" ] && awk -v a="$at377" -v b="$first" "BEGIN{d=a-b; exit !(d<1e-3 && d>-1e-3)}"'
check "summary: stride time worked from the events (131 frames at 120 Hz)" 'grep -q "\"stride_time_s\": 1.0916" sum.json && grep -q "\"stance_pct\": 61.83" sum.json'
check "svg has panels with axis labels and a legend" 'grep -q "Gait cycle (%)" cyc.svg && grep -q "Angle (deg)" cyc.svg && grep -q "Left (mean" cyc.svg && grep -q "#d62728" cyc.svg && grep -q "#2ca02c" cyc.svg'
check "svg: the clinical rows first, no flat panel (AbsAnkleAngle Y and Z are 0)" 'grep -q "AbsAnkleAngle X" cyc.svg && ! grep -q "AbsAnkleAngle [YZ]" cyc.svg && [ "$(grep -o "Pelvis angles X\|Hip angles X\|FootProgress angles Z\|AbsAnkleAngle X" cyc.svg | tr "\n" ,)" = "Pelvis angles X,Hip angles X,FootProgress angles Z,AbsAnkleAngle X," ]'
"$gk" cycles o.csv --trial "$nz" --points 51 --out c51.csv 2>/dev/null
check "--points 51 gives 2 % steps" '[ $(grep -c "^Left,1," c51.csv) -eq 51 ] && grep -q "^Left,1,2," c51.csv'
"$gk" cycles o.csv --trial "$nz" 2>err.txt; rc=$?
check "--out is required" '[ $rc -eq 2 ]'
"$gk" convert "$mv" mv.csv 2>/dev/null
"$gk" cycles mv.csv --trial "$mv" --out mvc.csv 2>err.txt
check "Movement_trial: detected events (left strikes 785.5, 911.8; right 724.9, 850.1, 985.8)" 'grep -q "1 left and 2 right cycles (detected events)" err.txt'
# Another trial's angles must not be cut at this trial's events (plausible-looking curves).
"$gk" cycles mv.csv --trial "$pig" --out wrong.csv 2>err.txt; rc=$?
check "cycles refuses angles whose frames do not overlap the trial's" '[ $rc -eq 1 ] && grep -q "do not overlap" err.txt && [ ! -e wrong.csv ]'
awk -F, 'BEGIN{OFS=","} NR==1{print; next} NR<=101{$1=$1-694; print}' mv.csv > rate.csv
"$gk" cycles rate.csv --trial "$pig" --out wrong.csv 2>err.txt; rc=$?
check "cycles refuses angles whose clock runs at another rate (50 Hz trial, 120 Hz angles)" '[ $rc -eq 1 ] && grep -q "runs at 120 Hz" err.txt && [ ! -e wrong.csv ]'
awk -F, 'BEGIN{OFS=","} NR==1{print; next} {$2=sprintf("%.2f", $2); print}' o.csv > rounded.csv
"$gk" cycles rounded.csv --trial "$nz" --out rounded_cyc.csv 2>err.txt; rc=$?
check "... but times printed to 2 decimals are the trial's clock" '[ $rc -eq 0 ] && [ -s rounded_cyc.csv ]'
"$gk" cycles o.csv --trial "$nz" --out same.csv --plot same.csv 2>err.txt; rc=$?
check "two outputs on one file are refused, nothing written" '[ $rc -eq 2 ] && grep -q "name the same file" err.txt && [ ! -e same.csv ]'
"$gk" cycles o.csv --trial "$nz" --out same.csv --summary ./same.csv 2>err.txt; rc=$?
check "... also under another spelling of the path" '[ $rc -eq 2 ] && [ ! -e same.csv ]'

exit $fail
