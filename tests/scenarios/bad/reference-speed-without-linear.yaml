# a reference speed given for the gonthier law | expect: only the linear normal law has a reference speed | line: 8 | key: contact.reference_speed_m_s
name: bad-reference-speed-without-linear
container: {shape: box, size: [0.04, 0.04, 0.04], material: AL6060}
particles: [{count: 4, radius: 0.005, material: S235}]
materials:
  S235:   {density: 7800, youngs_modulus: 208e9,  poisson_ratio: 0.30}
  AL6060: {density: 2702, youngs_modulus: 67.7e9, poisson_ratio: 0.33}
contact: {normal: gonthier, restitution: 0.8, reference_speed_m_s: 1.0}
excitation: {direction: [1, 0, 0], frequency_hz: 100, gamma: 10}
gravity: [0, 0, -9.81]
simulation: {periods: 2, discard_periods: 1}
initial_state: {fill: ordered}
