# The paper's Fig. 15: 56 steel spheres of radius 5 mm in the 4 cm cube divided by 3 horizontal plates of
# zero thickness into four compartments 10 mm high, 14 spheres in each, each compartment filled on its own.
# A compartment is exactly one sphere diameter high, so each bed is a single layer that moves in its plane
# between floor and ceiling, and the plates stop the bed from moving as one tall lump.
# `pdamp design`: N_max = 4 x 16 = 64, kappa = 0.125, h = 5 mm along x.
# Run time here: 1.3 s CPU as given (15 periods), 1.1 s for 6 periods; most of it is filling the bed.
name: cube-layers
container: {shape: box, size: [0.04, 0.04, 0.04], layers: {count: 3, thickness: 0.0}, material: AL6060}
particles: [{count: 56, radius: 0.005, material: S235}]
materials:
  S235:   {density: 7800, youngs_modulus: 208e9,  poisson_ratio: 0.30}
  AL6060: {density: 2702, youngs_modulus: 67.7e9, poisson_ratio: 0.33}
contact: {normal: gonthier, restitution: 0.8, friction: {model: sliding, mu: 0.1}}
excitation: {direction: [1, 0, 0], frequency_hz: 100, gamma: 10}
gravity: [0, 0, -9.81]
simulation: {periods: 15, discard_periods: 5, integrator: gear5, dt: auto, seed: 1}
