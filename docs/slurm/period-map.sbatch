#!/bin/bash
# A 1000 × 1000 period map (Fig 6a's setup, 25 times the paper's number of cells) on a Slurm
# cluster: 4 nodes × 32 ranks of one core each. Submit with `sbatch docs/slurm/period-map.sbatch`
# from a checkout whose build/magpend was built on the cluster with MPI (CMake prints
# "magpend: MPI ON"); docs/mpi.md says how long it takes.
#SBATCH --job-name=magpend-map
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=32
#SBATCH --cpus-per-task=1
#SBATCH --time=00:30:00
#SBATCH --output=magpend-map-%j.log
set -euo pipefail

out=${SCRATCH:-$PWD}/magpend-map-$SLURM_JOB_ID
mkdir -p "$out/specs"
# The spec: Fig 6a's, with 1000 frequencies and 1000 amplitudes (and its own id).
sed -e 's/^id: fig06a$/id: map1000/' -e 's/count: 200}/count: 1000}/g' experiments/fig06a.yaml \
  >"$out/specs/map1000.yaml"
build/magpend validate "$out/specs/map1000.yaml"   # on the login side: a mistake costs no queue time

# One rank per core: each rank computes one tile at a time (tiles.hpp, distributed.hpp); rank 0
# also hands the tiles out and writes every file. Under Slurm's PMIx the ranks find each other
# through srun (Debian's Open MPI is built with PMIx); elsewhere use mpirun -n $SLURM_NTASKS.
srun --mpi=pmix build/magpend run --out "$out" "$out/specs/map1000.yaml"
