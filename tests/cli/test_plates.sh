#!/usr/bin/env bash
# CLI tests of `gaitkin plates`, `gaitkin angles --kinetics` and the force plates in
# `gaitkin info`, run by ctest:
#   test_plates.sh GAITKIN DATA_DIR WORK_DIR
# The per-frame forces and moments are checked against Vicon Nexus's own GroundReactionForce
# and GroundReactionMoment of Movement_trial (stored in the same file, read with `convert`).
set -u
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh" "$@"

mv="$data/vicon-pig/Movement_trial.c3d"
"$gk" plates "$mv" --per frame -o frames.csv 2>err.txt; rc=$?
check "plates --per frame succeeds" '[ $rc -eq 0 ]'
check "header as documented" '[ "$(head -1 frames.csv)" = "plate,frame,sample,time,Fx,Fy,Fz,Mx,My,Mz,COPx,COPy,COPz,Tz" ]'
check "4 plates x 323 frames" '[ $(wc -l < frames.csv) -eq 1293 ]'
check "frame, first sample and time of a row" 'grep -q "^4,755,541,0.5," frames.csv'
# Vicon's right GRF (N/kg, plate 4) and GRM (N.mm/kg) against plate 4 / 85 kg, every frame
# Vicon wrote.
"$gk" convert "$mv" vicon.csv 2>/dev/null
paste -d, <(column frame vicon.csv) <(column RGroundReactionForce_Z vicon.csv) \
  <(column RGroundReactionMoment_X vicon.csv) > vicon_r.csv
awk -F, '$1==4 {print $2","$7","$8}' frames.csv > ours_r.csv
worst=$(paste -d, vicon_r.csv ours_r.csv | awk -F, '$2!="" { n++; d=$5/85-$2; if (d<0) d=-d; if (d>f) f=d; e=$6/85-$3; if (e<0) e=-e; if (e>m) m=e } END { printf "%d %g %g", n, f, m }')
echo "frames compared, max |GRF_Z| error (N/kg), max |GRM_X| error (N.mm/kg): $worst"
check "plate 4 equals Vicon's RGroundReactionForce_Z and RGroundReactionMoment_X" \
  'echo "$worst" | awk "{ exit !(\$1 >= 100 && \$2 < 2e-5 && \$3 < 2e-3) }"'
check "centre of pressure empty below the threshold" 'awk -F, "\$1==4 && \$2==700" frames.csv | grep -q ",,,,$"'
check "centre of pressure on plate 4 while loaded" \
  'awk -F, "\$1==4 && \$11!=\"\" { if (\$11<702.6 || \$11>1002.7 || \$12<-7.5 || \$12>492.6 || \$13<583.81 || \$13>583.82) bad=1; n++ } END { exit !(n>50 && !bad) }" frames.csv'
check "contacts on stderr" 'grep -q "plates: 4 contacts above 20 N" err.txt && grep -q "plate 4  Right frames 737-820" err.txt'
check "the ORIGIN convention is noted once for all plates" '[ $(grep -c "ORIGIN z is 41" err.txt) -eq 1 ] && grep -q "plates 1, 2, 3, 4: FORCE_PLATFORM:ORIGIN" err.txt'

"$gk" plates "$mv" > samples.csv 2>/dev/null
check "per sample by default: 4 plates x 2907 samples" '[ $(wc -l < samples.csv) -eq 11629 ]'
check "a sample's fractional frame (695 + 1/9) and time (1/1080 s)" \
  'sed -n 3p samples.csv | awk -F, "{ d=\$4-1/1080; exit !(\$1==1 && \$2==695+1/9 && \$3==2 && d<1e-15 && d>-1e-15) }"'

"$gk" plates "$mv" --threshold 2000 --per frame -o high.csv 2>err.txt
check "--threshold: no centre of pressure and no contact above 2000 N" \
  '[ -z "$(column COPx high.csv | grep -v "^$")" ] && grep -q "0 contacts above 2000 N" err.txt'

# Errors: one line, non-zero exit, nothing written.
"$gk" convert "$mv" markers.csv 2>/dev/null
"$gk" plates markers.csv -o none.csv 2>err.txt; rc=$?
check "a trial without plates is refused" '[ $rc -ne 0 ] && grep -q "has no force plates" err.txt && [ ! -e none.csv ]'
"$gk" plates "$mv" --threshold -5 2>err.txt; rc=$?
check "a negative threshold is refused" '[ $rc -ne 0 ] && grep -q "expected a number greater than 0" err.txt'
"$gk" plates "$mv" --per stride 2>err.txt; rc=$?
check "--per takes sample or frame" '[ $rc -ne 0 ] && grep -q "expected one of sample, frame" err.txt'
cp "$mv" copy.c3d
"$gk" plates copy.c3d -o copy.c3d 2>err.txt; rc=$?
check "never overwrites its input" '[ $rc -ne 0 ] && cmp -s copy.c3d "$mv"'

