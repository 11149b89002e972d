#!/bin/sh
# Runs one of the independent tests (SCRIPT: independent_fit_test.py, identify_test.py) with the
# first Python 3 that has NumPy and SciPy (Debian's /usr/bin/python3 first: a python3 earlier on
# PATH, e.g. pyenv's, may lack them). Exit 77 (the test's SKIP_RETURN_CODE) with a message naming
# the package when none has them.
#   run.sh SCRIPT MAGPEND WORKDIR
here=$(dirname "$0")
script=$1
shift
for py in /usr/bin/python3 python3; do
  if command -v "$py" >/dev/null 2>&1 && "$py" -c 'import numpy, scipy.integrate' 2>/dev/null; then
    exec "$py" "$here/$script" "$@"
  fi
done
echo "SKIPPED: no Python 3 with NumPy and SciPy (Debian: apt-get install python3-scipy;" \
  "scripts/install-deps installs it)"
exit 77
