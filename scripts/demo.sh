#!/usr/bin/env bash
# The README's main-job command: installs what is missing, builds Release, and computes the
# Plug-in-Gait angles (lower and full body) of the bundled Vicon Nexus trial (tests/data/vicon-pig:
# Movement_trial.c3d with the subject's Test.vsk), then checks them against Vicon's own outputs.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/deps.sh
py=/usr/bin/python3
[ -x "$py" ] || py=$(command -v python3)
cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release -DGAITKIN_CLI_CXX_FLAGS= \
  -DGAITKIN_PYTHON_CXX_FLAGS= -DPython3_EXECUTABLE="$py" >/dev/null
cmake --build build/release -j "$(nproc 2>/dev/null || echo 2)" --target gaitkin_cli kinect_render

gk=build/release/examples/cli/gaitkin
data=tests/data/vicon-pig
mkdir -p out
echo "== gaitkin angles $data/Movement_trial.c3d --subject $data/Test.vsk"
"$gk" angles "$data/Movement_trial.c3d" --subject "$data/Test.vsk" --out out/angles.csv \
  --summary --stats > out/angles_summary.txt
echo
echo "Range of each angle over the trial (degrees):"
grep -E '^(column|[LR][A-Za-z]+Angles_)' out/angles_summary.txt
echo
cols=$(head -1 out/angles.csv | tr ',' '\n' | grep Angles_ | paste -sd, -)
"$gk" agree "$data/Movement_trial.c3d" out/angles.csv --columns "$cols" --format csv > out/agreement_with_vicon.csv
worst=$(awk -F, 'NR==1 { for (i = 1; i <= NF; i++) if ($i == "rmse") c = i; next }
                 $1 != "average" { if ($c > w) w = $c } END { printf "%.2g", w }' out/agreement_with_vicon.csv)
n=$(echo "$cols" | tr ',' '\n' | wc -l)
echo "Against Vicon Nexus's own angles stored in the trial: largest RMSE $worst deg over $n components"
echo
echo "== gaitkin angles ... --kinetics: ground reaction, joint forces, moments and powers"
echo "   (the trial's force plates; Nexus used plates 4 and 1: --plate-feet A,X,X,A)"
"$gk" angles "$data/Movement_trial.c3d" --subject "$data/Test.vsk" --kinetics --plate-feet A,X,X,A \
  --out out/kinetics.csv 2> out/kinetics.log
grep -E "^(angles: kinetics|  plate)" out/kinetics.log
kcols=$(head -1 out/kinetics.csv | tr ',' '\n' | grep -E '(Force|GRF|Moment|Power)_' | paste -sd, -)
"$gk" agree "$data/Movement_trial.c3d" out/kinetics.csv --columns "$kcols" --format csv > out/agreement_kinetics_with_vicon.csv
echo "Against Vicon Nexus's own kinetics stored in the trial, largest RMSE per kind:"
awk -F, 'NR==1 { for (i = 1; i <= NF; i++) if ($i == "rmse") c = i; next }
         $1 == "average" { next }
         { k = $1 ~ /Ground|GRF/ ? "ground reaction (N/kg, %BW, N.mm/kg)" : $1 ~ /Force/ ? "joint forces (N/kg)" : $1 ~ /Moment/ ? "joint moments (N.mm/kg)" : "joint powers (W/kg)";
           if ($c > w[k]) w[k] = $c }
         END { for (k in w) printf "  %-40s %.2g\n", k, w[k] }' out/agreement_kinetics_with_vicon.csv | sort
echo

echo "== gaitkin angles ... --body full --segments: head, thorax, neck, spine, shoulders, elbows,"
echo "   wrists, the nineteen segments and the centre of mass"
"$gk" angles "$data/Movement_trial.c3d" --subject "$data/Test.vsk" --body full --segments \
  --out out/full_body.csv 2> out/full_body.log
ucols=$(head -1 out/full_body.csv | tr ',' '\n' | grep -E '^[LR](Head|Thorax|Neck|Spine|Shoulder|Elbow|Wrist)Angles_' | paste -sd, -)
"$gk" agree "$data/Movement_trial.c3d" out/full_body.csv --columns "$ucols,CentreOfMass_X,CentreOfMass_Y,CentreOfMass_Z" \
  --format csv > out/agreement_full_body_with_vicon.csv
awk -F, 'NR==1 { for (i = 1; i <= NF; i++) if ($i == "rmse") c = i; next }
         $1 == "average" { next }
         $1 ~ /Angles/ { if ($c > a) a = $c; n++ }
         $1 ~ /CentreOfMass/ { if ($c > m) m = $c }
         END { printf "Against Vicon: largest RMSE %.2g deg over %d upper-body angle components;\n", a, n;
               printf "centre of mass RMSE at most %.2g mm (a known miss: docs/plugin_gait.md)\n", m }' \
  out/agreement_full_body_with_vicon.csv
echo

echo "== the same trial by global optimisation with joint constraints (Lu & O'Connor 1999),"
echo "   the model calibrated on $data/Static_trial.c3d"
if "$gk" angles "$data/Movement_trial.c3d" --subject "$data/Test.vsk" --static "$data/Static_trial.c3d" \
     --method gom --stats --out out/angles_gom.csv 2> out/angles_gom.log; then
  grep -E "^(gom model|solve):" out/angles_gom.log
  "$gk" agree "$data/Movement_trial.c3d" out/angles_gom.csv --columns "$cols" --format csv > out/agreement_gom_with_vicon.csv
  echo "RMSE against Vicon's Plug-in-Gait, flexion components (deg; no target, docs/gom.md says why they differ):"
  awk -F, 'NR==1 { for (i = 1; i <= NF; i++) if ($i == "rmse") c = i; next }
           $1 ~ /(Hip|Knee|Ankle)Angles_X/ { printf "  %-16s %6.2f\n", $1, $c }' out/agreement_gom_with_vicon.csv
else
  echo "demo.sh: global optimisation failed: $(tail -1 out/angles_gom.log)" >&2
  exit 1
fi
echo
echo "== how far from level walking: norms from sample_03's two walking trials (Vicon's angles),"
echo "   the Gait Profile Score (Baker 2009) of the stair descent against them"
s3=tests/data/c3d-formats/sample_03
"$gk" norms build "$s3/gait-pig-nz.c3d" "$s3/gait-pig.c3d" -o out/norms.json 2> out/norms.log
tail -1 out/norms.log
"$gk" cycles out/angles.csv --trial "$data/Movement_trial.c3d" -o out/cycles.csv \
  --summary out/summary.json --norms out/norms.json 2> out/cycles.log
grep "GPS" out/cycles.log
echo

echo "== the clinical report: out/report.html (self-contained HTML; open it in any browser)"
"$gk" report "$data/Movement_trial.c3d" --subject "$data/Test.vsk" --norms out/norms.json \
  --title "Gait analysis report: the bundled Vicon trial against sample_03's walking norms" \
  -o out/report.html 2> out/report.log
tail -1 out/report.log
echo

echo "== a batch: the bundled trials (and one truncated copy, which fails and is recorded) into SQLite"
mkdir -p out/batch
head -c 100000 "$data/Movement_trial.c3d" > out/batch/truncated.c3d
printf 'trial,subject,static,visit,condition\n%s,%s,%s,V1,stairs\ntruncated.c3d,%s,,V1,stairs\n' \
  "$(pwd)/$data/Movement_trial.c3d" "$(pwd)/$data/Test.vsk" "$(pwd)/$data/Static_trial.c3d" \
  "$(pwd)/$data/Test.vsk" > out/batch/manifest.csv
rm -f out/results.sqlite out/results.sqlite-wal out/results.sqlite-shm
"$gk" batch out/batch/manifest.csv -o out/results.sqlite --norms out/norms.json 2> out/batch.log || true
tail -1 out/batch.log
echo

echo "== the thesis's accuracy analysis on a rendered Kinect v2 recording (examples/kinect_render;"
echo "   rendered data, not a real Kinect: docs/kinect.md). IR markers tracked (gaitkin kinect),"
echo "   Plug-in-Gait on them, global optimisation on them (calibrated on a rendered standing"
echo "   trial, tracked the same way) and the Kinect skeleton's own angles, each against"
echo "   Plug-in-Gait on the rendered truth"
kw=out/kinect_walk
ks=out/kinect_static
build/release/examples/kinect_render "$kw" --frames 60 --start 3000 --end 1500 --skeleton-error 20 \
  --seed 1 --occlude LKNE:20:24 --overwrite 2> out/kinect_render.log
tail -1 out/kinect_render.log
build/release/examples/kinect_render "$ks" --frames 10 --start 2200 --standing --skeleton-error 20 \
  --seed 2 --overwrite 2> out/kinect_render_static.log
tail -1 out/kinect_render_static.log
"$gk" kinect "$kw" --frame gait --out out/kinect_markers.csv 2> out/kinect_track.log
"$gk" kinect "$ks" --frame gait --out out/kinect_static_markers.csv 2> out/kinect_track_static.log
awk '/frames tracked/ { n++; if ($2 + 0 < m || m == "") m = $2 + 0 } END { printf "tracked: %d landmarks, the least seen in %d of 60 frames (LKNE, hidden for 4)\n", n, m }' out/kinect_track.log
"$gk" angles "$kw/truth.csv" --subject "$kw/subject.json" --up +z --out out/kinect_truth_angles.csv 2> /dev/null
"$gk" angles out/kinect_markers.csv --subject "$kw/subject.json" --up +z --out out/kinect_ir_angles.csv 2> /dev/null
kgom=(out/kinect_markers.csv --subject "$kw/subject.json" --static out/kinect_static_markers.csv
      --method gom --no-heel --up +z)
"$gk" angles --kinect-skeleton "$kw/skeleton.csv" --out out/kinect_skeleton_angles.csv 2> /dev/null
kcols=LPelvisAngles_X,RHipAngles_X,RHipAngles_Y,RKneeAngles_X,RAnkleAngles_X,LHipAngles_X,LKneeAngles_X,LAnkleAngles_X
# One block of columns per variant.
variants=(ir gom skeleton)
titles=(" IR markers + Plug-in-Gait" " IR markers + constraints (gom)" " Kinect skeleton (chapter 2)")
if ! "$gk" angles "${kgom[@]}" --out out/kinect_gom_angles.csv 2> out/kinect_gom.log ||
   ! "$gk" angles "${kgom[@]}" --smooth --out out/kinect_gom_smooth_angles.csv 2> out/kinect_gom_smooth.log; then
  echo "demo.sh: global optimisation of the IR markers failed: $(tail -1 out/kinect_gom.log) $(tail -1 out/kinect_gom_smooth.log)" >&2
  exit 1
fi
files=()
for v in "${variants[@]}" gom_smooth; do
  "$gk" agree out/kinect_truth_angles.csv "out/kinect_${v}_angles.csv" --columns "$kcols" --format csv \
    > "out/kinect_agreement_$v.csv"
done
for v in "${variants[@]}"; do files+=("out/kinect_agreement_$v.csv"); done
printf '%-15s' ""
for t in "${titles[@]}"; do printf '|%-31s' "$t"; done
printf '\n%-15s' angle
for t in "${titles[@]}"; do printf '|%7s %6s %8s %6s ' r CCC "ICC(A,1)" RMSE; done
printf '\n'
# Each agreement CSV has 18 columns: r, CCC, ICC(A,1) and RMSE are its 3rd, 6th, 9th and 15th.
paste -d, "${files[@]}" | awk -F, -v nb=${#files[@]} 'NR > 1 && $1 != "average" {
  printf "%-15s", $1
  for (b = 0; b < nb; b++) { o = 18 * b; printf "|%7.3f %6.3f %8.3f %6.2f ", $(o + 3), $(o + 6), $(o + 9), $(o + 15) }
  printf "\n" }'
mean_rmse() { awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "rmse") c = i; next }
                       $1 == "average" { printf "%.2f", $c; exit }' "$1"; }
