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

# Domain of a header path relative to include/gaitkin: its folder, "foundation" for the
# top-level headers and detail/, "umbrella" for the per-folder umbrella headers.
domain_of() {
  case "$1" in
    pig/* | signal/* | stats/* | kinect/* | io/* | gom/*) echo "${1%%/*}" ;;
    gaitkin.hpp | pig.hpp | signal.hpp | stats.hpp | kinect.hpp | io.hpp | gom.hpp) echo umbrella ;;
    *) echo foundation ;;
  esac
}
# The domains a domain may include (besides itself and the standard library and Eigen).
allowed() {
  case "$1" in
    foundation) echo "foundation" ;;
    pig) echo "foundation" ;;
    signal) echo "foundation" ;;
    stats) echo "foundation signal" ;;
    kinect) echo "foundation pig" ;;
    gom) echo "foundation pig signal" ;;
    io) echo "foundation pig signal stats kinect" ;;
    umbrella) echo "foundation pig signal stats kinect io gom umbrella" ;;
  esac
}
# io/model_json.hpp reads chain models: it may include gom/model.hpp, which needs Eigen only.
exception() { [ "$1" = io/model_json.hpp ] && [ "$2" = gom/model.hpp ]; }

fail=0
count=0
while IFS= read -r f; do
  rel=${f#"$inc"/}
  d=$(domain_of "$rel")
  ok="$d $(allowed "$d")"
  count=$((count + 1))
  while IFS= read -r target; do
    [ -n "$target" ] || continue
    td=$(domain_of "$target")
    if [[ " $ok " != *" $td "* ]] && ! exception "$rel" "$target"; then
      echo "$rel ($d) includes gaitkin/$target ($td): not allowed for $d"
      fail=1
    fi
  done < <(sed -nE 's@^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"]gaitkin/([^">]+)[">].*@\1@p' "$f")
  if [ "$d" != io ] && [ "$d" != gom ] && [ "$d" != umbrella ] || [ "$rel" = gaitkin.hpp ]; then
    if grep -nE '#[[:space:]]*include *[<"]gaitkin/(io|gom)[/.]' "$f"; then
      echo "core header includes io/ or gom/: $rel"; fail=1
    fi
    if grep -nE '#[[:space:]]*include *<(fstream|cstdio|filesystem|pugixml.hpp|nlohmann/)' "$f"; then
      echo "core header touches files or I/O libraries: $rel"; fail=1
    fi
  fi
  if [ "$d" != gom ] && [ "$rel" != gom.hpp ] && grep -nE '#[[:space:]]*include *[<"]ceres/' "$f"; then
    echo "Ceres outside gom/: $rel"; fail=1
  fi
done < <(find "$inc" -name '*.hpp' | sort)

[ $fail -eq 0 ] && echo "include rules hold for $count headers"
exit $fail
