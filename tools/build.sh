#!/usr/bin/env bash
# Configures and builds hallway in build/ (Release, warnings as errors).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DHALLWAY_WERROR=ON
cmake --build build -j "$(nproc)"
