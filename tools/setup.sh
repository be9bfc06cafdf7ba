#!/usr/bin/env bash
# Installs the Debian 12 packages hallway needs (as root), if any is missing.
set -euo pipefail
packages=(cmake g++ make pkg-config libbox2d-dev libeigen3-dev libopencv-dev libosmesa6-dev libyaml-cpp-dev catch2)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  apt-get update
  DEBIAN_FRONTEND=noninteractive apt-get install -y "${missing[@]}"
fi
