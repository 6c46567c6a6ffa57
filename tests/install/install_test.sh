#!/usr/bin/env bash
# install_test.sh BUILD_DIR PREFIX: installs ukemi into a fresh PREFIX, checks the layout, and
# checks that the installed tool finds its robots without the source tree: a copy of PREFIX
# moved elsewhere runs `ukemi check` on its own scenes and on a scene naming a robot by a
# search-folder path, from an unrelated working folder.
set -euo pipefail
build=$1 prefix=$2
rm -rf "$prefix"
cmake --install "$build" --prefix "$prefix" >/dev/null
fail() { echo "install_test: $*" >&2; exit 1; }
for f in bin/ukemi lib/cmake/ukemi/ukemiConfig.cmake lib/cmake/ukemi/ukemiConfigVersion.cmake \
         lib/cmake/ukemi/ukemiTargets.cmake lib/libukemi_api.a \
         include/ukemi/ukemi/ukemi.h include/ukemi/ukemi/version.h \
         include/ukemi/engine/world/control_hook.h \
         share/ukemi/robots/hrp4like/hrp4like.urdf share/ukemi/scenes/front_fall.fall \
         share/ukemi/scenes/common/hrp4like_standing.fall share/doc/ukemi/library.md \
         share/doc/ukemi/examples/custom_controller/CMakeLists.txt; do
  [ -e "$prefix/$f" ] || fail "missing $f"
done
# No engine internals (Simbody, CGAL, Ipopt) among the installed headers.
if grep -rlE '#include <(Simbody|SimTK|simbody|CGAL|Ipopt|coin|IpTNLP)' "$prefix/include"; then
  fail "an installed header includes Simbody, CGAL or Ipopt"
fi

moved=$(mktemp -d)
trap 'rm -rf "$moved"' EXIT
cp -a "$prefix" "$moved/ukemi"
cat > "$moved/mine.fall" <<'SCENE'
scenario "installed robot search"
robot "hrp4like/hrp4like.urdf" posture half_sitting
simulate 0.1 s
SCENE
cd "$moved"
env -u UKEMI_ROBOT_PATH -u UKEMI_DATA_DIR "$moved/ukemi/bin/ukemi" check --quiet \
  "$moved/ukemi/share/ukemi/scenes/front_fall.fall" "$moved/mine.fall" \
  || fail "the installed ukemi cannot check its scenes"
env -u UKEMI_ROBOT_PATH -u UKEMI_DATA_DIR "$moved/ukemi/bin/ukemi" run --quiet \
  "$moved/mine.fall" --out "$moved/out" || fail "the installed ukemi cannot run a scene"
[ -s "$moved/out/summary.json" ] || fail "no summary.json from the installed ukemi"
echo "install_test: ok ($prefix)"
