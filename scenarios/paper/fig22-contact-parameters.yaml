# Figs. 22 and 23 of Meyer & Seifried: reduced loss factor (and, in the results, the split of the loss into
# normal and friction contacts) of 58 steel spheres of radius 5 mm in the 4 cm aluminium cube, shaken
# horizontally, for the paper's four contact settings.
# Sweeps: four variants on the paper's grid 40-1000 Hz x Gamma 1-40 (9 x 12 points, log spacing): 4 cases x
# 108 points.
#  standard: the FEA e(v) tables and mu = 0.1 (Sect. 3.3)
#  e_0.5:    a constant e = 0.5, mu = 0.1
#  e_0.99:   a constant e = 0.99, mu = 0.1
#  mu_0.5:   the FEA e(v) tables and mu = 0.5
# Compare with (Sect. 4.1.4): the contour changes little (0.5 < e < 0.99, 0.1 < mu < 0.5); e = 0.5 moves the
# bouncing-bed optimum slightly to higher strokes and normal impacts dominate the loss; e = 0.99 keeps the
# optimum but gives high eta* over a much larger area below it, friction dominating; mu = 0.5 leaves the
# bouncing bed unchanged, slightly higher values at the local-to-global transition, friction dominating.
# Run time here: about 8 min (0.5-2.7 min per case), on one thread; both cores roughly halve it. An estimate
# from single points (scenarios/README.md).
name: fig22-contact-parameters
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
  variants:
    standard: {contact.friction.mu: 0.1}
    e_0.5:    {contact.restitution: 0.5}
    e_0.99:   {contact.restitution: 0.99}
    mu_0.5:   {contact.friction.mu: 0.5}
