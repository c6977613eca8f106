#!/usr/bin/env bash
# The desktop integration files are valid (ctest desktop_files, label package):
#   packaging/check-desktop-files.sh SOURCE_DIR
# desktop-file-validate on the .desktop entry, appstreamcli validate --no-net on the AppStream
# metainfo, xmllint and update-mime-database on the MIME package, and every screenshot the
# metainfo names is a PNG of packaging/screenshots/ of the size it states.
# Exit 0 pass, 1 fail, 77 skipped (a tool is missing: packaging/bootstrap-debian.sh has them).
set -euo pipefail
[ $# -eq 1 ] || { echo "usage: $0 SOURCE_DIR" >&2; exit 2; }
src=$(cd "$1" && pwd)
for tool in desktop-file-validate appstreamcli xmllint update-mime-database python3; do
  command -v "$tool" > /dev/null ||
    { echo "skip: $tool is not installed (desktop-file-utils, appstream, libxml2-utils, shared-mime-info)"; exit 77; }
done
fail() { echo "FAIL: $*" >&2; exit 1; }
desktop=$src/resources/handeye-workbench.desktop
metainfo=$src/packaging/io.github.handeye_workbench.metainfo.xml
mime=$src/resources/mime/handeye-workbench.xml

out=$(desktop-file-validate "$desktop" 2>&1) || fail "desktop-file-validate: $out"
[ -z "$out" ] || fail "desktop-file-validate warns: $out"
echo "desktop-file-validate: ok"
appstreamcli validate --no-net --pedantic "$metainfo" || fail "appstreamcli validate"
xmllint --noout "$mime" || fail "xmllint $mime"
# update-mime-database parses the package as the system will (unknown elements, bad magic).
scratch=$(mktemp -d "${TMPDIR:-/tmp}/hew-mime.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
mkdir -p "$scratch/mime/packages"
cp "$mime" "$scratch/mime/packages/"
out=$(update-mime-database -V "$scratch/mime" 2>&1) || fail "update-mime-database: $out"
if grep -qiE "warning|error|unknown" <<< "$out"; then fail "update-mime-database: $out"; fi
grep -q "application/x-handeye-workbench-session" "$scratch/mime/types" ||
  fail "update-mime-database did not register the session type"
echo "update-mime-database: ok"

# Screenshots: each URL names a file of packaging/screenshots/ with the stated width × height.
python3 - "$src" "$metainfo" <<'PY'
import struct, sys, xml.etree.ElementTree as ET
src, metainfo = sys.argv[1], sys.argv[2]
prefix = "https://raw.githubusercontent.com/handeye-workbench/handeye-workbench/main/"
images = ET.parse(metainfo).getroot().findall("./screenshots/screenshot/image")
if not images:
    sys.exit("FAIL: the metainfo has no screenshots")
for image in images:
    url = image.text.strip()
    if not url.startswith(prefix + "packaging/screenshots/"):
        sys.exit(f"FAIL: {url} is not a file of packaging/screenshots/ in the repository")
    path = f"{src}/{url[len(prefix):]}"
    try:
        with open(path, "rb") as f:
            head = f.read(24)
    except OSError as e:
        sys.exit(f"FAIL: {url}: {e}")
    if head[:8] != b"\x89PNG\r\n\x1a\n":
        sys.exit(f"FAIL: {path} is not a PNG")
    width, height = struct.unpack(">II", head[16:24])
    if (str(width), str(height)) != (image.get("width"), image.get("height")):
        sys.exit(f"FAIL: {path} is {width}x{height}, the metainfo says "
                 f"{image.get('width')}x{image.get('height')}")
    print(f"screenshot {path[len(src) + 1:]}: {width}x{height}")
PY
