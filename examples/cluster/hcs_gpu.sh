#!/bin/bash
# The paper's homogeneous cooling case (examples/hcs/in.hcs, N = 32768 rods) on GPUs with the
# /kk styles: one MPI rank per GPU. Needs an lmp built with KOKKOS for the GPU
# (doc/kokkos_spherocyl.rst). Submit from the repository root:
#   sbatch examples/cluster/hcs_gpu.sh
#   sbatch --nodes=2 --export=ALL,LMP=$HOME/spherocyl/build-kk/lmp,N=262144 examples/cluster/hcs_gpu.sh
# Settings: examples/cluster/hcs_common.sh, and KOKKOS_PK (the -pk kokkos options, default
# "neigh half newton off"; add "gpu/aware off" if the MPI library is not CUDA-aware).
# Outputs: hcs-gpu-JOBID/ (README.md).
#SBATCH --job-name=hcs-gpu
#SBATCH --nodes=1
#SBATCH --ntasks-per-node=4
#SBATCH --gpus-per-task=1
#SBATCH --cpus-per-task=4
#SBATCH --time=01:00:00
#SBATCH --output=hcs-gpu-%j.out
# site-specific: remove one '#' and fill in
##SBATCH --partition=PARTITION
##SBATCH --account=ACCOUNT
set -euo pipefail

# sbatch runs a copy of this script, so the repository is found from the submission folder
ROOT=${SPHEROCYL_ROOT:-${SLURM_SUBMIT_DIR:-$(dirname "$0")/../..}}
[[ -f $ROOT/examples/cluster/hcs_common.sh ]] || ROOT=$ROOT/../..
[[ -f $ROOT/examples/cluster/hcs_common.sh ]] ||
  { echo "error: submit from the repository root or set SPHEROCYL_ROOT" >&2; exit 1; }
ROOT=$(cd "$ROOT" && pwd)
# shellcheck source=hcs_common.sh
source "$ROOT/examples/cluster/hcs_common.sh"
KOKKOS_PK=${KOKKOS_PK:-neigh half newton off}

hcs_outdir "${SLURM_SUBMIT_DIR:-$PWD}/hcs-gpu-${SLURM_JOB_ID:-local}"
hcs_start
# Each rank sees all GPUs of its node (--gpu-bind=none) and LAMMPS gives the rank of local
# index k the GPU k mod g, g = GPUs of the node. (Bound to one GPU each by SLURM, every rank
# would see its GPU as device 0 and would need "-k on g 1".)
# shellcheck disable=SC2086  # KOKKOS_PK and HCS_VARS are lists of words
srun --gpu-bind=none "$LMP" -k on g "${SLURM_GPUS_ON_NODE:-1}" -sf kk -pk kokkos $KOKKOS_PK \
  -in "$HCS_INPUT" -log log.lammps -var en "$EN" -var prefix hcs "${START_VARS[@]}" \
  ${HCS_VARS:-}
hcs_analyze
