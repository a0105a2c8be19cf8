#!/usr/bin/env bash
# Installs every Debian 12 package MotionDiff needs to build, test and run.
# Idempotent: does nothing (and needs no network) when all are present.
set -euo pipefail

PACKAGES=(
  # build tools a bare Debian lacks
  build-essential cmake ninja-build pkg-config git
  # libraries
  qt6-base-dev libqt6opengl6-dev qt6-charts-dev qt6-svg-dev
  libvtk9-dev libeigen3-dev libopencv-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev clang-format
  # the libFuzzer targets (clang with its sanitizer and fuzzer runtimes)
  clang libclang-rt-14-dev
  # GUI tests under a virtual X server
  xvfb xauth libgl1-mesa-dri
  # a font for the GUI's text (a bare Debian has none)
  fonts-dejavu-core
  # packaging: the .deb's Depends (dpkg-shlibdeps) and its checks (the desktop
  # entry, the MIME types through xdg-mime, which needs mimetype from
  # libfile-mimeinfo-perl, the man pages, lintian)
  dpkg-dev desktop-file-utils shared-mime-info xdg-utils libfile-mimeinfo-perl groff-base lintian
  # the batch recipe over an archive (docs/batch.md)
  parallel
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
