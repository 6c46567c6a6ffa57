#!/usr/bin/env bash
# deb_test.sh BUILD_DIR WORK: builds the .deb with cpack and checks its control data
# (dpkg-deb -I: name, version, Depends with the runtime libraries found by dpkg-shlibdeps and
# the development packages the headers need, Simbody either depended on or shipped) and its
# contents (dpkg-deb -c: tool, libraries, CMake package, headers, data, docs).
set -euo pipefail
build=$1 work=$2
rm -rf "$work"
mkdir -p "$work"
(cd "$build" && cpack -G DEB -B "$work" >"$work/cpack.log") || { cat "$work/cpack.log"; exit 1; }
deb=$(ls "$work"/ukemi_*.deb)
fail() { echo "deb_test: $*" >&2; exit 1; }
info=$(dpkg-deb -I "$deb")
contents=$(dpkg-deb -c "$deb")
echo "$info" | grep -q '^ Package: ukemi$' || fail "Package is not ukemi"
echo "$info" | grep -qE '^ Version: [0-9]+\.[0-9]+\.[0-9]+$' || fail "no version"
depends=$(echo "$info" | sed -n 's/^ Depends: //p')
for p in libc6 libstdc++6 liburdfdom libassimp libtinyxml libfmt libeigen3-dev nlohmann-json3-dev; do
  echo "$depends" | grep -q "$p" || fail "Depends lacks $p: $depends"
done
if echo "$contents" | grep -q '/usr/lib/ukemi/libSimTKsimbody'; then
  echo "$contents" | grep -q '/usr/lib/ukemi/libSimTKcommon' || fail "bundled Simbody is partial"
  # Shipped, so not also taken from the system.
  ! echo "$depends" | grep -q 'libsimbody' || fail "Simbody both shipped and in Depends: $depends"
else
  echo "$depends" | grep -q 'libsimbody' || fail "Simbody neither shipped nor in Depends: $depends"
fi
for f in ./usr/bin/ukemi ./usr/lib/libukemi_api.a ./usr/lib/cmake/ukemi/ukemiConfig.cmake \
         ./usr/include/ukemi/ukemi/ukemi.h ./usr/share/ukemi/robots/hrp4like/hrp4like.urdf \
         ./usr/share/ukemi/scenes/front_fall.fall ./usr/share/doc/ukemi/library.md; do
  echo "$contents" | grep -q " $f\$" || fail "the package lacks $f"
done
echo "deb_test: ok: $(basename "$deb"), Depends: $depends"
