#!/usr/bin/env bash
# tools/check_commits.py on a scratch repository: a good commit passes; a long subject, a missing
# body and a missing blank line each fail naming the commit; an unknown range is exit 2.
set -euo pipefail
check="$(cd "$(dirname "$0")/.." && pwd)/tools/check_commits.py"
repo=$(mktemp -d)
trap 'rm -rf "$repo"' EXIT
cd "$repo"
git init -q .
git config user.email t@example.org
git config user.name test
commit() { git commit -q --allow-empty -m "$1"; }
commit $'Good subject\n\nA body that says why.'
python3 "$check" HEAD >/dev/null || { echo "a good commit failed"; exit 1; }
expect_fail() {
  local out
  if out=$(python3 "$check" HEAD~1..HEAD); then echo "accepted: $1"; exit 1; fi
  grep -q "$(git rev-parse --short=12 HEAD)" <<<"$out" || { echo "finding does not name the commit: $out"; exit 1; }
}
commit "$(printf 'x%.0s' {1..73})"$'\n\nbody'
expect_fail "a 73-character subject"
commit "No body"
expect_fail "a commit without a body"
commit $'Subject\nbody without a blank line'
expect_fail "no blank line after the subject"
set +e
python3 "$check" no-such-rev >/dev/null 2>&1
rc=$?
set -e
[ "$rc" = 2 ] || { echo "an unknown range gave exit $rc, not 2"; exit 1; }
echo "commit messages: ok"
