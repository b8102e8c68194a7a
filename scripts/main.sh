#!/usr/bin/env bash
# Sets everything up and runs the main job. Until tuning lands (issue 5) that is `gaittune verify`, the
# paper's Sec. 6.1 accuracy study, followed by the timing table of `gaittune bench`.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
./build/gaittune verify --out outputs/verify
./build/gaittune bench --out outputs/bench
