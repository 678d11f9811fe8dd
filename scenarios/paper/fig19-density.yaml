# Fig. 19 of Meyer & Seifried: reduced loss factor of 58 spheres of radius 5 mm in the 4 cm aluminium cube,
# shaken horizontally, with the steel's density replaced by 900 and 19250 kg/m^3 (the PP and tungsten of Table
# 4), everything else kept.
# Sweeps: materials.S235.density 7800, 900, 19250 on the paper's grid 40-1000 Hz x Gamma 1-40 (9 x 12 points,
# log spacing): 3 cases x 108 points.
# Compare with (Sect. 4.1.4): only minor differences; eta* is independent of the density.
# Contact: the paper's standard setting (Sect. 3.3), sliding friction mu = 0.1 and the velocity-dependent
# restitution e(v) of the impact FEA for r = 5 mm (assets/cor/).
# Run time here: about 8 min (1.6, 4.6 and 1.7 min per case: light spheres need a shorter step), on one
# thread; both cores roughly halve it. An estimate from single points (scenarios/README.md).
name: fig19-density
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
  materials.S235.density: [7800, 900, 19250]
