#!/usr/bin/python3
"""Write overlap-free HCS initial configurations (atom_style spherocyl and/or sphere data files).

Example:
  tools/make_hcs_data.py --n 1000 --xi 3 --vth 5 --seed 1 --spherocyl data.rods --sphere data.spheres
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from hcs import datafile, params  # noqa: E402


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--n", type=int, default=1000, help="number of rods (default 1000)")
    p.add_argument("--xi", type=float, default=3.0, help="aspect ratio (l + 2r)/(2r) >= 1")
    p.add_argument("--eta", type=float, default=params.ETA, help="packing fraction (0.045)")
    p.add_argument("--vp", type=float, default=params.VP, help="particle volume (m^3)")
    p.add_argument("--density", type=float, default=params.DENSITY)
    p.add_argument("--vth", type=float, default=5.0,
                   help="thermal speed sqrt(T/m) of the start (m/s); T = m vth^2")
    p.add_argument("--seed", type=int, default=12345)
    p.add_argument("--spherocyl", help="atom_style spherocyl data file to write")
    p.add_argument("--sphere", help="atom_style sphere data file to write (same volume, "
                   "positions and velocities)")
    a = p.parse_args(argv)
    if not a.spherocyl and not a.sphere:
        p.error("give --spherocyl and/or --sphere")
    gas = params.Gas(a.n, a.xi, vp=a.vp, eta=a.eta, density=a.density)
    conf = datafile.Configuration(gas, gas.mass * a.vth**2, seed=a.seed)
    if a.spherocyl:
        conf.write_spherocyl(a.spherocyl)
    if a.sphere:
        conf.write_sphere(a.sphere)
    print(f"{gas}  T_tr={conf.tr_temperature():.6g} T_rot={conf.rot_temperature():.6g} "
          f"orientation redraws={conf.redraws}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
