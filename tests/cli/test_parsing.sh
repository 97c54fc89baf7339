#!/usr/bin/env bash
# CLI tests of the gaitkin command's parsing (CLI11), run by ctest:
#   test_parsing.sh GAITKIN DATA_DIR WORK_DIR
# --help and --version, -o, exit status 2 for every usage error, the refusal to write CSV to a
# terminal, and `gaitkin angles --config pipeline.ini` (docs/cli.md "The pipeline file").
set -u
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh" "$@"
d="$data/vicon-pig"; mv="$d/Movement_trial.c3d"
ls -a "$d" > data_before.txt

# ---- help and version ----------------------------------------------------------------------
"$gk" --help > help.txt; rc=$?
check "gaitkin --help lists every command" '[ $rc -eq 0 ] && for c in agree angles batch convert cycles events filter info kinect norms report version; do grep -q "^  $c  " help.txt || exit 1; done'
"$gk" > nohelp.txt 2>&1; rc=$?
check "gaitkin without a command prints the help and exits 2" '[ $rc -eq 2 ] && grep -q "^usage: gaitkin <command>" nohelp.txt'
for c in agree angles batch convert cycles events filter info kinect norms report version; do
  "$gk" $c --help > h_$c.txt; rc=$?
  check "gaitkin $c --help: usage line, exit 0" '[ $rc -eq 0 ] && grep -q "^usage: gaitkin $c" h_$c.txt && grep -q -- "-h,--help" h_$c.txt'
done
# Every option of a subcommand is listed with its explanation.
has_options() { local f=$1; shift; for o in "$@"; do grep -Eq "^  (-o,)?$o .*[a-z]" "$f" || { echo "  $f lacks $o"; return 1; }; done; }
check "angles --help explains every option" 'has_options h_angles.txt --config --out --subject --static --prefix --static-trial --stats --summary --fill-gaps --cutoff --order --method --knee --ankle --no-heel --model --threads --poses --kinect-skeleton --walking'
check "filter --help explains every option" 'has_options h_filter.txt --cutoff --order --type --fill-gaps --all-points'
check "kinect --help explains every option" 'has_options h_kinect.txt --out --markers --intrinsics --frame --method --undistortion --sacrum --walking'
check "agree --help explains every option" 'has_options h_agree.txt --columns --resample --offset --format --plot'
check "cycles --help explains every option" 'has_options h_cycles.txt --trial --points --out --plot --summary --norms'
check "batch --help explains every option" 'has_options h_batch.txt --out --jobs --shard --body --kinetics --fill-gaps --cutoff --order --points --up'
check "report --help explains every option" 'has_options h_report.txt --subject --static --prefix --norms --fill-gaps --points --title --up --out'
"$gk" norms build --help > h_norms_build.txt
check "norms build --help explains every option" 'has_options h_norms_build.txt --manifest --subject --static --prefix --points --subjects --up --out'
check "events --help explains every option" 'has_options h_events.txt --detect --out'
"$gk" --version > v1.txt; rc=$?
"$gk" version > v2.txt
check "--version prints what gaitkin version prints" '[ $rc -eq 0 ] && grep -Eq "^gaitkin [0-9]+\.[0-9]+\.[0-9]+$" v1.txt && cmp -s v1.txt v2.txt'

# ---- -o is --out ---------------------------------------------------------------------------
"$gk" angles "$mv" --subject "$d/Test.vsk" --out long.csv 2>/dev/null
"$gk" angles "$mv" --subject "$d/Test.vsk" -o short.csv 2>/dev/null
check "angles -o equals --out" '[ -s short.csv ] && cmp -s long.csv short.csv'
"$gk" events "$mv" -o ev.csv 2>/dev/null; "$gk" events "$mv" --out=ev2.csv 2>/dev/null
check "events -o equals --out=" '[ -s ev.csv ] && cmp -s ev.csv ev2.csv'
"$gk" convert "$mv" mv.csv 2>/dev/null
"$gk" cycles mv.csv --trial "$mv" -o cyc.csv 2>/dev/null
check "cycles -o" '[ -s cyc.csv ] && head -1 cyc.csv | grep -q "^side,cycle,percent"'
"$gk" angles "$mv" -o - 2>/dev/null | head -1 > dash.txt
check "angles -o - writes CSV to a pipe" 'grep -q "^frame,time,LPelvisAngles_X" dash.txt'

