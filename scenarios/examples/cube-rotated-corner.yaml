# The baseline cube (58 steel spheres of radius 5 mm in the 4 cm aluminium cube) turned so that a body
# diagonal points along the excitation (the paper's rotated cubes, Sect. 4.2): preset corner takes the
# container's (1, 1, 1) to the lab x axis. pdamp simulates it in the container's own axes with gravity and
# the drive rotated into them, so the walls stay analytic; the run summary prints the rotated gravity.
# `pdamp design`: L = 69.3 mm along the diagonal, N_max = 66, kappa = 0.121, h = 8.4 mm.
# Run time here: 3.5 s CPU as given (15 periods), 3.5 s for 6 periods; most of it is filling the bed.
# Other orientations: {preset: x45 | y45}, {axis: [1, 0, 0], angle_deg: 30} or {euler_deg: [a, b, c]}.
name: cube-rotated-corner
container: {shape: box, size: [0.04, 0.04, 0.04], orientation: {preset: corner}, material: AL6060}
particles: [{count: 58, radius: 0.005, material: S235}]
materials:
  S235:   {density: 7800, youngs_modulus: 208e9,  poisson_ratio: 0.30}
  AL6060: {density: 2702, youngs_modulus: 67.7e9, poisson_ratio: 0.33}
contact: {normal: gonthier, restitution: 0.8, friction: {model: sliding, mu: 0.1}}
excitation: {direction: [1, 0, 0], frequency_hz: 100, gamma: 10}
gravity: [0, 0, -9.81]
simulation: {periods: 15, discard_periods: 5, integrator: gear5, dt: auto, seed: 1}
