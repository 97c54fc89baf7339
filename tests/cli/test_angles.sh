#!/usr/bin/env bash
# CLI tests of `gaitkin angles`, run by ctest:  test_angles.sh GAITKIN DATA_DIR WORK_DIR
# The CSV it writes must hold the documented columns and reproduce Vicon's own angles stored in
# the C3D (compared with `gaitkin agree`); static calibration, defaults and errors as documented.
set -u
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh" "$@"
d="$data/vicon-pig"

"$gk" angles "$d/Movement_trial.c3d" --subject "$d/Test.vsk" --out a.csv 2>err.txt; rc=$?
check "runs on Movement_trial with Test.vsk" '[ $rc -eq 0 ] && [ -s a.csv ]'
hdr="frame,time"
for n in LPelvisAngles RPelvisAngles LHipAngles RHipAngles LKneeAngles RKneeAngles LAnkleAngles \
         RAnkleAngles LFootProgressAngles RFootProgressAngles LAbsAnkleAngle RAbsAnkleAngle \
         LHJC RHJC LKJC RKJC LAJC RAJC; do
  hdr="$hdr,${n}_X,${n}_Y,${n}_Z"
done
check "header is frame,time, twelve angles, six joint centres" '[ "$(head -1 a.csv)" = "$hdr" ]'
check "one row per frame, numbered from 695" '[ $(wc -l < a.csv) -eq 324 ] && sed -n 2p a.csv | grep -q "^695,0,"'
cols=""
for n in LPelvisAngles RPelvisAngles LHipAngles RHipAngles LKneeAngles RKneeAngles LAnkleAngles \
         RAnkleAngles LFootProgressAngles RFootProgressAngles LAbsAnkleAngle RAbsAnkleAngle; do
  cols="$cols${cols:+,}${n}_X,${n}_Y,${n}_Z"
