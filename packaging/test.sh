#!/usr/bin/env bash
# Installs what is missing, builds everything and runs the whole test suite.
# This is the README's second command; .ci/run calls it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash packaging/install-deps.sh
cmake --preset release
cmake --build --preset release
# GUI tests draw the 3D view: run the suite under a virtual X server.
xvfb-run -a -s "-screen 0 1920x1080x24" ctest --preset release -j "$(nproc)"
