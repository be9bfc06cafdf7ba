#!/usr/bin/env bash
# Fuzzes hallway's parsers with libFuzzer (fuzz/), under AddressSanitizer and UBSan.
#   tools/fuzz.sh [TARGET|all] [SECONDS] [RUNS]
#   tools/fuzz.sh --campaign [TARGET|all] [SECONDS] [RUNS]
# --campaign: the long run, in build-fuzz/ (tools/build.sh --fuzz-campaign: UBSan, no ASan, -O2);
# RUNS defaults to 10,000,000 executions and SECONDS to 0 (no limit); each target's executions,
# coverage and seconds go to build-fuzz/fuzz/campaign.txt.
# TARGET: scenario world map_server carmen_log relations keyframes ros_bag, or all (default). Each target
# runs for SECONDS (default 30) or RUNS executions, whichever ends first (RUNS 0, the default, is
# no limit); `all` runs nproc targets at a time. Builds build-sanitize/ first (tools/build.sh
# --sanitize) unless HALLWAY_FUZZ_NO_BUILD=1.
# The corpus of a target grows in build-sanitize/fuzz/corpus/TARGET, seeded from fuzz/seeds/TARGET,
# fuzz/regressions/TARGET, the repo's scenarios/ and worlds/ and the heads of the shared datasets
# ($HALLWAY_DATASETS_DIR, default ../shared/datasets). Any crash, leak, timeout (10 s per input),
# or allocation beyond 2 GiB fails the run; the input is kept in build-sanitize/fuzz/artifacts/
# TARGET/: add it to fuzz/regressions/TARGET/ with the fix, and CTest replays it from then on.
set -euo pipefail
cd "$(dirname "$0")/.."
targets=(scenario world map_server carmen_log relations keyframes ros_bag)
campaign=0
if [ "${1:-}" = --campaign ]; then
  campaign=1
  shift
fi
which="${1:-all}"
if [ "$campaign" = 1 ]; then
  seconds="${2:-0}"
  runs="${3:-10000000}"
else
  seconds="${2:-30}"
  runs="${3:-0}"
fi
if [ "$which" != all ] && [[ ! " ${targets[*]} " == *" $which "* ]]; then
  echo "fuzz.sh: unknown target '$which' (allowed: ${targets[*]} all)" >&2
  exit 2
fi
tree=build-sanitize
[ "$campaign" = 1 ] && tree=build-fuzz
if [ "${HALLWAY_FUZZ_NO_BUILD:-0}" != 1 ]; then
  if [ "$campaign" = 1 ]; then bash tools/build.sh --fuzz-campaign; else bash tools/build.sh --sanitize; fi
fi
root="$PWD"
out="$root/$tree/fuzz"
datasets="${HALLWAY_DATASETS_DIR:-$root/../shared/datasets}"

dict_of() {
  case "$1" in
    scenario | world | map_server) echo "$root/fuzz/dict/yaml.dict" ;;
    carmen_log) echo "$root/fuzz/dict/carmen.dict" ;;
    ros_bag) echo "$root/fuzz/dict/ros_bag.dict" ;;
    *) echo "$root/fuzz/dict/dataset.dict" ;;
  esac
}

# Seeds from the shared datasets: the first 40 lines of each file of the target's kind.
dataset_seeds() {
  local t="$1" dir="$out/dataset-seeds/$t" pattern
  case "$t" in
    carmen_log) pattern="*.clf" ;;
    relations) pattern="*.relations" ;;
    keyframes) pattern="*.keyframes.txt" ;;
    *) return 0 ;;
  esac
  mkdir -p "$dir"
  if [ -d "$datasets" ]; then
    find "$datasets" -name "$pattern" | while read -r f; do head -n 40 "$f" > "$dir/$(basename "$f")"; done
  fi
  echo "$dir"
}

# Inputs up to 16 KB, but a bag: its message definitions alone take ~40 KB (fuzz/seeds/ros_bag).
max_len_of() {
  case "$1" in
    ros_bag) echo 131072 ;;
    *) echo 16384 ;;
  esac
}

fuzz_one() {
  local t="$1" extra=()
  mkdir -p "$out/corpus/$t" "$out/artifacts/$t"
  case "$t" in
    scenario) extra=("$root/scenarios") ;;
    world) extra=("$root/worlds") ;;
  esac
  local ds
  ds="$(dataset_seeds "$t")"
  [ -n "$ds" ] && extra+=("$ds")
  echo "fuzz: $t for ${seconds} s"
  # TMPDIR: each target's work folder (fuzz/fuzz_support.h) lives under build-sanitize/fuzz/tmp.
  mkdir -p "$out/tmp"
  local t0=$SECONDS
  if TMPDIR="$out/tmp" ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=0" UBSAN_OPTIONS="print_stacktrace=1" \
    "$out/fuzz_$t" "$out/corpus/$t" "$root/fuzz/seeds/$t" "$root/fuzz/regressions/$t" "${extra[@]}" \
    -dict="$(dict_of "$t")" -max_total_time="$seconds" -runs="$([ "$runs" = 0 ] && echo -1 || echo "$runs")" \
    -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048 -max_len="$(max_len_of "$t")" -print_final_stats=1 \
    -artifact_prefix="$out/artifacts/$t/" > "$out/$t.log" 2>&1; then
    grep -E "stat::number_of_executed_units|stat::peak_rss_mb|cov: " "$out/$t.log" | tail -3 | sed "s/^/fuzz: $t: /"
    if [ "$campaign" = 1 ]; then
      local execs cov
      execs=$(grep -oE "stat::number_of_executed_units: [0-9]+" "$out/$t.log" | grep -oE "[0-9]+$" || echo 0)
      cov=$(grep -oE "cov: [0-9]+ ft: [0-9]+" "$out/$t.log" | tail -1)
      echo "$t executions $execs $cov seconds $((SECONDS - t0)) findings 0" >> "$out/campaign.txt"
    fi
  else
    echo "fuzz: $t FAILED; the finding is in $out/artifacts/$t/, the report in $out/$t.log:" >&2
    grep -A30 -E "ERROR: |==ERROR|runtime error|deadly signal|a rejection" "$out/$t.log" | head -60 >&2
    return 1
  fi
}

if [ "$which" = all ]; then
  export -f fuzz_one dict_of dataset_seeds max_len_of
  export root out datasets seconds runs campaign
  printf '%s\n' "${targets[@]}" | xargs -P "$(nproc)" -I{} bash -c 'fuzz_one {}'
else
  fuzz_one "$which"
fi
