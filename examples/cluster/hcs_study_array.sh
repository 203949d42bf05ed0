#!/bin/bash
# The HCS study grid as a job array, one case per array task: xi = 1.5 2 3 4 times
# e_n = 0.88 0.96 (task k: xi = XIS[k mod 4], e_n = ENS[k div 4]). Each case runs as
# tools/run_hcs_study.py runs it (its start, in.hcs settings, folder name and result.json),
# so that tools/run_hcs_study.py --report-only draws the study figures (README.md).
#   sbatch examples/cluster/hcs_study_array.sh
#   sbatch --array=0-3 --export=ALL,N=8000,ENS=0.9 examples/cluster/hcs_study_array.sh
# Settings: examples/cluster/hcs_common.sh (N, SEED, VTH, LMP, PYTHON, OUT), and
#   XIS, ENS  the grid (default "1.5 2 3 4" and "0.88 0.96"; --array=0-(count-1))
#   TSTOP     stop once T_tr/T_tr(0) < TSTOP (default 0.04, as tools/run_hcs_study.py)
#   LMP_ARGS  more lmp arguments, e.g. "-k on g 1 -sf kk -pk kokkos neigh half newton off"
#             with sbatch --ntasks=1 --gpus-per-task=1 (one GPU per case)
# Outputs: hcs-study-ARRAYJOBID/rods_xiXI_enEN_NN_sSEED/ (README.md).
#SBATCH --job-name=hcs-study
#SBATCH --array=0-7
#SBATCH --ntasks=16
#SBATCH --cpus-per-task=1
#SBATCH --time=02:00:00
#SBATCH --output=hcs-study-%A_%a.out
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

read -r -a xis <<< "${XIS:-1.5 2 3 4}"
read -r -a ens <<< "${ENS:-0.88 0.96}"
task=${SLURM_ARRAY_TASK_ID:-0}
(( task < ${#xis[@]} * ${#ens[@]} )) ||
  die "array task $task: the grid has only ${#xis[@]} x ${#ens[@]} cases"
# %g as in the case names of tools/hcs/runner.py (xi 2, not 2.0)
XI=$(printf '%g' "${xis[task % ${#xis[@]}]}")
EN=$(printf '%g' "${ens[task / ${#xis[@]}]}")
TSTOP=${TSTOP:-0.04}
# tcool bounds the cooling stage (1.2 Haff times of the sphere gas for the drop to TSTOP) and
# spaces the snapshots, as in tools/hcs/runner.py
tcool=$(awk -v t="$TSTOP" 'BEGIN { printf "%.10g", 1.2 * (1 / sqrt(t) - 1) }')
case=rods_xi${XI}_en${EN}_N${N}_s${SEED}
START=data

hcs_outdir "${SLURM_SUBMIT_DIR:-$PWD}/hcs-study-${SLURM_ARRAY_JOB_ID:-local}"
mkdir -p "$case"
cd "$case"
echo "case $case (array task $task)"
hcs_start
SECONDS=0
# shellcheck disable=SC2086  # LMP_ARGS and HCS_VARS are lists of words
srun "$LMP" ${LMP_ARGS:-} -in "$HCS_INPUT" -log log.lammps -screen none -var prefix hcs \
  "${START_VARS[@]}" -var en "$EN" -var elastic 5 -var tcool "$tcool" -var tstop "$TSTOP" \
  -var modes 16 -var nsnap 12 -var ndump 0 -var damping reduced ${HCS_VARS:-}
wall=$SECONDS
# result.json as tools/hcs/runner.py writes it: the analysis (numpy only), then the case
"$PYTHON" - "$ROOT/tools" "$case" "$SEED" "$VTH" "$wall" "${SLURM_NTASKS:-1}" <<'EOF'
import os
import sys
tools, name, seed, vth, wall, ranks = sys.argv[1:]
sys.path.insert(0, tools)
from hcs import analysis
r = analysis.analyze(os.path.abspath("hcs"), os.path.abspath("log.lammps"))
r.update(name=name, kind="rods", seed=int(seed), vth=float(vth), wall_s=float(wall),
         np=int(ranks))
analysis.save(r, "result.json")
print(f"{name}: {wall} s; Haff t0 = {r.get('t0_fit_tr', float('nan')):.5g} s, Enskog sphere "
      f"t0 = {r.get('t0_enskog', float('nan')):.5g} s, {r['collisions_per_particle']:.1f} collisions per particle")
EOF
