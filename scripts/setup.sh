#!/usr/bin/env bash
# Installs the Debian packages seareq needs. Idempotent: silent when everything is already there.
set -euo pipefail
packages=(
  g++ cmake ninja-build
  libeigen3-dev libboost-dev libtbb-dev libtomlplusplus-dev libcli11-dev nlohmann-json3-dev
  liburdfdom-dev  # [robot] urdf (src/io/urdf.cpp)
  chromium  # headless rendering of report.html in tests/report/chromium_test.cpp
  libgtest-dev libgmock-dev libbenchmark-dev
  # the Python module (python/) and its tests and examples, for Debian's /usr/bin/python3
  python3-dev pybind11-dev python3-numpy python3-pandas python3-matplotlib python3-pytest
  clang libclang-rt-14-dev  # the fuzz preset: libFuzzer with ASan and UBSan (tests/fuzz)
  libmujoco-dev  # the dynamics oracle of tests/mujoco (a test dependency only)
  libopenmpi-dev openmpi-bin  # SEAREQ_MPI: `mpirun -n K seareq run` (src/study/ranks.cpp)
  libsqlite3-dev  # the resume journal of `seareq run --resume` (src/io/journal.cpp)
  sqlite3  # tests/apps/resume_test.sh and ranks_test.sh read the journal to kill a run at a chosen stage
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "setup: installing ${missing[*]}" >&2
sudo_cmd=""
[ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
$sudo_cmd apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
