#!/usr/bin/env bash
# Configures and builds hallway (warnings as errors) with Ninja, as a unity build (8 files per
# translation unit): on this 2-core machine that halves what CI spends building (measured: Make
# 4.9 min, Ninja + unity 3.2 min for the Release tree), and a name defined twice in one library's
# files is a compile error rather than a copy. Both builds link with lld (Debian lld, LLVM's
# linker): a sanitized test executable links in 2.6 s where GNU ld took 5.8, and CI links about
# thirty of them.
#   tools/build.sh             Release build in build/ (g++)
#   tools/build.sh --sanitize  build-sanitize/ with clang-14: AddressSanitizer and
#                              UndefinedBehaviorSanitizer (every report fatal), libFuzzer's coverage
#                              instrumentation, and the fuzz targets of fuzz/ (HALLWAY_FUZZ=ON)
#   tools/build.sh --fuzz-campaign  build-fuzz/ with clang-14 -O2: the fuzz targets only, with
#                              UBSan but without ASan (several times faster per input), for the long
#                              campaigns of tools/fuzz.sh --campaign
set -euo pipefail
cd "$(dirname "$0")/.."
unity=(-DCMAKE_UNITY_BUILD=ON -DCMAKE_UNITY_BUILD_BATCH_SIZE=8)
case "${1:-}" in
  "")
    cmake -G Ninja -S . -B build -DCMAKE_BUILD_TYPE=Release -DHALLWAY_WERROR=ON "${unity[@]}" \
      -DCMAKE_EXE_LINKER_FLAGS=-fuse-ld=lld
    cmake --build build -j "$(nproc)"
    ;;
  --sanitize)
    # -O1 keeps the sanitized tests fast enough and the build short; line tables name the lines of
    # a report. UBSan's vptr check needs RTTI, which every target has.
    flags="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
    flags="$flags -fsanitize=fuzzer-no-link"
    cmake -G Ninja -S . -B build-sanitize "${unity[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHALLWAY_WERROR=ON -DHALLWAY_FUZZ=ON \
      -DCMAKE_CXX_COMPILER=clang++-14 \
      -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
      -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined -fuse-ld=lld"
    cmake --build build-sanitize -j "$(nproc)"
    ;;
  --fuzz-campaign)
    flags="-fsanitize=undefined -fno-sanitize-recover=all -fsanitize=fuzzer-no-link"
    cmake -G Ninja -S . -B build-fuzz "${unity[@]}" -DCMAKE_BUILD_TYPE=Release -DHALLWAY_WERROR=ON -DHALLWAY_FUZZ=ON \
      -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_CXX_FLAGS="$flags" \
      -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=undefined -fuse-ld=lld"
    targets=()
    for t in scenario world map_server carmen_log relations keyframes ros_bag; do targets+=("fuzz_$t"); done
    cmake --build build-fuzz -j "$(nproc)" --target "${targets[@]}"
    ;;
  *)
    echo "usage: tools/build.sh [--sanitize | --fuzz-campaign]" >&2
    exit 2
    ;;
esac
