# Fig. 25 (top) of Meyer & Seifried (an experiment there, simulated here): reduced loss factor of 464 steel
# spheres of radius 2.5 mm (236.9 g) in the 4 cm aluminium cube, shaken horizontally: the monodisperse system.
# The polydisperse system of Fig. 25 (bottom), the same spheres with 117 g of steel powder (radius 0.2-0.4 mm)
# in their gaps, is left out: the powder is about 130 000 particles with a time step eight times shorter
# (weeks to months per grid here), and no feasible stand-in plays its part: the gaps of a 2.5 mm bed pass only
# grains below about 0.4 mm (the throat between three touching spheres is 0.155 R), so coarser grains would
# lie on top of the bed instead of filling it, a different system.
# Sweeps: nothing but the paper's grid 40-1000 Hz x Gamma 1-40 (9 x 12 points, log spacing): 1 case x 108
# points. The same bed is fig10's r2.5mm case.
# Compare with (Sect. 4.2): against the polydisperse system, completely different contours: the monodisperse
# bed has its high eta* in the bouncing-bed area, where the polydisperse one stays low; the polydisperse one
# is high above 500 Hz up to Gamma = 15 and at 70-250 Hz for Gamma > 10.
# Contact: the paper's standard setting (Sect. 3.3), sliding friction mu = 0.1 and the e(v) tables of the
# impact FEA. The shipped tables are for r = 5 mm; at 2.5 mm the strain rates double and e is somewhat higher
# (docs/fea.md, "Other radii"); `pdamp cor --radius 0.0025 ...` computes tables for 2.5 mm.
# Run time here: about 21 min, on one thread; both cores roughly halve it. An estimate from single points
# (scenarios/README.md).
name: fig25-monodisperse-464-spheres
container: {shape: box, size: [0.04, 0.04, 0.04], material: AL6060}
particles: [{count: 464, radius: 0.0025, material: S235}]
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
