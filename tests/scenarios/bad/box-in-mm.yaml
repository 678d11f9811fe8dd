# a box given in mm where m are expected (grew to 6.7 GB) | expect: did you mean mm? ([40, 40, 40] mm is [0.04, 0.04, 0.04] m) | line: 3 | key: container.size
name: bad-box-in-mm
container: {shape: box, size: [40, 40, 40], material: AL6060}
particles: [{count: 4, radius: 0.005, material: S235}]
materials:
  S235:   {density: 7800, youngs_modulus: 208e9,  poisson_ratio: 0.30}
  AL6060: {density: 2702, youngs_modulus: 67.7e9, poisson_ratio: 0.33}
contact: {normal: gonthier, restitution: 0.8, friction: {model: sliding, mu: 0.1}}
excitation: {direction: [1, 0, 0], frequency_hz: 100, gamma: 10}
gravity: [0, 0, -9.81]
simulation: {periods: 2, discard_periods: 1}
initial_state: {fill: ordered}