# ---- usage errors: exit 2, one line naming the subcommand ----------------------------------
usage() { "$@" > out.txt 2> err.txt; local rc=$?; [ $rc -eq 2 ] && [ $(wc -l < err.txt) -eq 1 ] && [ ! -s out.txt ]; }
check "unknown option" 'usage "$gk" angles "$mv" --bogus -o x.csv && grep -q "gaitkin angles: .*--bogus" err.txt'
check "an option of another subcommand (misplaced)" 'usage "$gk" info "$mv" --cutoff 6 && grep -q "gaitkin info: .*--cutoff 6" err.txt'
check "a subcommand option before the subcommand (misplaced)" 'usage "$gk" --json info "$mv" && grep -q -- "--json" err.txt'
check "--version after a subcommand is misplaced" 'usage "$gk" convert "$mv" x.csv --version'
check "unknown command" 'usage "$gk" frobnicate && grep -q "unknown command .frobnicate." err.txt'
check "a bad number" 'usage "$gk" filter "$mv" x.csv --cutoff abc && grep -q -- "--cutoff: expected a number greater than 0, got .abc." err.txt'
check "a number out of range" 'usage "$gk" angles "$mv" --threads 0 --method gom -o x.csv && grep -q -- "--threads: expected a whole number from 1 to 256" err.txt'
check "a fractional whole number" 'usage "$gk" cycles mv.csv --trial "$mv" --points 50.5 -o c.csv'
check "a choice out of range" 'usage "$gk" angles "$mv" --method xyz -o x.csv && grep -q "expected one of pig, gom, segment, got .xyz." err.txt'
check "a choice out of range (kinect --frame)" 'usage "$gk" kinect . --frame lab -o k.csv && grep -q "expected one of camera, gait" err.txt'
check "a missing input file" 'usage "$gk" info missing.c3d && grep -q "missing.c3d" err.txt'
check "too many positionals" 'usage "$gk" info "$mv" "$mv"'
check "an option without its value" 'usage "$gk" angles "$mv" -o'
check "angles: an output extension is refused before reading" 'usage "$gk" angles "$mv" -o x.trc && grep -q "x.trc" err.txt && [ ! -e x.trc ]'
check "angles: an output in a missing folder is refused before reading" 'usage "$gk" angles "$mv" -o nodir/x.csv && grep -q "nodir" err.txt'
check "angles never writes over its input" 'cp "$mv" self.c3d && usage "$gk" angles self.c3d -o self.c3d && cmp -s self.c3d "$mv"'

# ---- no CSV on a terminal ------------------------------------------------------------------
# script(1) (bsdutils) gives the command a pseudo-terminal as its stdout.
script -qec "\"$gk\" angles \"$mv\"; echo \"exit=\$?\"" /dev/null > tty.txt 2>&1
check "angles refuses to write CSV to a terminal, with a hint, exit 2" 'grep -q "not writing CSV to a terminal: give -o angles.csv" tty.txt && grep -q "exit=2" tty.txt && ! grep -q "^frame,time" tty.txt'
script -qec "\"$gk\" angles \"$mv\" -o - | head -c 10; echo; \"$gk\" angles \"$mv\" -o - > /dev/null 2>&1; echo \"exit=\$?\"" /dev/null > tty_dash.txt 2>&1
check "-o - still writes to a terminal when asked" 'grep -q "exit=0" tty_dash.txt'
script -qec "\"$gk\" angles \"$mv\" -o tty.csv; echo \"exit=\$?\"" /dev/null > tty_file.txt 2>&1
check "a terminal with -o FILE is fine" 'grep -q "exit=0" tty_file.txt && [ -s tty.csv ]'
check "no output file was invented next to the input" 'ls -a "$d" | cmp -s - data_before.txt'

