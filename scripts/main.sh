#!/usr/bin/env bash
# Sets everything up and runs the main job: tune the operational-space trot at 2 m/s (problems/trot-2.yaml,
# a few minutes), then replay the best, which re-simulates it and checks the stored objective bit for bit.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
./build/gaittune tune problems/trot-2.yaml
./build/gaittune replay outputs/trot-2/best.yaml
