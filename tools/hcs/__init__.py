"""SPHEROCYL homogeneous-cooling (HCS) analysis tools.

Modules:
  params    geometry, inertia, contact parameters of the paper's gas
            (doc/physics_reference.rst)
  kinetics  Enskog collision rate, Haff's law, Luding two-temperature model, tau scaling
  fits      Haff t0 fit, D_c fit, quality factor Delta(tau), T_tr/T_rot ratio, kurtosis
  lammpslog LAMMPS log, screen output and fix ave/time readers
  lammpsdump LAMMPS text dump reader
  datafile  overlap-free initial configurations (atom_style spherocyl and sphere data files)
  modes     breakdown (clustering / vortex) detection from compute hcs/modes output
  plots     the validation figures
  runner    running LAMMPS for single cases and the study grid
"""
