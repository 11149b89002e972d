# Sourced by the MPI tests after `mpiexec` is set: Open MPI's settings for a test machine, and a
# skip (77) where the MPI runtime cannot start two processes at all.
# Containers run as root; Open MPI refuses that unless told. The tests oversubscribe 2 cores.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
# Containers often forbid the cross-process memory copy Open MPI's shared-memory transport tries.
export OMPI_MCA_btl_vader_single_copy_mechanism=none
# An MPI runtime that cannot start two processes here (no network, no shared memory) is the
# environment's problem, not magpend's: skipped (77) with mpirun's own message.
if ! out=$(timeout 60 "$mpiexec" --oversubscribe -n 2 true 2>&1); then
  echo "SKIP: $mpiexec cannot start 2 processes here:" >&2
  echo "$out" >&2
  exit 77
fi
