#!/usr/bin/env bash
# Lintian on the Debian package: every error and warning fails the check, so
# each is fixed or, with its reason, overridden (packaging/lintian.md lists
# what was found, what was done, and the informational tags left).
# Informational tags are shown.
# usage: check-lintian.sh DEB    (exit 77: lintian is not installed, skipped)
set -euo pipefail
if ! command -v lintian >/dev/null; then
  echo "SKIP: lintian is not installed (packaging/install-deps.sh installs it)"
  exit 77
fi
start=$(date +%s)
# --fail-on: errors and warnings, after the package's own overrides.
lintian --fail-on error,warning --display-info --show-overrides --tag-display-limit 0 "$1"
echo "lintian: no errors or warnings ($(($(date +%s) - start)) s)"
