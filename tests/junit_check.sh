#!/usr/bin/env bash
# --junit FILE.xml read by a real XML parser (Python's xml.etree, expat): a run whose expect block
# has a bound that holds and one that fails, with an external localizer that crashes; and a short
# replay of ACES with its bounds (most fail at --every 50) and the example external localizer.
#   tests/junit_check.sh path/to/hallway path/to/external_csm DATASETS_DIR
set -euo pipefail
hallway=$1 external=$2 datasets=$3
cd "$(dirname "$0")/.."
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat >"$work/short.yaml" <<YAML
world: $PWD/worlds/office_loop.yaml
start: [2.0, 2.0, 0.0]
route:
  speed_mps: 0.5
  waypoints: [[8.0, 2.0], [8.0, 2.5]]
variants: [odometry, csm]
expect:
  margin: "junit_check: csm's translation bound holds, its rotation bound cannot"
  csm: {max_rmse_translation_m: 0.5, max_rmse_rotation_deg: 0.000001}
YAML
set +e
"$hallway" run "$work/short.yaml" --out "$work/out" --no-figures --external "crash=exit 3" --junit "$work/run.xml" \
  >/dev/null 2>&1
run_code=$?
"$hallway" replay "$datasets/aces" --out "$work/out" --no-figures --every 50 --variants csm \
  --expect tests/expect/replay_aces.yaml --external "ext_csm=$external" --junit "$work/replay.xml" >/dev/null 2>&1
replay_code=$?
# Two datasets in one replay: one suite each (no bounds; the crashing localizer fails in both). The
# second is ACES again under another name, which is cheaper than another log.
ln -s "$(cd "$datasets/aces" && pwd)" "$work/aces_again"
"$hallway" replay "$datasets/aces" "$work/aces_again" --out "$work/out2" --no-figures --every 100 --variants csm \
  --external "crash=exit 3" --junit "$work/two.xml" >/dev/null 2>&1
two_code=$?
set -e
[ "$two_code" = 1 ] || { echo "junit_check: two-dataset replay exit $two_code, expected 1"; exit 1; }
[ -s "$work/out2/aces/metrics.json" ] && [ -s "$work/out2/aces_again/metrics.json" ]
[ "$run_code" = 1 ] || { echo "junit_check: run exit $run_code, expected 1"; exit 1; }
[ "$replay_code" = 1 ] || { echo "junit_check: replay exit $replay_code, expected 1"; exit 1; }
python3 - "$work/run.xml" "$work/replay.xml" "$work/two.xml" <<'PY'
import re
import sys
import xml.etree.ElementTree as ET

# The Jenkins xunit schema's time: a decimal of at most 3 places, no exponent (%.6g wrote 12.3457).
for path in sys.argv[1:4]:
    for s in ET.parse(path).getroot().iter("testsuite"):
        assert re.fullmatch(r"[0-9]+(\.[0-9]{1,3})?", s.get("time")), (path, s.get("time"))

def cases(path, suite_name):
    root = ET.parse(path).getroot()
    assert root.tag == "testsuites", root.tag
    suites = root.findall("testsuite")
    assert [s.get("name") for s in suites] == [suite_name], [s.get("name") for s in suites]
    s = suites[0]
    tc = s.findall("testcase")
    assert int(s.get("tests")) == len(tc) and int(root.get("tests")) == len(tc)
    failed = [c for c in tc if c.find("failure") is not None]
    assert int(s.get("failures")) == len(failed) == int(root.get("failures"))
    return tc, failed

tc, failed = cases(sys.argv[1], "short")
names = [c.get("name") for c in tc]
assert "csm rmse_translation_m <= 0.5" in names, names
assert "csm rmse_rotation_deg <= 1e-06" in names, names
assert [c.get("name") for c in failed] == ["csm rmse_rotation_deg <= 1e-06", "crash external localizer ran"], \
    [c.get("name") for c in failed]
m = failed[0].find("failure").get("message")
assert m.startswith("measured ") and m.endswith(", limit 1e-06"), m
assert "exit status 3" in failed[1].find("failure").get("message")
ok = [c for c in tc if c.get("name") == "csm rmse_translation_m <= 0.5"][0]
assert ok.find("failure") is None and "limit 0.5" in ok.find("system-out").text

tc, failed = cases(sys.argv[2], "aces")
skipped = [c for c in tc if c.find("skipped") is not None]
assert len(skipped) > 0  # bounds on variants that did not run (only csm and ext_csm did)
assert any(c.get("name") == "csm relations_count >= 1277" for c in failed), [c.get("name") for c in failed]
assert all(c.get("classname") == "aces" for c in tc)
two = ET.parse(sys.argv[3]).getroot()
assert [s.get("name") for s in two.findall("testsuite")] == ["aces", "aces_again"]
assert all(s.find("testcase/failure") is not None for s in two.findall("testsuite"))
print("junit_check: %d run cases, %d replay cases (%d failed, %d skipped) parsed" %
      (len(cases(sys.argv[1], "short")[0]), len(tc), len(failed), len(skipped)))
PY
