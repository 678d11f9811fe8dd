# 0.45 m box of 0.25 mm spheres: 900 diameters across, a fill lattice of 7e8 sites | expect: would hold about 7.31e+08 sites and need about 35.1 GB of memory | key: container | stage: bed
name: bad-lattice-too-large
container: {shape: box, size: [0.45, 0.45, 0.45], material: AL6060}
particles: [{count: 4, radius: 0.00025, material: S235}]
materials:
  S235:   {density: 7800, youngs_modulus: 208e9,  poisson_ratio: 0.30}
  AL6060: {density: 2702, youngs_modulus: 67.7e9, poisson_ratio: 0.33}
contact: {normal: gonthier, restitution: 0.8, friction: {model: sliding, mu: 0.1}}
excitation: {direction: [1, 0, 0], frequency_hz: 100, gamma: 10}
gravity: [0, 0, -9.81]
simulation: {periods: 2, discard_periods: 1}
initial_state: {fill: ordered}
