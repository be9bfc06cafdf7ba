#!/usr/bin/env bash
# The source lint: clang-format over every tracked .cpp and .h (no difference allowed), then the
# clang-tidy checks of .clang-tidy (a declaration and its definition name their parameters alike)
# over every source of the project's folders, any finding an error. Exit status non-zero on any
# difference or finding.
#   tools/lint.sh
# HALLWAY_TIDY_DIR: the build folder of the compile commands (default build-tidy; configured here,
# not built). Needs clang-format, clang++-14, clang-tidy-14 and run-clang-tidy-14 (Debian's
# clang-tidy-14 and clang-14 packages).
set -euo pipefail
cd "$(dirname "$0")/.."
tidy_dir=${HALLWAY_TIDY_DIR:-build-tidy}

echo "lint: clang-format"
git ls-files -z '*.cpp' '*.h' | xargs -0 clang-format --dry-run -Werror

echo "lint: clang-tidy (compile commands in $tidy_dir)"
mkdir -p "$tidy_dir"
cmake -S . -B "$tidy_dir" -DCMAKE_EXPORT_COMPILE_COMMANDS=ON -DHALLWAY_PCH=OFF -DCMAKE_UNITY_BUILD=OFF \
  -DCMAKE_CXX_COMPILER=clang++-14 >"$tidy_dir/lint-configure.log" 2>&1 ||
  { cat "$tidy_dir/lint-configure.log"; exit 1; }
# The checks, WarningsAsErrors and the header filter come from .clang-tidy; the file regex keeps
# the project's own sources (third-party code is only ever included, and the filter skips it).
run-clang-tidy-14 -p "$tidy_dir" -j "$(nproc)" -quiet "$PWD/(localizer|sim|render|harness|tools|fuzz|tests)/"
echo "lint: clean"
