#!/usr/bin/env bash
# Installs the Debian/Ubuntu packages gaitkin needs, only those that are missing.
# Sourced by scripts/test.sh and scripts/demo.sh; safe to run on its own.
set -euo pipefail

GAITKIN_PACKAGES=(
  cmake ninja-build g++ pkg-config
  libeigen3-dev      # gaitkin::core
  libpugixml-dev     # gaitkin::io (.vsk XML)
  nlohmann-json3-dev # gaitkin::io (JSON subject and model files)
  libceres-dev       # gaitkin::gom (global optimisation)
  catch2             # tests (Catch2 2.13)
  libcli11-dev       # the gaitkin command's parser (CLI11)
  libsqlite3-dev     # gaitkin batch's database
  sqlite3 parallel   # its tests: the sqlite3 shell, GNU parallel running shards
  slurm-wlm          # and a one-node Slurm cluster running its job array (scripts/slurm_local.sh)
  chromium           # gaitkin report's test renders the page in headless Chromium
  libbenchmark-dev   # benchmarks/
  clang-format       # the style check
  python3-dev pybind11-dev      # the Python package (python/)
  python3-numpy python3-pytest  # its tests
  python3-scipy                 # its tests and benchmark compare with scipy
)

missing=()
for p in "${GAITKIN_PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "deps: all packages present"
  exit 0
fi

echo "deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null 2>&1 || { echo "deps: need root or sudo to install ${missing[*]}" >&2; exit 1; }
  SUDO="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
# Ubuntu 22.04 has Chromium only as a snap (its apt package just installs the snap): there the
# report's browser test needs `snap install chromium` (README), and the rest installs from apt.
install=()
for p in "${missing[@]}"; do
  if [ "$p" = chromium ] && ! apt-cache show chromium >/dev/null 2>&1; then
    echo "deps: no apt package chromium here (Ubuntu: snap install chromium); the report's browser test needs it" >&2
    continue
  fi
  install+=("$p")
done
[ ${#install[@]} -eq 0 ] || $SUDO apt-get install -y -qq --no-install-recommends "${install[@]}"
