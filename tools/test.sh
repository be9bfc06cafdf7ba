#!/usr/bin/env bash
# Fresh Debian 12 (as root): installs what is missing, builds and runs every test.
#   tools/test.sh             all of it (what CI runs): the source lint (tools/lint.sh: clang-format,
#                             the layout, clang-tidy), the build without figures (configured, and
#                             its one source of its own compiled), the two parts below, then every
#                             fuzz target for 10 s (tools/fuzz.sh all 10, two at a time)
#   tools/test.sh --release   the Release build (g++, warnings as errors) and every CTest test:
#                             unit tests, fuzz regressions, scenario bounds, real-log replays, and
#                             a sweep on a one-node Slurm (installed here, so required to run)
#   tools/test.sh --sanitize  the clang-14 build under AddressSanitizer and UBSan (every report
#                             fatal, leaks included): the unit tests (but [slow] ones) and fuzz
#                             regressions, a short scenario with its figures and a short replay
set -euo pipefail
cd "$(dirname "$0")/.."
root="$PWD"
phase() { echo "test.sh: $1 at $(date -u +%T)"; }  # CI's log shows where its time went

release() {
  bash tools/setup.sh --cluster
  export HALLWAY_REQUIRE_CLUSTER=1  # tests/cluster/slurm_sweep.sh fails instead of skipping
  bash tools/build.sh
  (cd build && ctest --output-on-failure -j "$(nproc)")
}

# HALLWAY_BUILD_RENDER=OFF (no OSMesa): the configure step without render/ and the one source that
# build has and the others do not (harness/figures/figures_off.cpp), in seconds; a whole build
# without figures is what docs/CONTRIBUTING.md's "Building" gives.
render_off() {
  bash tools/setup.sh
  local dir=build-norender
  mkdir -p "$dir"
  cmake -G Ninja -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release -DHALLWAY_WERROR=ON -DHALLWAY_BUILD_RENDER=OFF \
    -DHALLWAY_BUILD_TESTS=OFF -DHALLWAY_PCH=OFF > "$dir/render-off.log" 2>&1 || { cat "$dir/render-off.log"; exit 1; }
  cmake --build "$dir" --target harness/CMakeFiles/hallway_harness.dir/figures/figures_off.cpp.o >> "$dir/render-off.log" 2>&1 ||
    { cat "$dir/render-off.log"; exit 1; }
  echo "render off: configured and figures_off.cpp compiled"
}

sanitize() {
  bash tools/setup.sh --sanitize
  bash tools/build.sh --sanitize
  # Leaks inside libOSMesa (llvmpipe's caches, freed by no API) are suppressed by
  # tools/lsan.supp, which names only Mesa's libraries; every leak of ours is fatal.
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1"
  export LSAN_OPTIONS="suppressions=$root/tools/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  # The unit tests but those tagged [slow] (whole drives or many of them, each also run by the
  # Release tests; the short scenario below runs the same paths under the sanitizers), two
  # executables at a time, and the fuzz regressions.
  # The longest first (test_harness and test_tracking take two minutes each there), so that the
  # two lanes end together.
  {
    printf 'build-sanitize/tests/%s\n' test_harness test_tracking test_outputs test_fusion test_global
    find build-sanitize/tests -maxdepth 1 -type f -name 'test_*' -perm -u+x | sort
  } | awk '!seen[$0]++ && system("test -x " $0) == 0' |
    xargs -P "$(nproc)" -I{} sh -c '{} "~[slow]" > {}.sanitize.log 2>&1 || { cat {}.sanitize.log; exit 255; }'
  (cd build-sanitize && ctest --output-on-failure -j "$(nproc)" -R "^fuzz_regression_")
  local out
  out="$(mktemp -d)"
  trap 'rm -rf "$out"' RETURN
  # The short scenario and the short replay at once, one per core.
  ./build-sanitize/harness/hallway run tests/sanitize/short.yaml --out "$out/run" > "$out/run.log" 2>&1 &
  local run_pid=$!
  ./build-sanitize/harness/hallway replay "${HALLWAY_DATASETS_DIR:-../shared/datasets}/aces" --out "$out/replay" \
    --every 50 --variants odometry,csm,csm_linefit,icp_ransac,csm_info
  wait "$run_pid" || { cat "$out/run.log"; exit 1; }
  cat "$out/run.log"
  echo "sanitize: clean"
}

case "${1:-}" in
  "")
    phase lint
    bash tools/lint.sh
    phase render-off
    render_off
    phase release
    release
    phase sanitize
    sanitize
    # 10 s per target keeps the whole of CI near 28 minutes on 2 cores; a longer
    # campaign is `tools/fuzz.sh all 600`.
    phase fuzz
    HALLWAY_FUZZ_NO_BUILD=1 bash tools/fuzz.sh all 10
    phase done
    ;;
  --release) release ;;
  --sanitize) sanitize ;;
  --render-off) render_off ;;
  *)
    echo "usage: tools/test.sh [--release|--sanitize|--render-off]" >&2
    exit 2
    ;;
esac
