#!/usr/bin/env bash
# The gaitkin executable does not load Ceres, run by ctest:
#   test_no_ceres.sh GAITKIN STATIC(ON|OFF) [CERES_PROGRAM]
# Its gom path (--method gom|segment) uses the analytic and per-segment solvers, whose headers
# do not include Ceres (docs/architecture.md), so no subcommand loads Ceres's twenty shared
# libraries. Debian's CMake package links Ceres itself statically (libceres.a), so readelf
# shows Ceres as its dependencies (glog, gflags, SuiteSparse, LAPACK; libceres where it is a
# shared library) and nm as ceres:: symbols. With STATIC=ON (GAITKIN_CLI_STATIC, the static
# libraries found) gaitkin must need no shared library at all. CERES_PROGRAM (test_gom, built
# when Ceres was found) solves with Ceres: the same checks must find Ceres there, so they can
# fail.
set -u
gk=$1; static=$2; user=${3:-}
fail=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAILED: $1"; fail=1; fi; }
pattern="libceres|libglog|libgflags|libcholmod|libspqr|libcxsparse|liblapack|libgfortran"
needed() { readelf -d "$1" 2>/dev/null | grep NEEDED; }
ceres_symbols() { nm -C "$1" 2>/dev/null | grep -c "ceres::"; }

check "readelf reads the executable" 'readelf -h "$gk" > /dev/null'
check "nm reads its symbols (not stripped: the ceres:: check below means something)" 'nm -C "$gk" 2>/dev/null | grep -q "gaitkin::cli::"'
if [ "$static" = ON ]; then
  check "the executable is static: no program interpreter, no DT_NEEDED entry" '! readelf -l "$gk" | grep -q "program interpreter" && [ -z "$(needed "$gk")" ]'
else
  check "the executable is dynamic: libstdc++ among its DT_NEEDED entries" 'needed "$gk" | grep -q "libstdc++"'
fi
check "no DT_NEEDED entry of the executable names Ceres or its libraries" '! needed "$gk" | grep -Eq "$pattern"'
check "the executable holds no ceres:: code" '[ "$(ceres_symbols "$gk")" = 0 ]'
if [ -n "$user" ]; then
  check "the same readelf check finds Ceres's libraries in a program that solves with Ceres" 'needed "$user" | grep -q libglog'
  check "the same nm check finds ceres:: code in it" '[ "$(ceres_symbols "$user")" -gt 0 ]'
fi
exit $fail