# ---- the pipeline file ---------------------------------------------------------------------
cat > pipeline.ini <<'INI'
# gaitkin pipeline
[filter]
cutoff = 6
order = 2
[gaps]
fill-gaps = 10
[model]
method = pig
INI
"$gk" angles "$mv" --config pipeline.ini -o cfg.csv 2> cfg_err.txt; rc=$?
"$gk" angles "$mv" --cutoff 6 --order 2 --fill-gaps 10 -o cmd.csv 2>/dev/null
"$gk" angles "$mv" -o raw.csv 2>/dev/null
check "values from the file are used (same as on the command line)" '[ $rc -eq 0 ] && cmp -s cfg.csv cmd.csv && ! cmp -s cfg.csv raw.csv && grep -q "6 Hz at 120 Hz" cfg_err.txt && grep -q "filled" cfg_err.txt'
"$gk" angles "$mv" --config pipeline.ini --cutoff 8 -o cfg8.csv 2> cfg8_err.txt
"$gk" angles "$mv" --cutoff 8 --fill-gaps 10 -o cmd8.csv 2>/dev/null
check "the command line wins over the file" 'cmp -s cfg8.csv cmd8.csv && ! cmp -s cfg8.csv cfg.csv && grep -q "8 Hz at 120 Hz" cfg8_err.txt'
printf '[model]\nmethod = segment\nno-heel = true\n' > flag.ini
check "a flag from the file takes effect (no-heel with segment is refused)" 'usage "$gk" angles "$mv" --config flag.ini --subject "$d/Test.vsk" --static "$d/Static_trial.c3d" -o f.csv && grep -q "three points" err.txt'
printf '[model]\nknee = hinge\n' > knee.ini
"$gk" angles "$mv" --config knee.ini -o knee.csv 2>/dev/null; rc=$?
check "a gom key in the file does not stop --method pig (it does not apply)" '[ $rc -eq 0 ] && cmp -s knee.csv raw.csv'
printf '[model]\nsmooth = auto\n' > smooth.ini
"$gk" angles "$mv" --config smooth.ini -o smooth.csv 2>/dev/null; rc=$?
check "smooth in the file does not stop --method pig (it does not apply)" '[ $rc -eq 0 ] && cmp -s smooth.csv raw.csv'
printf '[filter]\ncutoff = 6\nwindow = hann\n' > unknown.ini
check "an unknown key is a usage error naming it" 'usage "$gk" angles "$mv" --config unknown.ini -o u.csv && grep -q "unknown key .window. in \[filter\]" err.txt && [ ! -e u.csv ]'
printf '[smoothing]\ncutoff = 6\n' > section.ini
check "an unknown section is a usage error" 'usage "$gk" angles "$mv" --config section.ini -o u.csv && grep -q "unknown section \[smoothing\]" err.txt'
printf 'cutoff = 6\n' > nosection.ini
check "a key outside a section is a usage error" 'usage "$gk" angles "$mv" --config nosection.ini -o u.csv && grep -q "outside a section" err.txt'
printf '[filter\ncutoff 6\n' > malformed.ini
check "a malformed file is a usage error" 'usage "$gk" angles "$mv" --config malformed.ini -o u.csv'
printf '[filter]\ncutoff = 6\nxy\n' > short.ini
check "a short line that is neither [section] nor key = value is a usage error" 'usage "$gk" angles "$mv" --config short.ini -o u.csv && grep -q "line 3 .xy." err.txt'
check "--order without --cutoff is refused" 'usage "$gk" angles "$mv" --order 4 -o u.csv'
printf '[filter]\norder = 4\n' > orderonly.ini
check "... and so is a file's [filter] order without a cutoff (it was silently ignored)" 'usage "$gk" angles "$mv" --config orderonly.ini -o u.csv && grep -q "pipeline file.s \[filter\] order goes with a cutoff" err.txt && [ ! -e u.csv ]'
printf '[filter]\ncutoff = fast\n' > badvalue.ini
check "a bad value in the file goes through the option's validator" 'usage "$gk" angles "$mv" --config badvalue.ini -o u.csv && grep -q -- "--cutoff: expected a number greater than 0, got .fast." err.txt'
check "a hexadecimal cut-off is refused (strtod read 0x10 as 16 Hz)" 'usage "$gk" angles "$mv" --cutoff 0x10 -o u.csv && grep -q "got .0x10." err.txt && [ ! -e u.csv ]'
printf '[filter]\ncutoff = 6\ncutoff = 7\n' > twice.ini
check "a key given twice is a usage error" 'usage "$gk" angles "$mv" --config twice.ini -o u.csv && grep -q "twice" err.txt'
check "a missing config file is a usage error" 'usage "$gk" angles "$mv" --config none.ini -o u.csv && grep -q "none.ini" err.txt'
printf '[model]\nthreads = 2\n' > notkey.ini
check "an option that is not a pipeline setting cannot come from the file" 'usage "$gk" angles "$mv" --config notkey.ini -o u.csv && grep -q "unknown key .threads." err.txt'

exit $fail
