#!/usr/bin/env bash
# The include rules of docs/architecture.md, checked on every public header under ROOT/include:
# - each folder includes only the folders its row of the table below allows (the one-way data
#   flow: foundation -> pig, signal -> stats, kinect -> io, gom);
# - no core header (outside io/ and gom/) includes an io/ or gom/ header, touches files or
#   the XML and JSON libraries;
# - only gom/ includes Ceres.
# usage: check_includes.sh ROOT     exit 0 when every rule holds, 1 with one line per breach.
set -u
inc="$1/include/gaitkin"
[ -d "$inc" ] || { echo "check_includes.sh: no include/gaitkin under '$1'"; exit 2; }
cd "$inc" || exit 2
# One pass over every #include line of every header (file:line:text), judged by awk.
find . -name '*.hpp' | sed 's@^\./@@' | sort >/tmp/gaitkin_headers.$$
count=$(wc -l </tmp/gaitkin_headers.$$)
xargs grep -HnE '^[[:space:]]*#[[:space:]]*include' </tmp/gaitkin_headers.$$ | awk -v count="$count" '
  # Domain of a header path relative to include/gaitkin: its folder, "foundation" for the
  # top-level headers and detail/, "umbrella" for the per-folder umbrella headers.
  function domain(p) {
    if (p ~ /^(pig|signal|stats|kinect|io|gom)\//) { sub(/\/.*/, "", p); return p }
    if (p ~ /^(gaitkin|pig|signal|stats|kinect|io|gom)\.hpp$/) return "umbrella"
    return "foundation"
  }
  BEGIN {
    # The domains each domain may include besides itself (and the standard library, Eigen).
    allow["foundation"] = " foundation "
    allow["pig"] = " foundation "
    allow["signal"] = " foundation "
    allow["stats"] = " foundation signal "
    allow["kinect"] = " foundation pig "
    allow["gom"] = " foundation pig signal "
    allow["io"] = " foundation pig signal stats kinect "
    allow["umbrella"] = " foundation pig signal stats kinect io gom umbrella "
    fail = 0
  }
  {
    file = $0; sub(/:.*/, "", file)
    text = $0; sub(/^[^:]*:[0-9]+:/, "", text)
    d = domain(file)
    core = (d != "io" && d != "gom" && d != "umbrella") || file == "gaitkin.hpp"
    if (match(text, /[<"]gaitkin\/[^">]+[">]/)) {
      target = substr(text, RSTART + 9, RLENGTH - 10)
      td = domain(target)
      # io/model_json.hpp reads chain models: it may include gom/model.hpp (Eigen only).
      exception = file == "io/model_json.hpp" && target == "gom/model.hpp"
      if (td != d && index(allow[d], " " td " ") == 0 && !exception) {
        print file " (" d ") includes gaitkin/" target " (" td "): not allowed for " d; fail = 1
      }
      if (core && target ~ /^(io|gom)([\/.])/) { print "core header includes io/ or gom/: " file; fail = 1 }
    }
    if (core && text ~ /[<"](fstream|cstdio|filesystem|pugixml\.hpp|nlohmann\/)/) {
      print "core header touches files or I/O libraries: " file; fail = 1
    }
    if (d != "gom" && text ~ /[<"]ceres\//) { print "Ceres outside gom/: " file; fail = 1 }
  }
  END {
    if (!fail) print "include rules hold for " count " headers"
    exit fail
  }'
status=$?
rm -f /tmp/gaitkin_headers.$$
exit $status
