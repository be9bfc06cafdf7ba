#!/usr/bin/env python3
"""README's results table, printed from the metrics.json of the ACES and Intel replays.

  results_table.py RESULTS_DIR --check README.md   exit 1 when the table between the markers differs
  results_table.py RESULTS_DIR --write README.md   rewrite it

RESULTS_DIR holds replay_aces/aces/metrics.json and replay_intel/intel/metrics.json, as the CTest
replays write them (build/replay_results). The replays are deterministic, so the table is a pure
function of the code: CTest's readme_results_up_to_date runs --check after both replays.
"""
import argparse
import json
import pathlib
import sys

BEGIN, END = "<!-- results:begin -->", "<!-- results:end -->"
VARIANTS = ["csm", "csm_linefit", "icp_ransac", "csm_info"]


def figures(results, name, dataset):
    path = results / name / dataset / "metrics.json"
    try:
        return json.loads(path.read_text())["variants"]
    except (OSError, ValueError, KeyError) as e:
        sys.exit(f"results_table.py: {path}: {e}")


def cells(v):
    r = v["relations"]
    return (f"{v['ape_rmse_translation_m']:.3f} m / {v['ape_rmse_rotation_deg']:.2f} deg",
            f"{r['translation_mean_m']:.4f} m / {r['rotation_mean_deg']:.3f} deg")


def table(results):
    aces, intel = figures(results, "replay_aces", "aces"), figures(results, "replay_intel", "intel")
    rows = ["| variant | ACES APE | ACES relations | Intel APE | Intel relations |", "|---|---:|---:|---:|---:|"]
    for name in VARIANTS:
        rows.append("| `%s` | %s | %s | %s | %s |" % ((name,) + cells(aces[name]) + cells(intel[name])))
    return "\n".join(rows)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results", type=pathlib.Path)
    mode = ap.add_mutually_exclusive_group(required=True)
    mode.add_argument("--check", type=pathlib.Path, metavar="README")
    mode.add_argument("--write", type=pathlib.Path, metavar="README")
    args = ap.parse_args()
    readme = args.check or args.write
    text = readme.read_text()
    if text.count(BEGIN) != 1 or text.count(END) != 1 or text.index(BEGIN) > text.index(END):
        sys.exit(f"results_table.py: {readme}: needs one {BEGIN} line before one {END} line")
    head, rest = text.split(BEGIN, 1)
    old, tail = rest.split(END, 1)
    new = "\n" + table(args.results) + "\n"
    if args.write:
        readme.write_text(head + BEGIN + new + END + tail)
        return 0
    if old != new:
        sys.stderr.write(f"{readme}: the results table is stale; run tools/results_table.py "
                         f"{args.results} --write {readme}\nexpected:{new}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
