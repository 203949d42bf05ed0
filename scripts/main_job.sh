#!/usr/bin/env bash
# The main job: install, build, then run a small homogeneous-cooling case of rods (with the
# LAMMPS-sphere reference run) and write its plot to out/main/main_job.png.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh "$@"
export PYTHONDONTWRITEBYTECODE=1      # no __pycache__ in tools/
/usr/bin/python3 tools/run_main_job.py --lmp build/lmp --out out/main
