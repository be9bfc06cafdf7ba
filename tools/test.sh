#!/usr/bin/env bash
# Fresh Debian 12 (as root): installs what is missing, builds with warnings as errors, and runs
# every test (unit tests and the scenario bounds) with CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
bash tools/build.sh
cd build
ctest --output-on-failure -j "$(nproc)"
