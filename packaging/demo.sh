#!/usr/bin/env bash
# Installs what is missing, builds MotionDiff and starts it with the bundled
# demo takes loaded. This is the README's first command.
set -euo pipefail
cd "$(dirname "$0")/.."
bash packaging/install-deps.sh
cmake --preset release -DMOTIONDIFF_BUILD_TESTS=OFF -DMOTIONDIFF_BUILD_BENCH=OFF
cmake --build --preset release --target motiondiff motiondiff-cli
exec ./build/release/app/motiondiff --demo "$@"