done
"$gk" agree "$d/Movement_trial.c3d" a.csv --columns "$cols" --format csv > agree.csv
# Vicon's angles (float32 in the C3D) against ours: every RMSE below 1e-4 deg.
rmse_ok() { awk -F, 'NR==1 { for (i = 1; i <= NF; i++) if ($i == "rmse") c = i; next }
                    { if (!c || $c == "" || $c > 1e-4) bad = 1; n++ } END { exit bad || !c || n != 37 }' agree.csv; }
check "all 36 angle components match Vicon's (RMSE < 1e-4 deg)" rmse_ok

"$gk" angles "$d/Movement_trial.c3d" --out b.csv 2>err.txt; rc=$?
check "measurements from the C3D's PROCESSING group when --subject is absent" '[ $rc -eq 0 ] && cmp -s <(cut -d, -f1-32 a.csv) <(cut -d, -f1-32 b.csv)'
check "defaulted measurements are reported" 'grep -q "defaults used for: MarkerDiameter" err.txt'

"$gk" angles "$d/Movement_trial.c3d" --subject "$d/Test.vsk" --static "$d/Static_trial.c3d" --out c.csv 2>err.txt; rc=$?
check "--static reports the calibration beside the subject's values" '[ $rc -eq 0 ] && [ $(grep -c "per-frame SD .*  (subject: " err.txt) -eq 4 ] && grep -q "frames used: L 498, R 498; pelvis within 3.7 mm" err.txt'
"$gk" angles "$d/Movement_trial.c3d" --subject "$d/Test.vsk" --static "$d/Movement_trial.c3d" --out w.csv 2>err.txt; rc=$?
check "a walking trial as --static is refused with the distance, nothing written" '[ $rc -eq 1 ] && grep -q "expected a static trial" err.txt && grep -q "is this a walking trial" err.txt && [ ! -e w.csv ]'
"$gk" angles "$d/Movement_trial.c3d" --subject "$d/Test.vsk" --static-trial --out w.csv 2>err.txt; rc=$?
check "a walking trial with --static-trial is refused, nothing written" '[ $rc -eq 1 ] && grep -q "static-trial" err.txt && grep -q "is this a walking trial" err.txt && [ ! -e w.csv ]'
"$gk" angles "$d/Static_trial.c3d" --subject "$d/Test.vsk" --static-trial --out st.csv 2>err.txt; rc=$?
check "... and the static trial itself runs" '[ $rc -eq 0 ] && [ -s st.csv ]'

"$gk" angles "$d/Movement_trial.c3d" --subject "$d/Test.vsk" --summary --out - > stdout.txt 2>stats.txt
check "--summary with CSV on stdout goes to stderr, one line per output column" '[ $(grep -c "^L\|^R" stats.txt) -eq 54 ] && head -1 stdout.txt | grep -q "^frame,time,"'
"$gk" angles "$d/Movement_trial.c3d" --subject "$d/Test.vsk" --stats --out s.csv 2>stats.txt
check "--stats prints one line: angles: N frames in T s (F frames/s)" '[ $(wc -l < stats.txt) -eq 2 ] && grep -Eq "^angles: 323 frames in [0-9.]+ s \([0-9]+ frames/s\)$" stats.txt'
"$gk" angles "$d/Movement_trial.c3d" --subject "$d/Test.vsk" --out out.c3d 2>err.txt; rc=$?
"$gk" info out.c3d --json > out.json
check "a .c3d output stores the angles as POINT:ANGLES" '[ $rc -eq 0 ] && grep -A1 "\"label\": \"LHipAngles\"" out.json | grep -q "missing_frames" && grep -B2 -A2 "\"LHipAngles\"" out.json | grep -q "\"kind\": \"angle\""'
"$gk" agree a.csv out.c3d --columns "$cols" --format csv > agree_c3d.csv
rmse_c3d_ok() { awk -F, 'NR==1 { for (i = 1; i <= NF; i++) if ($i == "rmse") c = i; next }
                    { if (!c || $c == "" || $c > 1e-4) bad = 1; n++ } END { exit bad || !c || n != 37 }' agree_c3d.csv; }
check "the .c3d output holds the same angles as the CSV (float32)" rmse_c3d_ok

# The statistics issue's acceptance: Vicon's CSV export (6 significant digits) against ours.
"$gk" agree "$d/Movement_trial.csv" a.csv --format csv > agree_vicon_csv.csv
rmse_csv_ok() { awk -F, 'NR==1 { for (i = 1; i <= NF; i++) if ($i == "rmse") c = i; next }
                    { if (!c || $c == "" || $c >= 0.01) bad = 1; n++ } END { exit bad || !c || n != 37 }' agree_vicon_csv.csv; }
check "gaitkin agree Movement_trial.csv angles.csv: every RMSE below 0.01 deg (36 angles + average)" rmse_csv_ok
# The lab's vertical (issue 13): Movement_trial turned into a Y-up lab, (x, y, z) -> (x, z, -y),
# as a CSV (which states no vertical). Before, this ran silently with LPelvisAngles_X 78.36
# instead of 24.61 at the first frame. Cells are moved as text (a number's sign flipped as
# text), so the copy is exact.
"$gk" convert "$d/Movement_trial.c3d" m.csv 2>/dev/null
awk -F, 'BEGIN { OFS = "," }
         NR == 1 { print; next }
         { for (i = 3; i + 2 <= NF; i += 3) {
             y = $(i + 1); z = $(i + 2)
             if (y == "") ny = ""; else if (substr(y, 1, 1) == "-") ny = substr(y, 2); else ny = "-" y
             $(i + 1) = z; $(i + 2) = ny
           }
           print }' m.csv > yup.csv
"$gk" angles yup.csv --subject "$d/Test.vsk" --out y.csv 2>err.txt; rc=$?
check "a Y-up CSV: the vertical is inferred from the pelvis and said on stderr" '[ $rc -eq 0 ] && grep -q "lab vertical: +Y, inferred from the pelvis" err.txt'
"$gk" agree a.csv y.csv --columns "$cols" --format csv > agree_yup.csv
rmse_yup_ok() { awk -F, 'NR==1 { for (i = 1; i <= NF; i++) if ($i == "rmse") c = i; next }
                    { if (!c || $c == "" || $c > 1e-9) bad = 1; n++ } END { exit bad || !c || n != 37 }' agree_yup.csv; }
check "the Y-up copy gives the Z-up trial's 36 angles (RMSE < 1e-9 deg)" rmse_yup_ok
check "LPelvisAngles_X at the first frame is 24.61 deg" 'awk -F, "NR == 2 { exit !(\$3 > 24.605 && \$3 < 24.615) }" y.csv'
"$gk" angles yup.csv --subject "$d/Test.vsk" --up +Y --out y2.csv 2>err.txt; rc=$?
check "--up +Y states it: same angles, no note" '[ $rc -eq 0 ] && ! grep -q "lab vertical" err.txt && cmp -s y.csv y2.csv'
"$gk" angles yup.csv --subject "$d/Test.vsk" --up +Z --out y3.csv 2>err.txt; rc=$?
check "--up +Z on the Y-up copy is refused, naming the axis the data show, nothing written" '[ $rc -eq 1 ] && grep -q "the data look +Y-up; state the vertical (--up +Y)" err.txt && [ ! -e y3.csv ]'
"$gk" angles yup.csv --subject "$d/Test.vsk" --up W --out y4.csv 2>err.txt; rc=$?
check "--up W is a usage error" '[ $rc -eq 2 ] && grep -q "expected one of +X -X +Y -Y +Z -Z" err.txt'
printf '[lab]\nup = +Z\n' > lab.ini
"$gk" angles yup.csv --subject "$d/Test.vsk" --config lab.ini --out y5.csv 2>err.txt; rc=$?
check "[lab] up in --config is --up" '[ $rc -eq 1 ] && grep -q "the data look +Y-up" err.txt'
"$gk" convert yup.csv yup.c3d --up +Y 2>err.txt; rc=$?
"$gk" info yup.c3d > info.txt
check "convert --up +Y records the vertical in the C3D, and info reads it back" '[ $rc -eq 0 ] && grep -q "vertical    +Y (file; pelvis up axis" info.txt'
"$gk" convert yup.csv yup_z.c3d --up +Z 2>err.txt; rc=$?
check "convert --up +Z of the Y-up data is refused, nothing written" '[ $rc -eq 1 ] && grep -q "the data look +Y-up" err.txt && [ ! -e yup_z.c3d ]'
"$gk" convert yup.csv yup2.csv --up +Y 2>err.txt; rc=$?
check "convert --up to a CSV is a usage error (CSV cannot state it)" '[ $rc -eq 2 ] && grep -q "cannot state the vertical" err.txt'
"$gk" info yup.csv > info.txt
check "gaitkin info shows the vertical it infers" 'grep -q "vertical    +Y (inferred; pelvis up axis" info.txt'
"$gk" info "$d/Movement_trial.c3d" > info.txt
check "gaitkin info: Movement_trial states +Z, 4 plates agree" 'grep -q "vertical    +Z (file; pelvis up axis [0-9.]* deg from it; 4 force plates horizontal)" info.txt'

# --body full: the upper body after the lower body, then the centre of mass; --segments: the
# segments in Vicon's CSV form, and in a .c3d as the xxxO/A/L/P points.
"$gk" angles "$d/Movement_trial.c3d" --subject "$d/Test.vsk" --body full --segments --out full.csv 2>err.txt; rc=$?
up=""
for n in LHeadAngles RHeadAngles LThoraxAngles RThoraxAngles LNeckAngles RNeckAngles LSpineAngles \
         RSpineAngles LShoulderAngles RShoulderAngles LElbowAngles RElbowAngles LWristAngles \
         RWristAngles; do
  up="$up${up:+,}${n}_X,${n}_Y,${n}_Z"
done
check "--body full: the lower-body columns unchanged, then the upper body and the centre of mass" \
  '[ $rc -eq 0 ] && cmp -s <(cut -d, -f1-56 a.csv) <(cut -d, -f1-56 full.csv) && head -1 full.csv | grep -q ",RAJC_Z,$up,LSJC_X," && head -1 full.csv | grep -q ",RHND_Z,CentreOfMass_X,CentreOfMass_Y,CentreOfMass_Z,CentreOfMassFloor_X,CentreOfMassFloor_Y,CentreOfMassFloor_Z,PEL_RX,PEL_RY,PEL_RZ,PEL_TX,"'
check "--segments: 19 segments of 9 columns after the centre of mass" \
  '[ $(head -1 full.csv | tr , "\n" | wc -l) -eq $((56 + 42 + 24 + 6 + 19 * 9)) ] && head -1 full.csv | grep -q ",RHN_SX,RHN_SY,RHN_SZ$"'
"$gk" agree "$d/Movement_trial.c3d" full.csv --columns "$up" --format csv > agree_up.csv
rmse_up_ok() { awk -F, 'NR==1 { for (i = 1; i <= NF; i++) if ($i == "rmse") c = i; next }
                    { if (!c || $c == "" || $c > 1e-4) bad = 1; n++ } END { exit bad || !c || n != 43 }' agree_up.csv; }
check "all 42 upper-body angle components match Vicon's (RMSE < 1e-4 deg)" rmse_up_ok
"$gk" angles "$d/Movement_trial.c3d" --subject "$d/Test.vsk" --body full --segments --out full.c3d 2>err.txt; rc=$?
bones=""
for g in PEL LFO RTO HED TRX LCL RHU LRA RHN; do
  for k in O A L P; do bones="$bones${bones:+,}$g${k}_X,$g${k}_Y,$g${k}_Z"; done
done
"$gk" agree "$d/Movement_trial.c3d" full.c3d --columns "$bones,CentreOfMass_X,CentreOfMass_Y" --format csv > agree_bones.csv
rmse_bones_ok() { awk -F, 'NR==1 { for (i = 1; i <= NF; i++) if ($i == "rmse") c = i; next }
                       { if (!c || $c == "" || $c > 1.0) bad = 1; if ($1 !~ /CentreOfMass/ && $1 != "average" && $c > 1e-3) bad = 1; n++ }
                       END { exit bad || !c || n != 111 }' agree_bones.csv; }
check "a .c3d output stores the segments as Vicon's O/A/L/P points (RMSE < 1e-3 mm) and the centre of mass" \
  '[ $rc -eq 0 ] && rmse_bones_ok'
"$gk" angles "$d/Movement_trial.c3d" --subject "$d/Test.vsk" --body both --out x.csv 2>err.txt; rc=$?
check "--body other than lower|full is a usage error" '[ $rc -eq 2 ] && grep -q "lower" err.txt && [ ! -e x.csv ]'
grep -v 'ElbowWidth' "$d/Test.vsk" > noelbow.vsk
"$gk" angles "$d/Movement_trial.c3d" --subject noelbow.vsk --body full --out ne.csv 2>err.txt; rc=$?
check "a missing upper-body measurement takes its default and says so" '[ $rc -eq 0 ] && grep -q "upper-body defaults (0) used for: LeftElbowWidth, RightElbowWidth" err.txt'

grep -v 'NAME="LeftKneeWidth"' "$d/Test.vsk" > noknee.vsk
"$gk" angles "$d/Movement_trial.c3d" --subject noknee.vsk --out x.csv 2>err.txt; rc=$?
check "a missing measurement fails with one line naming it" '[ $rc -eq 1 ] && [ $(wc -l < err.txt) -eq 1 ] && grep -q "LeftKneeWidth" err.txt && [ ! -e x.csv ]'
"$gk" angles 2>err.txt; rc=$?
check "no trial is a usage error" '[ $rc -eq 2 ]'
"$gk" angles "$d/Movement_trial.c3d" --subject "$d/Test.txt" 2>err.txt; rc=$?
check "a subject file that is neither .vsk nor .json is a usage error" '[ $rc -eq 2 ]'
exit $fail
