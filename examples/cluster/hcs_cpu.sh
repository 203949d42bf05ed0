#!/bin/bash
# The paper's homogeneous cooling case (examples/hcs/in.hcs: N = 32768 rods, xi = 3,
# e_n = 0.88) on CPU cores, one MPI rank per core. Submit from the repository root:
#   sbatch examples/cluster/hcs_cpu.sh
#   sbatch --ntasks=128 --export=ALL,LMP=$HOME/spherocyl/build/lmp,EN=0.96 examples/cluster/hcs_cpu.sh
# Settings: examples/cluster/hcs_common.sh. Outputs: hcs-cpu-JOBID/ (README.md).
#SBATCH --job-name=hcs-cpu
#SBATCH --ntasks=64
#SBATCH --cpus-per-task=1
#SBATCH --time=02:00:00
#SBATCH --output=hcs-cpu-%j.out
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

hcs_outdir "${SLURM_SUBMIT_DIR:-$PWD}/hcs-cpu-${SLURM_JOB_ID:-local}"
hcs_start
# shellcheck disable=SC2086  # HCS_VARS is a list of words
srun "$LMP" -in "$HCS_INPUT" -log log.lammps -var en "$EN" -var prefix hcs \
  "${START_VARS[@]}" ${HCS_VARS:-}
hcs_analyze
