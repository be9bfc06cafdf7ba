#!/usr/bin/env bash
# Installs the Debian 12 packages hallway needs (as root), if any is missing.
#   tools/setup.sh             what the Release build, its tests and the figures need
#   tools/setup.sh --sanitize  and clang-14 with its sanitizer and libFuzzer runtimes
#                              (libclang-rt-14-dev holds ASan, UBSan and libFuzzer's libraries)
#   tools/setup.sh --lint      what tools/lint.sh needs: clang-format, clang-tidy-14 (with clang-14)
#   tools/setup.sh --cluster   and slurm-wlm and munge: the one-node Slurm of tests/cluster/slurm_sweep.sh
set -euo pipefail
# ROS 1's bag library and messages (replay --bag, harness/formats/ros_bag.h); pluginlib-dev to
# libament-index-cpp-dev are headers that rosbag_storage's headers include but librosbag-dev does not
# depend on (docs/replay.md); libroslz4-dev and libbz2-dev decompress a bag's chunks for hallway's own
# check of its records (harness/formats/ros_bag_records.h). libboost-dev: Boost.Random's ziggurat
# normal generator for the simulator's noise (sim/lidar.h), header only (rosbag pulls it in too).
packages=(cmake ninja-build lld g++ make pkg-config libbox2d-dev libeigen3-dev libopencv-dev libosmesa6-dev libyaml-cpp-dev catch2 libboost-dev
  nlohmann-json3-dev libcli11-dev parallel python3
  librosbag-dev libsensor-msgs-dev libnav-msgs-dev libtf2-msgs-dev libgeometry-msgs-dev
  pluginlib-dev librcpputils-dev librcutils-dev libament-index-cpp-dev libroslz4-dev libbz2-dev)
case "${1:-}" in
  "") ;;
  --sanitize) packages+=(clang-14 libclang-rt-14-dev libfuzzer-14-dev) ;;
  --cluster) packages+=(slurm-wlm munge) ;;
  --lint) packages=(cmake ninja-build python3 clang-14 clang-format clang-tidy-14) ;;
  *)
    echo "usage: tools/setup.sh [--sanitize|--lint|--cluster]" >&2
    exit 2
    ;;
esac
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  apt-get update
  DEBIAN_FRONTEND=noninteractive apt-get install -y "${missing[@]}"
fi
