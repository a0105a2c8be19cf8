#!/usr/bin/env bash
# The Debian package as a coach's machine gets it: unpacked into a scratch
# root (dpkg-deb -x), it holds the programs, marker sets, desktop entry, icon,
# MIME types and man pages and no capture data; it declares its library
# dependencies; and both programs run from there, the GUI finding its marker
# sets in the unpacked share/ (proved by breaking one: the error must name
# the unpacked file).
# usage: check-deb.sh DEB SOURCE_DIR VERSION
set -euo pipefail
deb=$1
src=$(cd "$2" && pwd)
version=$3
unset MOTIONDIFF_MARKERSETS  # the installed marker sets, not an override

root=$(mktemp -d)
trap 'rm -rf "$root"' EXIT
fail() {
  echo "FAIL: $*" >&2
  exit 1
}
dpkg-deb -x "$deb" "$root/unpacked"
prefix=$root/unpacked/usr

for f in bin/motiondiff bin/motiondiff-cli share/motiondiff/markersets/dance41.json \
  share/applications/motiondiff.desktop share/mime/packages/motiondiff.xml \
  share/icons/hicolor/scalable/apps/motiondiff.svg share/man/man1/motiondiff.1.gz \
  share/man/man1/motiondiff-cli.1.gz share/doc/motiondiff/copyright \
  share/doc/motiondiff/changelog.gz share/doc/motiondiff/examples/tasks.sh; do
  [ -e "$prefix/$f" ] || fail "the package has no /usr/$f"
done
echo "ok: the package holds the programs, marker sets, desktop entry, icon, MIME types, man pages"
# Only files of a shippable licence: no takes, no demo folder.
if dpkg-deb -c "$deb" | grep -iE '\.(c3d|trc|bvh|motiondiff)$|/demo/'; then
  fail "capture data in the package (above)"
fi
echo "ok: no capture data"
depends=$(dpkg-deb -f "$deb" Depends)
for lib in libc6 libstdc++6 libqt6widgets6 libqt6charts6 libvtk9.1 libopencv-videoio406; do
  grep -q "\b$lib\b" <<<"$depends" || fail "Depends has no $lib: $depends"
done
echo "ok: Depends (dpkg-shlibdeps): $depends"
# Every man page renders without a warning.
if command -v groff >/dev/null; then
  for page in "$prefix"/share/man/man1/*.1.gz; do
    warnings=$(zcat "$page" | groff -man -Tutf8 -ww -z 2>&1) || fail "$page: $warnings"
    [ -z "$warnings" ] || fail "$(basename "$page"): $warnings"
  done
  echo "ok: the man pages render cleanly"
fi

cli=$prefix/bin/motiondiff-cli
[ "$("$cli" --version)" = "motiondiff-cli $version" ] || fail "motiondiff-cli --version: $("$cli" --version)"
"$cli" info "$src/resources/demo/15.c3d" >"$root/info.txt" || fail "motiondiff-cli info failed"
grep -q "^markers *41$" "$root/info.txt" || fail "motiondiff-cli info: $(cat "$root/info.txt")"
echo "ok: motiondiff-cli --version and info from the unpacked package"

gui=$prefix/bin/motiondiff
run_gui() {
  if [ -n "${DISPLAY:-}" ]; then "$@"; else xvfb-run -a -s "-screen 0 1280x1024x24" "$@"; fi
}
[ "$(run_gui "$gui" --version 2>/dev/null)" = "motiondiff $version" ] || fail "motiondiff --version"
# The demo pair, matched as `motiondiff --demo` does: matching needs each
# take's marker set recognised, so "matched" proves the sets were found.
demo_pair() {
  run_gui "$gui" --screenshot "$shot" --quit --size 1024x640 --segment C-10 --mirror on \
    --criterion distance "$src/resources/demo/15.c3d" "$src/resources/demo/ll_qq_02_2.c3d"
}
shot=$root/shot.png
demo_pair >"$root/gui.out" 2>"$root/gui.err" || fail "motiondiff --screenshot: $(cat "$root/gui.err")"
[ -s "$shot" ] || fail "motiondiff wrote no screenshot"
[ "$(head -c 8 "$shot" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] || fail "not a PNG"
grep -q "^motiondiff: matched C-10" "$root/gui.out" || fail "motiondiff did not match: $(cat "$root/gui.out" "$root/gui.err")"
echo "ok: motiondiff --screenshot from the unpacked package: $(tr '\n' ' ' <"$root/gui.out")"

# Which marker sets were read: with the unpacked dance41.json (the demo
# takes' set) broken, the GUI shows the takes without bones and cannot match,
# and the CLI refuses naming that file.
broken=$prefix/share/motiondiff/markersets/dance41.json
echo '{"name": "dance41", ' >"$broken"
rm -f "$shot"
demo_pair >"$root/gui.out" 2>"$root/gui.err" || fail "motiondiff --screenshot: $(cat "$root/gui.err")"
if grep -q "matched" "$root/gui.out"; then
  fail "motiondiff matched with the unpacked marker set broken: it did not read $broken"
fi
if "$cli" search "$src/resources/demo/15.c3d" --segment C-10 "$src/resources/demo/15.c3d" \
  >/dev/null 2>"$root/cli.err"; then
  fail "motiondiff-cli matched with a broken marker set: it did not read $broken"
fi
grep -qF "$broken" "$root/cli.err" || fail "motiondiff-cli's error does not name $broken: $(cat "$root/cli.err")"
echo "ok: both programs read the marker sets of the unpacked package"
