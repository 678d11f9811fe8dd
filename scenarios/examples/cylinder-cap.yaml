# The paper's Fig. 17 cylinder: inner radius 20 mm, nominal height 50 mm, lying along the excitation (axis
# x), with the adjustable cap screwed in by 5 mm, so the cavity is 45 mm long (the fixed cap stays at
# x = -25 mm). 230 steel spheres of radius 2.5 mm, chosen for a clearance of 20 mm along the axis:
# `pdamp design`: N_max = 414, kappa = 1 - 230/414 = 0.444, h = kappa L = 20.0 mm.
# The walls are analytic (curved wall and two caps). The bed is filled standing on the fixed cap, the
# movable cap as the lid, and then settles under gravity onto the curved wall; that collapse dominates the
# run time. Change the clearance with --set container.cylinder.cap_offset=... (+ screws the cap out).
# Run time here: 43 s CPU as given (15 periods), 36 s for 6 periods; most of it is filling the bed.
name: cylinder-cap
container:
  shape: cylinder
  cylinder: {radius: 0.02, height: 0.05, cap_offset: -0.005, axis: x}
  material: AL6060
particles: [{count: 230, radius: 0.0025, material: S235}]
materials:
  S235:   {density: 7800, youngs_modulus: 208e9,  poisson_ratio: 0.30}
  AL6060: {density: 2702, youngs_modulus: 67.7e9, poisson_ratio: 0.33}
contact: {normal: gonthier, restitution: 0.8, friction: {model: sliding, mu: 0.1}}
excitation: {direction: [1, 0, 0], frequency_hz: 100, gamma: 10}
gravity: [0, 0, -9.81]
simulation: {periods: 15, discard_periods: 5, integrator: gear5, dt: auto, seed: 1}
