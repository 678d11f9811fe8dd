# Fig. 20 of Meyer & Seifried: reduced loss factor of 58 spheres of radius 5 mm in the 4 cm aluminium cube,
# shaken horizontally, with the spheres' Young's modulus 210 GPa, 1000 GPa (diamond) and 1.1 MPa (silicone),
# everything else kept.
# Sweeps: materials.S235.youngs_modulus on the paper's grid 40-1000 Hz x Gamma 1-40 (9 x 12 points, log
# spacing): 3 cases x 108 points.
# Compare with (Sect. 4.1.4): at 1000 GPa almost no difference; at 1.1 MPa the bouncing bed shifts to much
# higher strokes (the soft contacts enlarge the effective clearance) and the fluidisation modes appear only
# below 100 Hz.
# The 1.1 MPa case does not run yet: under its own weight the soft bed presses its contacts in by about 5 % of
# the effective radius, and pdamp stops the settling of the bed there as a numerical failure (overlap limit 5
# %), whatever simulation.dt says. It comes last, so that the two stiff cases finish first.
# Contact: the paper's standard setting (Sect. 3.3), sliding friction mu = 0.1 and the velocity-dependent
# restitution e(v) of the impact FEA for r = 5 mm (assets/cor/).
# Run time here: about 7 min for the two stiff cases (1.6 min at 210 GPa, 4.7 min at 1000 GPa), on one thread;
# both cores roughly halve it. An estimate from single points (scenarios/README.md).
name: fig20-youngs-modulus
container: {shape: box, size: [0.04, 0.04, 0.04], material: AL6060}
particles: [{count: 58, radius: 0.005, material: S235}]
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
sweep:
  materials.S235.youngs_modulus: [210e9, 1000e9, 1.1e6]
