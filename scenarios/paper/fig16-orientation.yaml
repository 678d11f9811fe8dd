# Fig. 16 of Meyer & Seifried: reduced loss factor of 58 steel spheres of radius 5 mm in the 4 cm aluminium
# cube in three orientations, shaken horizontally along x: rotated 45 deg about the excitation axis x (I), 45
# deg about y so that an edge points along the excitation (II), and with a corner pointing along it (III).
# Sweeps: container.orientation x45, y45, corner on the paper's grid 40-1000 Hz x Gamma 1-40 (9 x 12 points,
# log spacing): 3 cases x 108 points. The unrotated reference is the standard case of fig22 and fig24 (and
# fig09's 58 spheres).
# Compare with (Sect. 4.1.3): all three very similar to the unrotated cube; only the fluidisation modes might
# be a little affected.
# Contact: the paper's standard setting (Sect. 3.3), sliding friction mu = 0.1 and the velocity-dependent
# restitution e(v) of the impact FEA for r = 5 mm (assets/cor/).
# Run time here: about 6 min (1.5-2 min per case), on one thread; both cores roughly halve it. An estimate
# from single points (scenarios/README.md).
name: fig16-orientation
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
  container.orientation: [{preset: x45}, {preset: y45}, {preset: corner}]
