#!/bin/sh
# The foreign logs committed in tests/independent/foreign_logs/ are what foreign_logs.py writes:
# runs it into WORKDIR and compares file by file. Exit 77 (skipped) without a Python 3.
#   foreign_logs.sh WORKDIR
here=$(dirname "$0")
for py in /usr/bin/python3 python3; do
  if command -v "$py" >/dev/null 2>&1; then
    rm -rf "$1" && "$py" "$here/foreign_logs.py" "$1" || exit 1
    if ! diff -r "$here/foreign_logs" "$1"; then
      echo "tests/independent/foreign_logs/ differs from foreign_logs.py's output: run" \
        "python3 tests/independent/foreign_logs.py tests/independent/foreign_logs"
      exit 1
    fi
    exit 0
  fi
done
echo "SKIPPED: no Python 3"
exit 77