echo "gom with --smooth (the whole walk at once, docs/gom.md): mean RMSE $(mean_rmse out/kinect_agreement_gom_smooth.csv) deg, per frame $(mean_rmse out/kinect_agreement_gom.csv) deg"
echo "(degrees; r undefined where the rendered angle is constant; pelvis tilt rests on SACR"
echo " estimated from the skeleton's SpineBase, as in the thesis)"
echo

echo "== the same from Python (examples/python/plugin_gait_example.py, import gaitkin)"
if cmake --build build/release -j "$(nproc 2>/dev/null || echo 2)" --target gaitkin_python >/dev/null 2>&1; then
  PYTHONPATH=build/release/python "$py" examples/python/plugin_gait_example.py tests/data
else
  echo "(skipped: the Python package is not configured; bash scripts/deps.sh installs what it needs)"
fi
echo

echo "demo: angles and joint centres: out/angles.csv (frame,time, twelve angles _X,_Y,_Z, six joint centres)"
echo "demo: the full body and its segments: out/full_body.csv, agreement out/agreement_full_body_with_vicon.csv"
echo "demo: the same by global optimisation: out/angles_gom.csv, agreement out/agreement_gom_with_vicon.csv"
echo "demo: agreement with Vicon per angle: out/agreement_with_vicon.csv"
echo "demo: kinetics (ground reaction, joint forces, moments, powers): out/kinetics.csv, agreement out/agreement_kinetics_with_vicon.csv"
echo "demo: norms and scores: out/norms.json, out/summary.json (spatiotemporal parameters, GVS, GPS)"
echo "demo: batch database: out/results.sqlite (docs/batch.md: schema and queries)"
echo "demo: the Kinect analysis: out/kinect_walk and out/kinect_static (recordings, truth.csv, subject.json), out/kinect_markers.csv, agreement out/kinect_agreement_{ir,gom,gom_smooth,skeleton}.csv"
echo "demo: the clinical report: out/report.html (open it: xdg-open out/report.html, or file://$(pwd)/out/report.html)"
echo "demo: more: build/release/examples/cli/gaitkin --help"
