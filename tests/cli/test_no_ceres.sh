#!/usr/bin/env bash
# The gaitkin executable does not load Ceres, run by ctest:  test_no_ceres.sh GAITKIN [MODULE]
# Only `angles --method gom|segment` needs Ceres, and it lives in the gom module that gaitkin
# dlopen()s for that path (docs/architecture.md); every other subcommand starts without Ceres's
# twenty shared libraries. Debian's CMake package links Ceres itself statically (libceres.a),
# so ldd shows Ceres as its dependencies (glog, gflags, SuiteSparse, LAPACK; libceres where it
# is a shared library) and nm as ceres:: symbols. With MODULE (the gom module, built when Ceres
# was found) the same checks must find Ceres there: they can fail.
set -u
gk=$1; module=${2:-}
fail=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAILED: $1"; fail=1; fi; }
pattern="libceres|libglog|libgflags|libcholmod|libspqr|libcxsparse|liblapack|libgfortran"
loads_ceres() { ldd "$1" | grep -E "$pattern"; }
ceres_symbols() { nm -C "$1" 2>/dev/null | grep -c "ceres::"; }

ldd "$gk" > ldd.txt 2>&1
check "ldd reads the executable (libstdc++ listed)" 'grep -q "libstdc++" ldd.txt'
check "the executable loads neither Ceres nor its libraries (glog, gflags, SuiteSparse, LAPACK)" '! loads_ceres "$gk"'
check "no DT_NEEDED entry of the executable names them" 'readelf -d "$gk" | grep -q NEEDED && ! readelf -d "$gk" | grep NEEDED | grep -Eq "$pattern"'
check "the executable holds no ceres:: code" '[ "$(ceres_symbols "$gk")" = 0 ]'
if [ -n "$module" ]; then
  check "the same ldd check finds Ceres's libraries in the gom module" 'loads_ceres "$module" | grep -q libglog'
  check "the same nm check finds ceres:: code in the gom module" '[ "$(ceres_symbols "$module")" -gt 0 ]'
fi
exit $fail
