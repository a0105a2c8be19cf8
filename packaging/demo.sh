#!/usr/bin/env bash
# Installs what is missing, builds MotionDiff and starts it with the bundled
# demo takes loaded and matched. This is the README's first command.
set -euo pipefail
cd "$(dirname "$0")/.."
bash packaging/install-deps.sh
cmake --preset release -DMOTIONDIFF_BUILD_TESTS=OFF -DMOTIONDIFF_BUILD_BENCH=OFF
cmake --build --preset release --target motiondiff motiondiff-cli
if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ]; then
  # No screen (e.g. a server over ssh): render the demo window once under a
  # virtual X server and save it, so the command still shows what it does.
  out="$PWD/build/release/motiondiff-demo.png"
  xvfb-run -a -s "-screen 0 1920x1080x24" ./build/release/app/motiondiff --demo \
    --screenshot "$out" --quit "$@"
  echo "No display found: the demo window was rendered to $out"
  exit 0
fi
exec ./build/release/app/motiondiff --demo "$@"
