#!/usr/bin/env bash
# `cmake --install` of a build into a scratch prefix, then a separate project that finds it with
# find_package(hallway) and links hallway::localizer (tests/install_consumer/), built and run;
# and the installed `hallway` answers --version. Usage: install_check.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build="$1" src="$2"
tmp="$(mktemp -d "${TMPDIR:-/tmp}/hallway-install-XXXXXX")"
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" > "$tmp/install.log"
test -f "$tmp/prefix/include/hallway/localizer/correlative_scan_matcher.h"
test -f "$tmp/prefix/share/doc/hallway/LICENSE"
cmake -S "$src/tests/install_consumer" -B "$tmp/consumer" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$tmp/prefix" > "$tmp/configure.log"
cmake --build "$tmp/consumer" > "$tmp/build.log"
"$tmp/consumer/consumer"
"$tmp/prefix/bin/hallway" --version
