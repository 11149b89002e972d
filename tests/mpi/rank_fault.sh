#!/usr/bin/env bash
# A rank that goes silent while it holds a tile, a rank that leaves the job, and a tile that
# fails on a worker rank: the run ends with an error (never a hang), and no result.json claims
# success; the failed tile's message reaches the spec's result.json.
#
#   tests/mpi/rank_fault.sh MAGPEND MPIEXEC SOURCE_DIR WORK_DIR
set -uo pipefail
magpend=$1 mpiexec=$2 src=$3 work=$4
. "$(dirname "$0")/common.sh"
rm -rf "$work"
mkdir -p "$work"
status=0
for fault in stall:1 exit:1 throw:1; do
  out="$work/${fault/:/-}"
  MAGPEND_MPI_FAULT=$fault MAGPEND_MPI_TIMEOUT_S=5 timeout 120 "$mpiexec" --oversubscribe -n 2 \
    "$magpend" run -q --profile quick --out "$out" "$src/experiments/fig06a.yaml" \
    >"$out.log" 2>&1
  rc=$?
  if [ $rc -eq 0 ] || [ $rc -eq 124 ]; then
    echo "FAIL: $fault: exit status $rc (0: the fault went unnoticed; 124: the run hung)" >&2
    status=1
  fi
  if [ "$fault" = stall:1 ] && ! grep -q "rank 1 (host .*) sent no result for tile .* within 5 s" "$out.log"; then
    echo "FAIL: $fault: rank 0 did not name the silent rank:" >&2
    cat "$out.log" >&2
    status=1
  fi
  if [ "$fault" = throw:1 ] && ! { [ $rc -eq 1 ] &&
      grep -q '"message": ".*MAGPEND_MPI_FAULT: tile [0-9]* failed on rank 1' "$out/fig06a/result.json"; }; then
    echo "FAIL: $fault: exit $rc, the failed tile is not the spec's failure:" >&2
    cat "$out.log" "$out/fig06a/result.json" >&2
    status=1
  fi
  if [ -f "$out/fig06a/result.json" ] && grep -q '"status": "ok"' "$out/fig06a/result.json"; then
    echo "FAIL: $fault: a result.json says ok" >&2
    status=1
  fi
  echo "$fault: exit $rc: $(grep -m1 -E "rank|process" "$out.log")"
done
exit $status
