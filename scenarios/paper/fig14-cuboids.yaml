# Fig. 14 of Meyer & Seifried: reduced loss factor of 58 steel spheres of radius 5 mm in cuboids of the cube's
# volume (64 cm^3) with edges of 2, 4 and 8 cm (Fig. 13), each shaken along either horizontal edge.
# Sweeps: three cuboids (variants; pdamp's z is up) x two in-plane excitation directions (x, y) on the paper's
# grid 40-1000 Hz x Gamma 1-40 (9 x 12 points, log spacing): 6 cases x 108 points. The paper's panels:
#  I   [2, 8, 4] cm (4 cm high): along x the short edge (a), along y the long edge (c)
#  II  [4, 8, 2] cm (2 cm high, two layers): along x the medium edge (b), along y the long edge (c)
#  III [2, 4, 8] cm (8 cm high): along x the short edge (a, the paper's III-x), along y the medium edge (b,
#      the paper's III-z)
# Compare with (Sect. 4.1.3): in the bouncing bed large differences in magnitude and optimal stroke; shaking
# along the short edge (a) gives the highest eta*, the medium and long edges (b, c) lower values than the
# cube, and their optimal strokes do not fit Eq. (18); in the fluidisation modes cuboid II is lowest, III-z
# highest, III-x not better than the cube.
# In all three cuboids pdamp's ordered layers stack square on square, which holds 64 spheres of 5 mm there
# (square and hollow layers in turn hold 62, 53 and 55), so N_max = 64 and kappa = 0.094 for the paper's 58.
# Contact: the paper's standard setting (Sect. 3.3), sliding friction mu = 0.1 and the velocity-dependent
# restitution e(v) of the impact FEA for r = 5 mm (assets/cor/).
# Run time here: about 6 min per case, 36 min for the six, on one thread; both cores roughly halve it. An estimate from single points (scenarios/README.md).
name: fig14-cuboids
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
    I:   {container.size: [0.02, 0.08, 0.04]}
    II:  {container.size: [0.04, 0.08, 0.02]}
    III: {container.size: [0.02, 0.04, 0.08]}
  excitation.direction: [[1, 0, 0], [0, 1, 0]]
