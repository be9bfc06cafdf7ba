#!/usr/bin/env bash
# A 4-shard sweep under GNU parallel on this machine, merged, against the same sweep unsharded:
# the JSON, the table and the figure must be byte-identical (docs/scenarios.md, "Sweeps on many machines").
#   tests/sweep_shards.sh path/to/hallway
set -euo pipefail
hallway=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
cd "$(dirname "$0")/.."
command -v parallel >/dev/null || { echo "sweep_shards: GNU parallel is not installed (tools/setup.sh)"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# A short drive in the office world (a few seconds per run).
cat >"$work/short.yaml" <<YAML
world: $PWD/worlds/office_loop.yaml
start: [2.0, 2.0, 0.0]
route:
  speed_mps: 0.5
  waypoints: [[8.0, 2.0], [8.0, 2.5]]
variants: [odometry, csm]
YAML
grid=("$work/short.yaml" --set localizer.fusion.p=1.0,0.3 --set localizer.csm.linear_window_m=0.3,0.5
      --seeds 2 --variants csm,csm_linefit --jobs 1)
"$hallway" sweep "${grid[@]}" --out "$work/whole.json" --figure "$work/whole.png" >"$work/whole.txt"
parallel --halt now,fail=1 -j 2 "$hallway" sweep "${grid[@]}" --shard {}/4 --out "$work/part{}.json" ::: 1 2 3 4 \
  >/dev/null
"$hallway" merge "$work"/part{1,2,3,4}.json --out "$work/merged.json" --figure "$work/merged.png" >"$work/merged.txt"
cmp "$work/whole.json" "$work/merged.json"
cmp "$work/whole.txt" "$work/merged.txt"
cmp "$work/whole.png" "$work/merged.png"
# Three of the four shards are refused, naming the missing one.
if "$hallway" merge "$work"/part{1,2,4}.json --out "$work/bad.json" 2>"$work/err.txt"; then
  echo "sweep_shards: a merge without shard 3 succeeded"; exit 1
fi
grep -q "shard 3/4 is missing" "$work/err.txt"
[ ! -e "$work/bad.json" ]
echo "sweep_shards: 4 shards under GNU parallel merge into the unsharded sweep ($(grep -c '^| [0-9]' "$work/whole.txt") rows)"
