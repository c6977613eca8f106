#!/usr/bin/env bash
# The Debian package, built and installed in a test (ctest deb_package, labels package;slow):
#   packaging/test-deb.sh BUILD_DIR
# builds the .deb with CPack from the finished build (it refuses an out-of-date build rather
# than let CPack rebuild), checks its control data and its files with dpkg-deb, unpacks it
# into a scratch root (dpkg-deb -x: the system is not touched) and runs the unpacked binary:
# --version, then the headless report on the installed sample session. `apt-get --simulate`
# then checks that the package's dependencies resolve on this machine, still without
# installing anything. (A real dpkg -i is left out on purpose: CI runs on a shared machine.)
# Exit 0 pass, 1 fail, 77 skipped (a tool is missing).
set -euo pipefail
[ $# -eq 1 ] || { echo "usage: $0 BUILD_DIR" >&2; exit 2; }
build=$(cd "$1" && pwd)
t0=$(date +%s.%N)
for tool in cpack dpkg-deb dpkg-shlibdeps; do
  command -v "$tool" > /dev/null || { echo "skip: $tool is not installed (dpkg-dev, cmake)"; exit 77; }
done
fail() { echo "FAIL: $*" >&2; exit 1; }
scratch=$(mktemp -d "${TMPDIR:-/tmp}/hew-deb.XXXXXX")
trap 'rm -rf "$scratch"' EXIT

# CPack's install step builds the `preinstall` target (everything): with a finished build it
# is a no-op. A build that was not finished would compile here, for minutes: the ninja log
# tells, and the test then fails asking to build first.
ninja_log=$build/.ninja_log
log_lines=$( [ -f "$ninja_log" ] && wc -l < "$ninja_log" || echo 0)
(cd "$scratch" && cpack --config "$build/CPackConfig.cmake" -G DEB -B "$scratch/out") \
  > "$scratch/cpack.log" 2>&1 || { cat "$scratch/cpack.log"; fail "cpack -G DEB failed"; }
if [ -f "$ninja_log" ]; then
  rebuilt=$(tail -n +"$((log_lines + 1))" "$ninja_log" | awk -F'\t' '$4 ~ /\.o$/ {print $4}' | head -n 3)
  [ -z "$rebuilt" ] || fail "cpack compiled ($rebuilt ...): build $build first"
fi
debs=("$scratch"/out/*.deb)
[ ${#debs[@]} -eq 1 ] && [ -f "${debs[0]}" ] || fail "cpack made no single .deb: ${debs[*]}"
deb=${debs[0]}
echo "package: $(basename "$deb") ($(du -k "$deb" | cut -f1) KiB)"

# Control data: name, version of the build, the run-time EGL/Mesa and the library dependencies.
info=$(dpkg-deb --info "$deb")
version=$(sed -n 's/^set(CPACK_PACKAGE_VERSION "\(.*\)")$/\1/p' "$build/CPackConfig.cmake")
for want in "Package: handeye-workbench" "Version: $version" "Section: science"; do
  grep -qF " $want" <<< "$info" || fail "dpkg-deb --info has no '$want':"$'\n'"$info"
done
depends=$(grep '^ Depends:' <<< "$info") || fail "no Depends: in the control file"
for dep in libegl-mesa0 libgl1-mesa-dri libqt6widgets6 libvtk9; do
  grep -q "$dep" <<< "$depends" || fail "Depends lacks $dep: $depends"
done

# Files: the binary, the desktop integration, the metainfo, the icon, the sample projects.
dpkg-deb --contents "$deb" | awk '{print $NF}' | sed 's|^\./|/|' > "$scratch/contents"
for f in /usr/bin/handeye-workbench \
         /usr/share/applications/handeye-workbench.desktop \
         /usr/share/mime/packages/handeye-workbench.xml \
         /usr/share/metainfo/io.github.handeye_workbench.metainfo.xml \
         /usr/share/icons/hicolor/scalable/apps/handeye-workbench.svg \
         /usr/share/handeye-workbench/projects/sample-eye-in-hand/robot_poses.csv \
         /usr/share/handeye-workbench/projects/sample-eye-in-hand/camera_poses.csv \
         /usr/share/handeye-workbench/projects/synthetic-eye-in-hand/session.json \
         /usr/share/handeye-workbench/robot-server/hew_robot_server.py; do
  grep -qxF "$f" "$scratch/contents" || fail "the package has no $f"
done
! grep -q '^/usr/share/handeye-workbench/projects/.*\.py$' "$scratch/contents" ||
  fail "the package ships the projects' generator scripts"

# Installed into a scratch root and run from there, with no display.
root=$scratch/root
dpkg-deb -x "$deb" "$root"
exe=$root/usr/bin/handeye-workbench
out=$(env -u DISPLAY -u WAYLAND_DISPLAY "$exe" --version 2>&1) || fail "--version exited $?: $out"
echo "$out"
grep -qx "handeye-workbench $version" <<< "$out" || fail "--version does not say $version"
grep -q "^GL renderer: " <<< "$out" || fail "--version names no GL renderer"
report=$scratch/report
sample=$root/usr/share/handeye-workbench/projects/sample-eye-in-hand
set +e
env -u DISPLAY -u WAYLAND_DISPLAY "$exe" --headless "$sample" --report "$report" \
  --max-rotation-residual-deg 5 --max-translation-residual-mm 50 --figure-size 320x240 \
  > "$scratch/report.log" 2>&1
code=$?
set -e
[ "$code" -eq 0 ] || { cat "$scratch/report.log"; fail "the headless report exited $code"; }
for f in report.html result.json scene.png residuals.png; do
  [ -s "$report/$f" ] || { cat "$scratch/report.log"; fail "the report has no $f"; }
done
grep -q "Figures drawn by the GL renderer: " "$report/report.html" || fail "report.html names no GL renderer"
grep -qF "$root/usr/share/handeye-workbench/projects" "$report/result.json" ||
  fail "the report did not read the installed sample session"
if command -v desktop-file-validate > /dev/null; then
  desktop-file-validate "$root/usr/share/applications/handeye-workbench.desktop"
fi

# The dependencies resolve here (simulated: nothing is installed or removed).
if command -v apt-get > /dev/null; then
  apt-get install --simulate -q "$deb" > "$scratch/apt.log" 2>&1 ||
    { cat "$scratch/apt.log"; fail "apt-get cannot resolve the package's dependencies"; }
  grep -q "^Inst handeye-workbench" "$scratch/apt.log" ||
    { cat "$scratch/apt.log"; fail "apt-get --simulate would not install the package"; }
  echo "apt-get --simulate: $(grep -c '^Inst ' "$scratch/apt.log") package(s) would be installed"
fi
echo "deb test passed in $(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN{printf "%.1f", b-a}') s"
