#!/usr/bin/env bash
# Makes the Debian package of a configured and built tree with CPack, afresh,
# and says how long it took and how big it is.
# usage: build-deb.sh BUILD_DIR DEB [CPACK]
#   DEB: the file CPack is expected to write; CPACK: the cpack of the cmake
#   that configured BUILD_DIR (default: cpack on PATH)
set -euo pipefail
build=$1
deb=$2
cpack=${3:-cpack}
out=$(dirname "$deb")
rm -rf "$out"
start=$(date +%s%N)
"$cpack" -G DEB --config "$build/CPackConfig.cmake" -B "$out"
end=$(date +%s%N)
if [ ! -f "$deb" ]; then
  echo "FAIL: cpack wrote no $deb" >&2
  ls -l "$out" >&2 || true
  exit 1
fi
ms=$(((end - start) / 1000000))
printf 'built %s (%d KiB) in %d.%03d s\n' "$deb" "$(($(stat -c %s "$deb") / 1024))" \
  $((ms / 1000)) $((ms % 1000))
