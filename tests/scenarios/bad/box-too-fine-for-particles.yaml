# a 0.5 m box of 10 um spheres: 25 000 diameters across | expect: sphere diameters across for spheres of radius 1e-05 m | line: 3 | key: container.size
name: bad-box-too-fine-for-particles
container: {shape: box, size: [0.5, 0.5, 0.5], material: AL6060}
particles: [{count: 4, radius: 1e-5, material: S235}]
materials:
  S235:   {density: 7800, youngs_modulus: 208e9,  poisson_ratio: 0.30}
  AL6060: {density: 2702, youngs_modulus: 67.7e9, poisson_ratio: 0.33}
contact: {normal: gonthier, restitution: 0.8, friction: {model: sliding, mu: 0.1}}
excitation: {direction: [1, 0, 0], frequency_hz: 100, gamma: 10}
gravity: [0, 0, -9.81]
simulation: {periods: 2, discard_periods: 1}
initial_state: {fill: ordered}
