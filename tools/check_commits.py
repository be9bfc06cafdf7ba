#!/usr/bin/env python3
"""The house rule for commit messages, over the commits of a revision range:

  check_commits.py REV_RANGE      e.g. origin/main..HEAD (tools/lint.sh passes its argument)

A subject of at most 72 characters, a blank line, then a body that says why. Each finding names
the commit; exit 1 when there is one, 2 when the range is not one git knows.
"""
import subprocess
import sys

MAX_SUBJECT = 72


def messages(rev_range):
    try:
        out = subprocess.run(["git", "log", "--format=%H%x00%B%x01", rev_range], check=True,
                             capture_output=True, text=True).stdout
    except subprocess.CalledProcessError as e:
        sys.stderr.write(f"check_commits.py: {rev_range}: {e.stderr.strip()}\n")
        sys.exit(2)
    for entry in out.split("\x01"):
        entry = entry.strip("\n")
        if entry:
            sha, _, message = entry.partition("\x00")
            yield sha[:12], message


def problems(message):
    lines = message.rstrip("\n").split("\n")
    subject = lines[0]
    if len(subject) > MAX_SUBJECT:
        yield f"subject of {len(subject)} characters (at most {MAX_SUBJECT})"
    if len(lines) < 2 or lines[1].strip():
        yield "no blank line after the subject" if len(lines) >= 2 else "no body"
    elif not any(line.strip() for line in lines[2:]):
        yield "no body"


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    found = 0
    for sha, message in messages(sys.argv[1]):
        for p in problems(message):
            print(f"{sha} {message.splitlines()[0][:60]!r}: {p}")
            found += 1
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
