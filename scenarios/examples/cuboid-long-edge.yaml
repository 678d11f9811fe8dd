# A cuboid of the kind of the paper's Fig. 13, shaken along its long edge: 80 x 20 x 40 mm, the volume of
# the 4 cm cube of scenarios/baseline.yaml, with its bed (58 steel spheres of radius 5 mm). Two spheres fit
# across the 20 mm width, so the bed is a slab of two rows that slides along the 80 mm edge.
# `pdamp design`: N_max = 62, kappa = 1 - 58/62 = 0.065, clearance h = kappa L = 5.2 mm along x (the cube's
# is 4.8 mm along its 40 mm edge).
# Run time here: 2.4 s CPU as given (15 periods), 2.9 s for 6 periods; most of it is filling the bed.
# Keys: docs/scenario-reference.md; containers: docs/containers.md.
name: cuboid-long-edge
container: {shape: box, size: [0.08, 0.02, 0.04], material: AL6060}
particles: [{count: 58, radius: 0.005, material: S235}]
materials:
  S235:   {density: 7800, youngs_modulus: 208e9,  poisson_ratio: 0.30}
  AL6060: {density: 2702, youngs_modulus: 67.7e9, poisson_ratio: 0.33}
contact: {normal: gonthier, restitution: 0.8, friction: {model: sliding, mu: 0.1}}
excitation: {direction: [1, 0, 0], frequency_hz: 100, gamma: 10}
gravity: [0, 0, -9.81]
simulation: {periods: 15, discard_periods: 5, integrator: gear5, dt: auto, seed: 1}
