# Fig. 7 of Meyer & Seifried: reduced loss factor (top) and motion modes (bottom) of 550 steel (S235) spheres
# of radius 2.5 mm in the 4 cm aluminium (AL6060) cube, shaken horizontally (along x).
# Sweeps: nothing but the paper's grid 40-1000 Hz x Gamma 1-40 (9 x 12 points, log spacing): 1 case x 108
# points.
# Compare with (Sect. 3.3): solid-like only at 40 Hz, Gamma = 1 (eta* = 0.22, m_eff = 0.88 m_bed); local
# fluidisation at 40-250 Hz, Gamma <= 2 (eta* = 0.2-0.35); global fluidisation over a large area (eta* =
# 0.2-0.5, the medium values at the local-to-global transition near Gamma = 3); bouncing bed and decoupled for
# Gamma >= 10, decoupled above 150 Hz (eta* = 0.05-0.15, m_eff down to 0.45 m_bed); bouncing-bed contours
# follow lines of constant stroke, optimum at X_opt = 0.76 mm in the DEM against 0.51 mm from Eq. (18), with
# about 80 % of the loss of Eq. (19). Eq. (21) with the paper's N_max = 573 gives kappa = 0.04; pdamp's
# ordered layers hold 565, so kappa = 0.027 and X_opt = 0.34 mm here (`pdamp design`).
# Contact: the paper's standard setting (Sect. 3.3), sliding friction mu = 0.1 and the e(v) tables of the
# impact FEA. The shipped tables are for r = 5 mm; at 2.5 mm the strain rates double and e is somewhat higher
# (docs/fea.md, "Other radii"); `pdamp cor --radius 0.0025 ...` computes tables for 2.5 mm.
# Run time here: the fill takes under a minute; the 108 points need 5.16e7 steps in all (dt = t_c/20 ...
# t_c/57, 23 dbar/e for the e(v) tables' damping; 2.1e7 of them at 40 Hz): 28.1 min of CPU, 14.6 min of wall
# time on both threads of a quiet 2-core machine (docs/maps.md).
name: fig07-550-spheres
container: {shape: box, size: [0.04, 0.04, 0.04], material: AL6060}
particles: [{count: 550, radius: 0.0025, material: S235}]
materials:
  S235:   {density: 7800, youngs_modulus: 208e9,  poisson_ratio: 0.30}
  AL6060: {density: 2702, youngs_modulus: 67.7e9, poisson_ratio: 0.33}
contact:
  normal: gonthier
  restitution:
    S235-S235: {table: ../../assets/cor/S235-S235_r5mm.csv}
    S235-AL6060: {table: ../../assets/cor/S235-AL6060_r5mm.csv}
  friction: {model: sliding, mu: 0.1}
excitation:
  direction: [1, 0, 0]
  grid:
    frequency_hz: {from: 40, to: 1000, count: 9, spacing: log}
    gamma: {from: 1, to: 40, count: 12, spacing: log}
gravity: [0, 0, -9.81]
simulation: {periods: 25, discard_periods: 5, realisations: 1, integrator: gear5, dt: auto, seed: 1}
