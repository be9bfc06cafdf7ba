#!/usr/bin/env python3
"""Dependencies point one way (README "Layout"); tools/lint.sh runs this, any finding fails it.

Libraries, each including only itself and those listed for it:
    localizer <- mapping, config <- sim <- harness;  render stands alone (plain data in).
harness/'s rooms, each including only itself and the rooms before it:
    formats, run, eval, figures, simulate, replay, twin, bench, app.
And no tracked .cpp or .h, tests and tools included, is over MAX_LINES lines (functions are held
to 60 by clang-tidy's readability-function-size, see .clang-tidy).
Prints each finding as FILE:LINE and exits 1; prints nothing and exits 0 when clean.
"""
import pathlib
import re
import subprocess
import sys

LIBRARIES = {
    "localizer": {"localizer"},
    "mapping": {"mapping", "localizer"},
    "config": {"config", "localizer"},  # localizer/pose2.h's deg_to_rad, header only
    "sim": {"sim", "config", "mapping", "localizer"},
    "render": {"render"},
    "harness": {"harness", "sim", "config", "mapping", "localizer", "render"},
}
ROOMS = ["formats", "run", "eval", "figures", "simulate", "replay", "twin", "bench", "app"]
MAX_LINES = 400
INCLUDE = re.compile(r'#include "([a-z_]+)/(?:([a-z_]+)/)?')


def findings(root):
    files = subprocess.run(["git", "ls-files", "*.h", "*.cpp"], cwd=root, capture_output=True, text=True,
                           check=True).stdout.split()
    for name in files:
        parts = pathlib.PurePosixPath(name).parts
        text = (root / name).read_text(encoding="utf-8").splitlines()
        if len(text) > MAX_LINES:
            yield f"{name}:{MAX_LINES + 1}: {len(text)} lines, more than {MAX_LINES}: split it by topic"
        if parts[0] not in LIBRARIES:
            continue  # tools/, tests/, fuzz/ may use any library
        room = parts[1] if parts[0] == "harness" and len(parts) > 2 else None
        for number, line in enumerate(text, 1):
            m = INCLUDE.match(line)
            if not m:
                continue
            library, sub = m.group(1), m.group(2)
            if library not in LIBRARIES[parts[0]]:
                yield f"{name}:{number}: {parts[0]}/ includes {library}/ ({line.strip()})"
            elif room and library == "harness" and sub in ROOMS and ROOMS.index(sub) > ROOMS.index(room):
                yield f"{name}:{number}: harness/{room}/ includes harness/{sub}/, a room above it ({line.strip()})"


def main():
    root = pathlib.Path(__file__).resolve().parent.parent
    found = list(findings(root))
    for f in found:
        print(f)
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
