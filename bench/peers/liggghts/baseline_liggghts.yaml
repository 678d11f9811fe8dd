# The baseline scene (scenarios/baseline.yaml) with LIGGGHTS's contact law, for running side by side with
# LIGGGHTS (README.md beside this file): 58 S235 spheres of 5 mm in the 4 cm AL6060 cube, constant e = 0.8,
# mu = 0.1. contact.normal liggghts-hertz is LIGGGHTS's `pair_style gran model hertz tangential history`
# (Hertz with its damping from e, tangential spring with its damping, Coulomb cap); its tangential model
# comes with it. The integrator is velocity Verlet, LIGGGHTS's (fix nve/sphere: the half-kick, drift, forces
# with the half-step velocities, half-kick), so that the two codes run the same algorithm step for step;
# with pdamp's default Gear5 the same beds part from LIGGGHTS's as fast as Gear5 and Verlet part from each
# other (docs/performance.md). side_by_side.py sets the excitation point and the seed.
name: baseline-liggghts
container: {shape: box, size: [0.04, 0.04, 0.04], material: AL6060}
particles: [{count: 58, radius: 0.005, material: S235}]
materials:
  S235:   {density: 7800, youngs_modulus: 208e9,  poisson_ratio: 0.30}
  AL6060: {density: 2702, youngs_modulus: 67.7e9, poisson_ratio: 0.33}
contact: {normal: liggghts-hertz, restitution: 0.8, friction: {mu: 0.1}}
excitation: {direction: [1, 0, 0], frequency_hz: 40, gamma: 1}
gravity: [0, 0, -9.81]
simulation: {periods: 25, discard_periods: 5, integrator: verlet, container_path: liggghts-wiggle, dt: auto, seed: 1}
