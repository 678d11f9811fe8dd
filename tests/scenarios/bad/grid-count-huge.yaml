# a grid axis of two billion points (would expand into 2e9 study items) | expect: allowed: at most 10000 points per grid axis, got '2000000000' | line: 12 | key: excitation.grid.frequency_hz.count
name: bad-grid-count-huge
container: {shape: box, size: [0.04, 0.04, 0.04], material: AL6060}
particles: [{count: 4, radius: 0.005, material: S235}]
materials:
  S235:   {density: 7800, youngs_modulus: 208e9,  poisson_ratio: 0.30}
  AL6060: {density: 2702, youngs_modulus: 67.7e9, poisson_ratio: 0.33}
contact: {normal: gonthier, restitution: 0.8, friction: {model: sliding, mu: 0.1}}
excitation:
  direction: [1, 0, 0]
  grid:
    frequency_hz: {from: 40, to: 1000, count: 2000000000, spacing: log}
    gamma: {from: 1, to: 40, count: 12, spacing: log}
gravity: [0, 0, -9.81]
simulation: {periods: 2, discard_periods: 1}
initial_state: {fill: ordered}
