#!/usr/bin/env bash
# The source lint (CI runs it first): clang-format over every tracked .cpp and .h (no difference
# allowed), the layout's one-way dependencies and the 400-line file limit (tools/check_layout.py),
# Catch test names without ';' (CTest would not find them),
# then the clang-tidy checks of .clang-tidy (a declaration and its definition name their parameters
# alike; no function over 60 lines) over every source of the project, any finding an error.
#   tools/lint.sh [REV_RANGE]   with a range (e.g. origin/main..HEAD), also its commit messages
# clang-tidy reads the compile commands of a unity build (8 files per translation unit, configured
# here in $HALLWAY_TIDY_DIR, default build-tidy, never built): each unit parses Eigen, Catch2,
# yaml-cpp and nlohmann-json once for its 8 files, which took 2.0 CPU-minutes where one file per
# unit took 4.8. Installs clang-format and clang-tidy-14 if missing (tools/setup.sh --lint).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh        # the configure step below finds every library of the build
bash tools/setup.sh --lint
tidy_dir=${HALLWAY_TIDY_DIR:-build-tidy}

echo "lint: clang-format"
git ls-files -z '*.cpp' '*.h' | xargs -0 clang-format --dry-run -Werror

echo "lint: layout (dependencies point one way, no file over 400 lines)"
python3 tools/check_layout.py

# catch_discover_tests splits a test's name at ';' (a CMake list), so such a Catch test is not run
# by CTest ("No test cases matched"): names never hold one. Names may span two source lines.
echo "lint: Catch test names without ';'"
if git ls-files -z 'tests/*.cpp' | xargs -0 grep -nA1 -E 'TEST_CASE\(' | grep -E 'TEST_CASE\("[^"]*;|-[0-9]+- +"[^"]*;[^"]*",'; then
  echo "lint: a Catch test name above holds ';'"
  exit 1
fi

if [ $# -gt 0 ]; then
  echo "lint: commit messages of $1 (subject at most 72 characters, a body)"
  python3 tools/check_commits.py "$1"
fi

echo "lint: clang-tidy (compile commands in $tidy_dir)"
mkdir -p "$tidy_dir"
cmake -G Ninja -S . -B "$tidy_dir" -DCMAKE_EXPORT_COMPILE_COMMANDS=ON -DHALLWAY_PCH=OFF -DCMAKE_UNITY_BUILD=ON \
  -DCMAKE_UNITY_BUILD_BATCH_SIZE=8 -DCMAKE_CXX_COMPILER=clang++-14 >"$tidy_dir/lint-configure.log" 2>&1 ||
  { cat "$tidy_dir/lint-configure.log"; exit 1; }
# --config-file: the unity sources live in the build folder, where clang-tidy would find no
# .clang-tidy of its own. A finding makes its clang-tidy exit non-zero and xargs with it.
status=0
python3 -c 'import json, sys; print("\n".join(e["file"] for e in json.load(open(sys.argv[1]))))' \
  "$tidy_dir/compile_commands.json" |
  xargs -P "$(nproc)" -n 1 clang-tidy-14 --config-file="$PWD/.clang-tidy" -p "$tidy_dir" --quiet \
    >"$tidy_dir/lint-tidy.log" 2>&1 || status=$?
grep -v "warnings\? generated\.$" "$tidy_dir/lint-tidy.log" || true
[ "$status" = 0 ] || { echo "lint: clang-tidy found the above (exit $status)"; exit 1; }
echo "lint: clean"
