#!/usr/bin/env bash
# Sets everything up (Debian packages, with chromium for the browser test of report.html; build) and runs the
# whole test suite with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh --with-browser
ctest --test-dir build --output-on-failure -j2 --timeout 600
