# shellcheck shell=bash disable=SC2034  # (variables for the scripts that source this file)
# Sourced by the job scripts of this folder (not submitted itself): settings from the
# environment, the job's output folder, the start of the gas, the analysis.
#
# Settings (export them before sbatch, or sbatch --export=ALL,NAME=VALUE,...):
#   LMP       LAMMPS executable built with SPHEROCYL (default: lmp on PATH)
#   N         number of rods (default 32768, the paper's N)
#   XI, EN    aspect ratio and normal restitution (default 3, 0.88)
#   VTH, SEED initial sqrt(T/m) in m/s and random seed of the start (default 5, 1)
#   START     data: write the start with tools/make_hcs_data.py (default; needs PYTHON);
#             lattice: in.hcs puts n^3 rods on a lattice itself (N must be a cube)
#   DATA      with START=data: an existing data file instead of a new one
#   PYTHON    Python 3 for tools/ (default: python3): numpy for the start file and the
#             study's result.json, matplotlib too for tools/hcs_analyze.py
#   HCS_VARS  more -var settings for in.hcs, e.g. "-var tstop 0.04 -var ndump 8"
#   OUT       output folder (default: one per job in the submission folder)

export LC_ALL=C               # decimal points in printf and awk
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}

LMP=${LMP:-lmp}
N=${N:-32768}
XI=${XI:-3}
EN=${EN:-0.88}
VTH=${VTH:-5}
SEED=${SEED:-1}
START=${START:-data}
PYTHON=${PYTHON:-python3}
HCS_INPUT=$ROOT/examples/hcs/in.hcs

die() { echo "error: $*" >&2; exit 1; }

command -v "$LMP" > /dev/null || die "LMP=$LMP is not an executable (set LMP=/path/to/lmp)"

# hcs_outdir DEFAULT: makes the output folder (OUT, else DEFAULT) and changes into it
hcs_outdir() {
  OUT=${OUT:-$1}
  mkdir -p "$OUT"
  cd "$OUT" || exit 1
  echo "output folder: $PWD"
}

# hcs_start: START_VARS = the -var settings of the start (written here if START=data)
hcs_start() {
  case $START in
    data)
      if [[ -n ${DATA:-} ]]; then
        [[ -f $DATA ]] || die "DATA=$DATA does not exist"
      else
        DATA=data.start
        "$PYTHON" "$ROOT/tools/make_hcs_data.py" --n "$N" --xi "$XI" --vth "$VTH" \
          --seed "$SEED" --spherocyl "$DATA" || die "tools/make_hcs_data.py failed"
      fi
      START_VARS=(-var data "$DATA")
      ;;
    lattice)
      local n
      n=$(awk -v N="$N" 'BEGIN { n = int(N^(1/3) + 0.5); if (n^3 == N) print n }')
      [[ -n $n ]] || die "START=lattice needs a cube N (n^3 rods), not N=$N"
      START_VARS=(-var start lattice -var n "$n" -var xi "$XI" -var vth "$VTH"
                  -var seed "$SEED")
      ;;
    *) die "START must be data or lattice, not $START" ;;
  esac
}

# hcs_analyze: the Haff fit and the other numbers of tools/hcs_analyze.py into result.json;
# skipped, with the command for later, where PYTHON lacks numpy or matplotlib (the run's
# outputs are complete without it)
hcs_analyze() {
  local cmd=("$PYTHON" "$ROOT/tools/hcs_analyze.py" --prefix "$PWD/hcs" --log "$PWD/log.lammps"
             --json "$PWD/result.json")
  if ! "$PYTHON" -c "import numpy, matplotlib" 2> /dev/null; then
    echo "analysis skipped: $PYTHON lacks numpy or matplotlib; later: ${cmd[*]:1}"
    return 0
  fi
  "${cmd[@]}" || die "analysis failed: ${cmd[*]}"
}
