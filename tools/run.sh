#!/usr/bin/env bash
# Fresh Debian 12 (as root): installs what is missing, builds, and runs the flagship scenario with
# its figures into results/corridor70/. Extra arguments go to `hallway run`.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
bash tools/build.sh
./build/harness/hallway run scenarios/corridor70.yaml --out results "$@"
