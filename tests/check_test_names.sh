#!/usr/bin/env bash
# Every Catch2 TEST_CASE name must survive catch_discover_tests: CMake splits a name at ';',
# and a '[' or ']' unbalanced in the name merges the names after it into one ctest entry that
# runs nothing (tests/CMakeLists.txt, gaitkin_add_test). Fails listing the offending names.
set -u
dir=${1:-$(dirname "$0")}
bad=$(grep -hoE '(TEST_CASE|TEMPLATE_TEST_CASE|SCENARIO)\("[^"]*[][;\\][^"]*"' "$dir"/*.cpp)
if [ -n "$bad" ]; then
  echo "test names with ';', '[', ']' or '\\' (ctest cannot run them):"
  echo "$bad"
  exit 1
fi
echo "test names: none with ';', '[', ']' or '\\'"
