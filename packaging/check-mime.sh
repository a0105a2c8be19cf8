#!/usr/bin/env bash
# A double click opens MotionDiff: in a scratch XDG data folder holding
# MotionDiff's MIME definitions and desktop entry (where the package installs
# them), xdg-mime gives each kind of take its MotionDiff type, and
# motiondiff.desktop as the program that opens it.
# usage: check-mime.sh SOURCE_DIR    (exit 77: a tool is missing, skipped)
set -euo pipefail
src=$(cd "$1" && pwd)
for tool in xdg-mime mimetype update-mime-database update-desktop-database; do
  if ! command -v "$tool" >/dev/null; then
    echo "SKIP: $tool is not installed (packaging/install-deps.sh installs it)"
    exit 77
  fi
done

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# xdg-mime's generic mode (no desktop environment), reading only scratch
# folders: the user's with MotionDiff's files, and a system one with the
# freedesktop.org base types alone (not a MotionDiff installed on this machine).
unset XDG_CURRENT_DESKTOP DESKTOP_SESSION KDE_FULL_SESSION GNOME_DESKTOP_SESSION_ID DISPLAY
export HOME=$tmp/home XDG_DATA_HOME=$tmp/data XDG_CONFIG_HOME=$tmp/config
export XDG_DATA_DIRS=$tmp/system XDG_CONFIG_DIRS=$tmp/etc
# Scratch databases need no fsync (update-mime-database's slow default).
export PKGSYSTEM_ENABLE_FSYNC=0
mkdir -p "$HOME" "$XDG_DATA_HOME/mime/packages" "$XDG_DATA_HOME/applications"
mkdir -p "$XDG_DATA_DIRS/mime/packages"
cp /usr/share/mime/packages/freedesktop.org.xml "$XDG_DATA_DIRS/mime/packages/"
update-mime-database "$XDG_DATA_DIRS/mime"
cp "$src/resources/desktop/motiondiff-mime.xml" "$XDG_DATA_HOME/mime/packages/motiondiff.xml"
cp "$src/resources/desktop/motiondiff.desktop" "$XDG_DATA_HOME/applications/"
update-mime-database "$XDG_DATA_HOME/mime"
update-desktop-database "$XDG_DATA_HOME/applications"

samples=$tmp/samples
mkdir -p "$samples"
cp "$src/tests/data/c3d/pc_real.c3d" "$samples/take.c3d"
cp "$src/tests/data/c3d/pc_real.c3d" "$samples/VICON.C3D"  # some systems write upper case
cp "$src/tests/data/trc/small_cm.trc" "$samples/take.trc"
cp "$src/tests/data/bvh/three_joints.bvh" "$samples/take.bvh"
# Named without an extension: found by content (the definitions' magic).
cp "$src/tests/data/trc/small_cm.trc" "$samples/trc-export"
cp "$src/tests/data/bvh/three_joints.bvh" "$samples/bvh-export"
printf '{"format": "motiondiff-project", "version": 1, "takes": {}}\n' > "$samples/session.motiondiff"

failed=0
expect() { # FILE TYPE
  local got
  got=$(xdg-mime query filetype "$1")
  if [ "$got" != "$2" ]; then
    echo "FAIL: $(basename "$1") is '$got', expected $2"
    failed=1
    return
  fi
  local app
  app=$(xdg-mime query default "$2")
  if [ "$app" != motiondiff.desktop ]; then
    echo "FAIL: $2 opens with '$app', expected motiondiff.desktop"
    failed=1
    return
  fi
  echo "ok: $(basename "$1"): $got, opened by $app"
}
expect "$samples/take.c3d" application/x-c3d
expect "$samples/VICON.C3D" application/x-c3d
expect "$samples/take.trc" application/x-trc
expect "$samples/take.bvh" application/x-bvh
expect "$samples/session.motiondiff" application/x-motiondiff-project
expect "$samples/trc-export" application/x-trc
expect "$samples/bvh-export" application/x-bvh
# Without the definitions the same files are unknown: the check tests them.
rm "$XDG_DATA_HOME/mime/packages/motiondiff.xml"
update-mime-database "$XDG_DATA_HOME/mime"
if [ "$(xdg-mime query filetype "$samples/take.c3d")" = application/x-c3d ]; then
  echo "FAIL: .c3d resolves even without MotionDiff's MIME definitions"
  failed=1
fi
exit "$failed"
