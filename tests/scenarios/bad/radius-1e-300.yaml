# a radius of 1e-300 m (hung the fill) | expect: is outside the plausible range of a particle radius; allowed: [1e-06, 1] m, got '1e-300' | line: 4 | key: particles.0.radius
name: bad-radius-1e-300
container: {shape: box, size: [0.04, 0.04, 0.04], material: AL6060}
particles: [{count: 4, radius: 1e-300, material: S235}]
materials:
  S235:   {density: 7800, youngs_modulus: 208e9,  poisson_ratio: 0.30}
  AL6060: {density: 2702, youngs_modulus: 67.7e9, poisson_ratio: 0.33}
contact: {normal: gonthier, restitution: 0.8, friction: {model: sliding, mu: 0.1}}
excitation: {direction: [1, 0, 0], frequency_hz: 100, gamma: 10}
gravity: [0, 0, -9.81]
simulation: {periods: 2, discard_periods: 1}
initial_state: {fill: ordered}
