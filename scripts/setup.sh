#!/usr/bin/env bash
# Installs every Debian package gaittune needs (idempotent: quick when all is present) and builds it.
# Usage: scripts/setup.sh [--no-build] [--build-dir DIR] [--sanitize] [--native] [--targets "t1 t2"]
#                         [--with-browser] [--with-fuzz]
#   --with-browser  also Debian's chromium (about 300 MB), which the browser test of report.html needs
#                   (scripts/test.sh passes it); gaittune itself needs only libjs-three to write reports.
#   --with-fuzz     also clang and its libFuzzer runtime, for scripts/fuzz.sh
#   --native        build with -march=x86-64-v3 (GAITTUNE_NATIVE: AVX2/FMA; docs/dynamics.md, "The native build")
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake ninja-build ccache pkg-config git
  libeigen3-dev
  libbullet-dev libbullet-extras-dev
  libnlopt-cxx-dev
  libceres-dev
  liburdfdom-dev libtinyxml-dev
  libassimp-dev
  libcli11-dev libyaml-cpp-dev nlohmann-json3-dev
  libsqlitecpp-dev libsqlite3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libtbb-dev
  gnuplot-nox
  libjs-three
  # scripts/results.sh writes docs/results.md with python3 (standard library only)
  python3
  # Open MPI: `mpirun -np K gaittune tune` (GAITTUNE_MPI); sqlite3 reads the stores in its ctest (mpi_identity)
  openmpi-bin libopenmpi-dev sqlite3
  # the Python module (python/, docs/python.md), its tests (pytest, NumPy) and examples/python (matplotlib, Optuna)
  pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib python3-optuna
)

for a in "$@"; do
  [ "$a" = --with-browser ] && packages+=(chromium)
  [ "$a" = --with-fuzz ] && packages+=(clang libclang-rt-14-dev)
done

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

build=1 build_dir=build sanitize=OFF native=OFF targets=""
while (($#)); do
  case "$1" in
    --no-build) build=0 ;;
    --build-dir) build_dir="$2"; shift ;;
    --sanitize) sanitize=ON ;;
    --native) native=ON ;;
    --targets) targets="$2"; shift ;;
    --with-browser | --with-fuzz) ;;  # handled with the package list above
    *) echo "setup: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
((build)) || exit 0

# Paths relative to the checkout in ccache's hashes, so a fresh clone elsewhere reuses the cache.
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}"
# Debug builds (the sanitizer build) embed the build folder in their debug info, so ccache would key them by folder
# and miss in every fresh clone; the debug info then names the folder of the first build, which nothing here reads.
export CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-1}"
build_type=Release extra=()
# The sanitizer build leaves out the Python module: an interpreter without the sanitizer runtime cannot load it.
[ "$sanitize" = ON ] && build_type=RelWithDebInfo extra=(-DGAITTUNE_PYTHON=OFF)
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE="$build_type" \
  -DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DGAITTUNE_SANITIZE="$sanitize" -DGAITTUNE_NATIVE="$native" "${extra[@]}" >/dev/null
# shellcheck disable=SC2086
cmake --build "$build_dir" -j"$(nproc)" ${targets:+--target $targets}
