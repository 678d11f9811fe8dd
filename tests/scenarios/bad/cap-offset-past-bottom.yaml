# a cap screwed in 60 mm on a 50 mm cylinder | expect: screws the cap in past the bottom | line: 5 | key: container.cylinder.cap_offset
name: bad-cap-offset-past-bottom
container:
  shape: cylinder
  cylinder: {radius: 0.02, height: 0.05, cap_offset: -0.06, axis: x}
  material: AL6060
particles: [{count: 4, radius: 0.005, material: S235}]
materials:
  S235:   {density: 7800, youngs_modulus: 208e9,  poisson_ratio: 0.30}
  AL6060: {density: 2702, youngs_modulus: 67.7e9, poisson_ratio: 0.33}
contact: {normal: gonthier, restitution: 0.8, friction: {model: sliding, mu: 0.1}}
excitation: {direction: [1, 0, 0], frequency_hz: 100, gamma: 10}
gravity: [0, 0, -9.81]
simulation: {periods: 2, discard_periods: 1}
initial_state: {fill: ordered}
