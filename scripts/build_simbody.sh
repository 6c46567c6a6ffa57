#!/usr/bin/env bash
# Builds Debian's own Simbody source package (the version libsimbody-dev has) in Release, with
# ukemi's armature patch (engine/simbody/armature.patch), into a versioned prefix outside the
# checkout, and reuses it when present. Prints the prefix on its last line.
#
# Why: Debian's libSimTK is compiled without NDEBUG (assertions and debug-only members on,
# ~1.75x slower) and Simbody 3.7 has no joint armature (reflected rotor inertia). See
# docs/engine.md "Simbody build".
#
#   UKEMI_CACHE   where prefixes live (default /var/cache/ukemi)
#   JOBS          parallel compile jobs (default nproc)
set -euo pipefail
# The whole script is one function, read before it runs: editing the file during a build
# cannot derail it.
main() {
cd "$(dirname "$0")/.."
root=$PWD
cache=${UKEMI_CACHE:-/var/cache/ukemi}
jobs=${JOBS:-$(nproc)}
patch_file=$root/engine/simbody/armature.patch

version=$(dpkg-query -W -f='${Version}' libsimbody-dev 2>/dev/null || true)
[ -n "$version" ] || { echo "build_simbody: libsimbody-dev is not installed (run scripts/setup.sh --deps-only)" >&2; exit 1; }
# r1: this build recipe's version (bump it when the flags below change); the tag is the patch's
# hash, so CMake finds the prefix that matches the checkout's patch (CMakeLists.txt).
tag=r1-$(sha256sum "$patch_file" | cut -c1-12)
prefix=$cache/simbody-${version//[:+~]/_}-release-$tag
if [ -f "$prefix/.ukemi-complete" ]; then
  echo "$prefix"
  exit 0
fi

# apt-get source needs deb-src entries: derive them from the machine's own deb entries (the
# same mirrors, suites and components), never from an address written here.
if ! apt-get source --print-uris "simbody=$version" >/dev/null 2>&1; then
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] || continue
    case "$f" in *ukemi-deb-src*) continue ;; esac
    grep -q '^Types:.*\bdeb\b' "$f" || continue
    sed -E 's/^Types:.*/Types: deb-src/' "$f"
    echo
  done | $SUDO tee /etc/apt/sources.list.d/ukemi-deb-src.sources >/dev/null
  if [ -f /etc/apt/sources.list ]; then
    sed -nE 's/^deb (.*)/deb-src \1/p' /etc/apt/sources.list |
      $SUDO tee /etc/apt/sources.list.d/ukemi-deb-src.list >/dev/null
  fi
  $SUDO apt-get update -qq
fi

# The work folder survives a failed or interrupted build, so that running again resumes it.
work=$prefix.build
mkdir -p "$work"
src=$(find "$work" -mindepth 1 -maxdepth 1 -type d -name 'simbody-*' | head -n 1)
if [ -z "$src" ] || [ ! -f "$work/.patched" ]; then
  rm -rf "$work" && mkdir -p "$work"
  echo "build_simbody: fetching the simbody $version source package" >&2
  (cd "$work" && apt-get source -qq "simbody=$version" >/dev/null 2>&1) ||
    (cd "$work" && apt-get source "simbody=$version" >&2)
  src=$(find "$work" -mindepth 1 -maxdepth 1 -type d -name 'simbody-*' | head -n 1)
  [ -n "$src" ] || { echo "build_simbody: apt-get source produced no source tree" >&2; exit 1; }
  patch -d "$src" -p1 --forward --quiet < "$patch_file"
  touch "$work/.patched"
fi

echo "build_simbody: building SimTKcommon, SimTKmath, SimTKsimbody (Release) into $prefix" >&2
cmake -S "$src" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_INSTALL_PREFIX="$prefix" -DBUILD_EXAMPLES=OFF -DBUILD_VISUALIZER=OFF \
  -DBUILD_TESTING=OFF -DBUILD_STATIC_LIBRARIES=OFF -DINSTALL_DOCS=OFF \
  -DSIMBODY_VISUALIZER_INSTALL_DIR="$prefix/libexec/simbody" >/dev/null
cmake --build "$work/build" -j "$jobs" >&2
rm -rf "$prefix"
cmake --install "$work/build" >/dev/null
echo "simbody $version, Release, patch $(basename "$patch_file") $tag" > "$prefix/.ukemi-complete"
rm -rf "$work"
echo "$prefix"
}
main "$@"
