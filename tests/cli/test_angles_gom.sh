#!/usr/bin/env bash
# CLI tests of `gaitkin angles --method gom`, run by ctest:  test_angles_gom.sh GAITKIN DATA_DIR WORK_DIR
# On the shared noise-free synthetic trial the solved joint coordinates must equal the
# generator's truth (compared with `gaitkin agree`); poses in truth_poses.csv's layout.
set -u
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh" "$@"
s="$data/synthetic/clean"

"$gk" angles "$s/markers.csv" --method gom --model "$s/model.json" --out q.csv --poses poses.csv --stats --threads 2 2>err.txt; rc=$?
check "runs on the shared clean trial" '[ $rc -eq 0 ] && [ $(wc -l < q.csv) -eq 1001 ]'
check "coordinates carry the model's names, as truth.csv" '[ "$(head -1 q.csv)" = "$(head -1 "$s/truth.csv" | tr -d "\r")" ]'
check "no progress bar when stderr is a file" '! grep -q "solving \[" err.txt'
# script(1) (bsdutils, Essential in Debian) runs the command on a pseudo-terminal.
script -qec "\"$gk\" angles \"$s/markers.csv\" --method gom --model \"$s/model.json\" --out tty.csv" /dev/null > tty.txt 2>&1
check "a progress bar on a terminal, ending at the frame count" 'grep -q "solving \[#*\] 1000/1000 frames" tty.txt'
check "--stats prints the documented solve line" 'grep -Eq "^solve: 1000 frames in [0-9.]+ s \([0-9]+ frames/s, [0-9.]+ iterations/frame, [0-9.e+-]+ mean cost\)$" err.txt'
check "--poses has truth_poses.csv's columns" '[ "$(head -1 poses.csv)" = "$(head -1 "$s/truth_poses.csv" | tr -d "\r")" ]'
"$gk" agree "$s/truth.csv" q.csv --format csv > agree.csv
# The CSV rounds markers to 1e-4 mm: angles come back to about 1e-4 deg (docs/gom.md).
rmse_ok() { awk -F, 'NR==1 { for (i = 1; i <= NF; i++) if ($i == "rmse") c = i; next }
                    { if (!c || $c == "" || $c > 1e-4) bad = 1; n++ } END { exit bad || !c || n != 19 }' agree.csv; }
check "every joint coordinate equals the truth (RMSE < 1e-4 deg or mm)" rmse_ok
"$gk" angles "$s/markers.csv" --method gom 2>err.txt; rc=$?
check "--method gom without --model or --static is a usage error naming both" '[ $rc -eq 2 ] && grep -q -- "--model" err.txt && grep -q -- "--static" err.txt'
"$gk" angles "$s/markers.csv" --method gom --model "$s/model.json" --threads 0 2>err.txt; rc=$?
check "--threads 0 is refused" '[ $rc -eq 2 ]'
"$gk" angles "$s/markers.csv" --model "$s/model.json" 2>err.txt; rc=$?
check "--model without --method gom is refused" '[ $rc -eq 2 ]'

# The Plug-in-Gait lower body calibrated on the static trial, on the shared Vicon capture.
v="$data/vicon-pig"
"$gk" angles "$v/Movement_trial.c3d" --subject "$v/Test.vsk" --out pig.csv 2>/dev/null
"$gk" angles "$v/Movement_trial.c3d" --subject "$v/Test.vsk" --static "$v/Static_trial.c3d" \
  --method gom --out gom.csv --stats --threads 2 2>err.txt; rc=$?
check "--method gom runs on the Vicon trial with --subject and --static" '[ $rc -eq 0 ] && [ $(wc -l < gom.csv) -eq 324 ]'
check "--method gom writes Plug-in-Gait's columns" '[ "$(head -1 gom.csv)" = "$(head -1 pig.csv)" ]'
check "--method gom reports the calibrated model" 'grep -q "gom model: Plug-in-Gait lower body, ball knees, universal ankles, 16 markers, 22 coordinates" err.txt'
check "--method gom --stats prints the solve line" 'grep -Eq "^solve: 323 frames in" err.txt'
check "every frame of the Vicon trial is solved" '! grep -q "could not be solved" err.txt'
# Sanity against Vicon's own output (no target, docs/gom.md): pelvis tilt within 5 deg RMS.
"$gk" agree "$v/Movement_trial.csv" gom.csv --format csv > agree_gom.csv 2>/dev/null
tilt_ok() { awk -F, 'NR==1 { for (i = 1; i <= NF; i++) { if ($i == "rmse") c = i; if ($i == "column" || $i == "variable") k = i } next }
                    $0 ~ /LPelvisAngles_X/ { found = 1; if ($c == "" || $c > 5) bad = 1 } END { exit bad || !found }' agree_gom.csv; }
check "GOM pelvis tilt stays within 5 deg RMS of Vicon's" tilt_ok
"$gk" angles "$v/Movement_trial.c3d" --subject "$v/Test.vsk" --static "$v/Static_trial.c3d" \
  --method gom --up +X --out gx.csv 2>err.txt; rc=$?
check "--method gom --up +X on the Z-up trial is refused before the solve, nothing written" '[ $rc -eq 1 ] && grep -q "the data look +Z-up" err.txt && ! grep -q "^gom model" err.txt && [ ! -e gx.csv ]'
"$gk" angles "$s/markers.csv" --method gom --model "$s/model.json" --up +Y --out q2.csv 2>err.txt; rc=$?
check "--up with a user's --model is refused (its coordinates need no vertical)" '[ $rc -eq 2 ] && grep -q "\-\-up" err.txt'
"$gk" angles "$v/Movement_trial.c3d" --subject "$v/Test.vsk" --static "$v/Static_trial.c3d" \
  --method segment --knee hinge --out seg.c3d 2>err.txt; rc=$?
check "--method segment --knee hinge writes a C3D with the angles" '[ $rc -eq 0 ] && "$gk" info seg.c3d | grep -q LKneeAngles'
"$gk" angles "$v/Movement_trial.c3d" --subject "$v/Test.vsk" --static "$v/Static_trial.c3d" \
  --method gom --ankle hinge 2>err.txt; rc=$?
check "--ankle hinge is refused naming the choices" '[ $rc -eq 2 ] && grep -q "universal, ball" err.txt'
"$gk" angles "$v/Movement_trial.c3d" --subject "$v/Test.vsk" --static "$v/Static_trial.c3d" \
  --method segment --no-heel 2>err.txt; rc=$?
check "--method segment --no-heel is refused (the foot needs three points)" '[ $rc -eq 2 ] && grep -q "three points" err.txt'
"$gk" angles "$v/Movement_trial.c3d" --subject "$v/Test.vsk" --static "$v/Static_trial.c3d" \
  --method gom --knee hinge --ankle universal 2>err.txt; rc=$?
check "--knee hinge --ankle universal is refused (the universal ankle needs a ball knee)" '[ $rc -eq 2 ] && grep -q "needs --knee ball" err.txt'
"$gk" angles "$v/Movement_trial.c3d" --subject "$v/Test.vsk" --static "$v/Static_trial.c3d" \
  --method gom --out angles.trc 2>err.txt; rc=$?
check "--out .trc is refused before any work" '[ $rc -eq 2 ] && ! grep -q "gom model" err.txt && [ ! -e angles.trc ]'
"$gk" angles "$v/Movement_trial.c3d" --subject "$v/Test.vsk" --static "$v/Static_trial.c3d" \
  --method gom --summary 2>err.txt; rc=$?
check "--summary (a pig option) is refused with --method gom" '[ $rc -eq 2 ]'
awk -F, -v OFS=, '{ $3 = $4 = $5 = ""; print }' "$s/markers.csv" | sed 's/,,,,/,/' > nolasi.csv
"$gk" angles nolasi.csv --method gom --model "$s/model.json" --out nolasi_q.csv 2>err.txt; rc=$?
check "a model marker the trial lacks is named in a warning" '[ $rc -eq 0 ] && grep -q "has no marker LASI of the model" err.txt'
"$gk" angles "$v/Movement_trial.c3d" --subject "$v/Test.vsk" --knee ball 2>err.txt; rc=$?
check "--knee without --method gom is refused" '[ $rc -eq 2 ]'
"$gk" angles "$s/markers.csv" --method gom --model "$s/model.json" --static "$v/Static_trial.c3d" 2>err.txt; rc=$?
check "--static with --model is refused" '[ $rc -eq 2 ]'
"$gk" angles "$s/markers.csv" --method segment --model "$s/model.json" --out seg_q.csv 2>err.txt; rc=$?
check "--method segment runs on a user model" '[ $rc -eq 0 ] && [ "$(head -1 seg_q.csv)" = "$(head -1 q.csv)" ]'
# --smooth: the whole trial at once (gom/smooth.hpp), on the shared noisy trial.
n="$data/synthetic/noisy"
"$gk" angles "$n/markers.csv" --method gom --model "$n/model.json" --out pf.csv 2>/dev/null
"$gk" angles "$n/markers.csv" --method segment --model "$n/model.json" --out seg_q_noisy.csv 2>/dev/null
"$gk" angles "$n/markers.csv" --method gom --model "$n/model.json" --smooth --out sm.csv 2>err.txt; rc=$?
check "--smooth (automatic weights) runs and writes the model's coordinates" '[ $rc -eq 0 ] && [ $(wc -l < sm.csv) -eq 1001 ] && [ "$(head -1 sm.csv)" = "$(head -1 pf.csv)" ]'
check "--smooth reports the noise model, the weights and the pieces" 'grep -Eq "^smooth: automatic weights \(marker noise [0-9.]+ mm\): pelvis_tx " err.txt && grep -q "^smooth: 1 piece, 0 frames bridged" err.txt'
# A static trial without heel markers (a Kinect's front landmarks) with --no-heel: the feet keep
# the subject's static offsets, which Test.vsk holds (Nexus computed them from this static), so
# the angles equal those of the same static with its heels.
"$gk" convert "$v/Static_trial.c3d" st_heel.csv 2>/dev/null
noheel() { awk -F, -v OFS=, 'NR == 1 { for (i = 1; i <= NF; i++) keep[i] = $i !~ /^[LR]HEE_/ }
  { o = ""; for (i = 1; i <= NF; i++) if (keep[i]) o = o (o == "" ? "" : ",") $i; print o }' "$1"; }
noheel st_heel.csv > st_noheel.csv
"$gk" angles "$v/Movement_trial.c3d" --subject "$v/Test.vsk" --static st_heel.csv \
  --method gom --no-heel --out nh_heel.csv 2>/dev/null
"$gk" angles "$v/Movement_trial.c3d" --subject "$v/Test.vsk" --static st_noheel.csv \
  --method gom --no-heel --out nh_noheel.csv 2>err.txt; rc=$?
check "--no-heel takes a static trial without HEE and says the feet keep the subject's offsets" '[ $rc -eq 0 ] && grep -q "has no LHEE/RHEE (--no-heel): the feet keep the subject" err.txt'
"$gk" agree nh_heel.csv nh_noheel.csv --format csv > agree_nh.csv 2>/dev/null
same_ok() { awk -F, 'NR==1 { for (i = 1; i <= NF; i++) if ($i == "rmse") c = i; next }
                     { if (!c || $c == "" || $c > 1e-5) bad = 1; n++ } END { exit bad || !c || n < 30 }' agree_nh.csv; }
check "... and its angles equal those calibrated with the heels (RMSE < 1e-5)" same_ok
printf '[model]\nno-heel = true\n' > noheel.ini
"$gk" angles "$v/Movement_trial.c3d" --subject "$v/Test.vsk" --static st_noheel.csv \
  --config noheel.ini --out pig_noheel.csv 2>err.txt; rc=$?
check "no-heel from --config does not skip --method pig's static calibration (it needs HEE)" '[ $rc -ne 0 ] && ! grep -q "the feet keep the subject" err.txt && [ ! -e pig_noheel.csv ]'
"$gk" convert "$v/Movement_trial.c3d" mv_heel.csv 2>/dev/null
noheel mv_heel.csv > mv_noheel.csv
"$gk" angles "$v/Movement_trial.c3d" --subject "$v/Test.vsk" --static mv_noheel.csv \
  --method gom --no-heel --out walk_static.csv 2>err.txt; rc=$?
check "a walking trial given as the static one is refused without heels too" '[ $rc -eq 1 ] && grep -q "is this a walking trial" err.txt && [ ! -e walk_static.csv ]'
# Pooled over the 15 angles, the smoothed RMSE against the truth is below the per-frame one.
pooled() { "$gk" agree "$n/truth.csv" "$1" --format csv 2>/dev/null | awk -F, 'NR==1 { for (i = 1; i <= NF; i++) { if ($i == "rmse") c = i; if ($i == "variable" || $i == "column") k = i } next }
  $k !~ /pelvis_t[xyz]|average/ { s += $c * $c; n++ } END { if (n != 15) exit 1; printf "%.4f\n", sqrt(s / n) }'; }
check "--smooth lowers the joint-angle RMSE against the truth" '[ -n "$(pooled sm.csv)" ] && awk -v a="$(pooled sm.csv)" -v b="$(pooled pf.csv)" "BEGIN { exit !(a < 0.8 * b) }"'
"$gk" angles "$n/markers.csv" --method gom --model "$n/model.json" --smooth 100 --out sm100.csv 2>err.txt; rc=$?
check "--smooth WEIGHT uses the weight given" '[ $rc -eq 0 ] && grep -q "^smooth: given weights: pelvis_tx 100 " err.txt'
# [model] smooth in --config: auto, a weight, false; a bad value is the option's usage error.
printf '[model]\nmethod = gom\nsmooth = auto\n' > smooth_auto.ini
printf '[model]\nmethod = gom\nsmooth = 100\n' > smooth_100.ini
printf '[model]\nmethod = gom\nsmooth = false\n' > smooth_off.ini
printf '[model]\nmethod = gom\nsmooth = often\n' > smooth_bad.ini
"$gk" angles "$n/markers.csv" --model "$n/model.json" --config smooth_auto.ini --out cfg_sm.csv 2>/dev/null
"$gk" angles "$n/markers.csv" --model "$n/model.json" --config smooth_100.ini --out cfg_sm100.csv 2>/dev/null
"$gk" angles "$n/markers.csv" --model "$n/model.json" --config smooth_off.ini --out cfg_pf.csv 2>/dev/null
check "smooth = auto, 100 and false in --config equal --smooth, --smooth 100 and no --smooth" 'cmp -s cfg_sm.csv sm.csv && cmp -s cfg_sm100.csv sm100.csv && cmp -s cfg_pf.csv pf.csv'
"$gk" angles "$n/markers.csv" --model "$n/model.json" --config smooth_bad.ini --out bad.csv 2>err.txt; rc=$?
check "smooth = often in --config is a usage error" '[ $rc -eq 2 ] && grep -q "auto or a weight" err.txt && [ ! -e bad.csv ]'
"$gk" angles "$n/markers.csv" --model "$n/model.json" --config smooth_auto.ini --method segment --out seg_cfg.csv 2>err.txt; rc=$?
check "smooth from --config is not used by --method segment (a key the method does not take)" '[ $rc -eq 0 ] && cmp -s seg_cfg.csv seg_q_noisy.csv'
"$gk" angles "$n/markers.csv" --method gom --model "$n/model.json" --smooth -1 --out bad.csv 2>err.txt; rc=$?
check "--smooth -1 is a usage error" '[ $rc -eq 2 ] && grep -q "auto or a weight" err.txt && [ ! -e bad.csv ]'
"$gk" angles "$n/markers.csv" --method gom --model "$n/model.json" --smooth often --out bad.csv 2>err.txt; rc=$?
check "--smooth often is a usage error" '[ $rc -eq 2 ] && [ ! -e bad.csv ]'
"$gk" angles "$n/markers.csv" --method segment --model "$n/model.json" --smooth --out bad.csv 2>err.txt; rc=$?
check "--smooth with --method segment is refused" '[ $rc -eq 2 ] && grep -q "goes with --method gom" err.txt'
"$gk" angles "$v/Movement_trial.c3d" --subject "$v/Test.vsk" --smooth --out bad.csv 2>err.txt; rc=$?
check "--smooth with Plug-in-Gait is refused" '[ $rc -eq 2 ] && [ ! -e bad.csv ]'
"$gk" angles "$v/Movement_trial.c3d" --subject "$v/Test.vsk" --static "$v/Static_trial.c3d" \
  --method gom --smooth --out gom_sm.csv 2>err.txt; rc=$?
check "--method gom --smooth runs on the Vicon trial with Plug-in-Gait's columns" '[ $rc -eq 0 ] && [ $(wc -l < gom_sm.csv) -eq 324 ] && [ "$(head -1 gom_sm.csv)" = "$(head -1 gom.csv)" ]'
exit $fail