# info lists the plates and the contacts.
"$gk" info "$mv" > info.txt
check "info lists 4 plates with type and channels" 'grep -q "force plates 4" info.txt && grep -q "plate 4  type 2  channels Force.Fx4" info.txt'
check "info lists the contacts" 'grep -q "contacts    4" info.txt && grep -q "plate 1  Left  frames 925-1017" info.txt'
"$gk" info "$mv" --json > info.json
check "info --json has force_plates and contacts" 'grep -q "\"force_plates\"" info.json && grep -q "\"contacts\"" info.json'
# angles --kinetics against Vicon's own kinetics of the same trial (Nexus used plates 4 and 1).
vsk="$data/vicon-pig/Test.vsk"
"$gk" angles "$mv" --subject "$vsk" --kinetics --plate-feet A,X,X,A -o kin.csv 2>err.txt; rc=$?
check "angles --kinetics succeeds" '[ $rc -eq 0 ]'
check "kinetic columns follow the joint centres, left before right" \
  'head -1 kin.csv | grep -q ",RAJC_Z,LGroundReactionForce_X,LGroundReactionForce_Y,LGroundReactionForce_Z,RGroundReactionForce_X," && head -1 kin.csv | grep -q ",LHipPower_Z,RHipPower_X,RHipPower_Y,RHipPower_Z$"'
check "128 columns" '[ $(head -1 kin.csv | tr , "\n" | wc -l) -eq 128 ]'
# --body full --kinetics: the upper body's and the trunk's kinetics after the lower body's.
"$gk" angles "$mv" --subject "$vsk" --body full --kinetics --plate-feet A,X,X,A -o kinf.csv 2>err.txt; rc=$?
check "--body full --kinetics: 290 columns, the upper body's kinetics last" \
  '[ $rc -eq 0 ] && [ $(head -1 kinf.csv | tr , "\n" | wc -l) -eq 290 ] && head -1 kinf.csv | grep -q ",RHipPower_Z,LWristForce_X," && head -1 kinf.csv | grep -q ",RWaistPower_Z$"'
ucols="LWristForce_Y,RElbowMoment_X,LShoulderMoment_X,RShoulderForce_Z,LWaistMoment_X,RWaistForce_Z,LShoulderPower_Z"
"$gk" agree "$mv" kinf.csv --columns "$ucols" --format csv > agree_upper.csv
# RMSE against Vicon's, in each output's units: at most 0.1 % of the ranges (0.11 N/kg, 30 and
# 183 N.mm/kg, 0.057 W/kg for the arm's outputs; 2614 N.mm/kg and 8.45 N/kg for the waist).
upper_ok() { awk -F, 'NR==1 { for (i = 1; i <= NF; i++) { if ($i == "rmse") c = i; if ($i == "column") k = i } next }
                 { lim["LWristForce_Y"] = 1e-4; lim["RElbowMoment_X"] = 0.03; lim["LShoulderMoment_X"] = 0.18;
                   lim["RShoulderForce_Z"] = 8e-4; lim["LWaistMoment_X"] = 2.6; lim["RWaistForce_Z"] = 8e-3;
                   lim["LShoulderPower_Z"] = 6e-5
                   if ($k == "average") next
                   if (!($k in lim) || $c == "" || $c > lim[$k]) bad = 1; n++ }
                 END { exit bad || !c || n != 7 }' agree_upper.csv; }
check "upper-body kinetics equal Vicon's (RMSE within 0.1 % of each range)" upper_ok
check "contacts and the windows on stderr" 'grep -q "plate 4  Right frames 737-820  used, ground reaction over frames 719-820" err.txt && grep -q "plate 2  -     frames 861-946  not used: the plate is set Invalid" err.txt'
# worst |ours - Vicon| / Vicon's range for one column
worst() { paste -d, <(column "$1" vicon.csv) <(column "$1" kin.csv) | awk -F, '$1!="" && $2!="" { d=$2-$1; if (d<0) d=-d; if (d>e) e=d; if (n==0||$1<lo) lo=$1; if (n==0||$1>hi) hi=$1; n++ } END { printf "%d %g", n, e/(hi-lo) }'; }
for c in RGroundReactionForce_Z LNormalisedGRF_Y RKneeMoment_X LHipMoment_Y RAnklePower_Z LKneeForce_Z; do
  w=$(worst $c); echo "$c frames, max error / range: $w"
  check "$c equals Vicon's (max error under 1 % of its range)" 'echo "$w" | awk "{ exit !(\$1 >= 100 && \$2 < 0.01) }"'
done
check "the ground reaction to float precision" 'worst RGroundReactionForce_Z | awk "{ exit !(\$2 < 1e-6) }"'
"$gk" angles "$mv" --subject "$vsk" --kinetics --plate-feet A,X,X,A -o kin.c3d 2>/dev/null && "$gk" info kin.c3d > kin_info.txt
check "a .c3d output stores them as forces, moments and powers" 'grep -q "RKneeMoment  *moment" kin_info.txt && grep -q "LNormalisedGRF  *force" kin_info.txt && grep -q "RHipPower  *power" kin_info.txt'
"$gk" angles markers.csv --subject "$vsk" --kinetics -o none.csv 2>err.txt; rc=$?
check "--kinetics without force plates is refused" '[ $rc -ne 0 ] && grep -q "needs force plates" err.txt && [ ! -e none.csv ]'
"$gk" angles "$mv" --subject "$vsk" --kinetics --plate-feet A,Q -o none.csv 2>err.txt; rc=$?
check "--plate-feet takes auto, left, right, invalid" '[ $rc -ne 0 ] && grep -q "expected auto, left, right or invalid" err.txt'
"$gk" angles "$mv" --subject "$vsk" --kinetics --plate-feet A,A,A,A,A -o none.csv 2>err.txt; rc=$?
check "--plate-feet with more settings than plates is refused" '[ $rc -ne 0 ] && grep -q "5 settings for the trial.s 4 plates" err.txt'
"$gk" angles "$mv" --subject "$vsk" --grf-window contact -o none.csv 2>err.txt; rc=$?
check "--grf-window goes with --kinetics" '[ $rc -ne 0 ] && grep -q "goes with --kinetics" err.txt'
exit $fail
