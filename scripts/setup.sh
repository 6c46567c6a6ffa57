#!/usr/bin/env bash
# Installs every Debian package ukemi needs (idempotent: fast when already installed), then
# configures and builds into build/ (Release) — and, with --sanitize, build-asan/ (ASan+UBSan).
#
#   scripts/setup.sh              install + Release build
#   scripts/setup.sh --deps-only  install packages only
#   scripts/setup.sh --sanitize   also build the sanitizer tree
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  build-essential cmake ninja-build pkg-config git dpkg-dev patch liblapack-dev libblas-dev
  clang libclang-rt-14-dev clang-format clang-tidy
  libsimbody-dev liburdfdom-dev libassimp-dev libeigen3-dev coinor-libipopt-dev libcgal-dev libalglib-dev
  libegl-dev libgl-dev libegl1-mesa-dev libgl1-mesa-dri libglx-mesa0 mesa-utils
  libcli11-dev nlohmann-json3-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  ffmpeg libmujoco-dev
  dpkg-dev file
  zlib1g-dev parallel slurm-wlm munge
  jq universal-ctags
  libjs-three libjs-chart.js chromium
  libcairo2-dev fonts-dejavu-core
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
[ "${1:-}" = "--deps-only" ] && exit 0

JOBS=${JOBS:-$(nproc)}
# ukemi's Release Simbody with the armature patch (built once, ~6 min on 2 cores, then reused).
# UKEMI_SYSTEM_SIMBODY=1 skips it and builds against Debian's libsimbody-dev instead.
SIMBODY_ARGS=()
if [ "${UKEMI_SYSTEM_SIMBODY:-0}" = 1 ]; then
  SIMBODY_ARGS=(-DUKEMI_SYSTEM_SIMBODY=ON)
else
  prefix=$(JOBS=$JOBS bash scripts/build_simbody.sh | tail -n 1)
  SIMBODY_ARGS=(-DUKEMI_SYSTEM_SIMBODY=OFF -DUKEMI_SIMBODY_PREFIX="$prefix")
fi
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "${SIMBODY_ARGS[@]}" >/dev/null
cmake --build build -j "$JOBS"
if [ "${1:-}" = "--sanitize" ]; then
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DUKEMI_SANITIZE=ON \
        "${SIMBODY_ARGS[@]}" >/dev/null
  cmake --build build-asan -j "$JOBS"
fi
