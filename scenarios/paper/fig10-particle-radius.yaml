# Fig. 10 of Meyer & Seifried (an experiment there, simulated here): reduced loss factor of steel beds of the
# same mass, about 240 g, in the 4 cm aluminium cube, shaken horizontally: 58 spheres of 5 mm (236.9 g), 464
# of 2.5 mm (236.9 g) and, in the paper, steel powder of radius 0.2-0.4 mm.
# The powder is out of reach here: 237 g of 0.3 mm spheres are about 269 000 particles with a time step 17
# times shorter than at 5 mm, nearly 10^5 times the cost of the 5 mm case (months per grid). The third case is
# therefore a stand-in of 3712 spheres of 1.25 mm (236.9 g), the finest radius whose grid still runs overnight
# here; it continues the halving ladder 5, 2.5, 1.25 mm and shows the trend towards the powder, not the
# powder. It comes last, so that the other two finish first.
# Sweeps: three variants (radius and count) on the paper's grid 40-1000 Hz x Gamma 1-40 (9 x 12 points, log
# spacing): 3 cases x 108 points.
# Compare with (Sect. 4.1.1): very similar contours; the largest differences at the local-to-global
# transition, where smaller spheres give higher eta* over a large range at high frequencies; the bouncing bed
# is little affected, high eta* at a similar stroke for all; Table 3 (r = 0.3, 2.5, 5 mm): optimal stroke from
# Eq. (18) 2.83, 2.42, 1.37 mm, measured 3.28, 3.32, 2.50 mm.
# Contact: the paper's standard setting (Sect. 3.3), sliding friction mu = 0.1 and the velocity-dependent
# restitution e(v) of the impact FEA for r = 5 mm (assets/cor/). The 5 mm tables serve every radius: smaller
# spheres see higher strain rates and bounce somewhat more (docs/fea.md, "Other radii"); `pdamp cor --radius
# R` computes tables for another radius.
# Run time here: about 6 h on one thread (1.6 min at 5 mm, 21 min at 2.5 mm, about 5.5 h at 1.25 mm, of which
# the fill takes more than 20 min); both cores roughly halve it. An estimate from single points
# (scenarios/README.md).
name: fig10-particle-radius
container: {shape: box, size: [0.04, 0.04, 0.04], material: AL6060}
particles: [{count: 58, radius: 0.005, material: S235}]
materials:
  S235:   {density: 7800, youngs_modulus: 208e9,  poisson_ratio: 0.30}
  AL6060: {density: 2702, youngs_modulus: 67.7e9, poisson_ratio: 0.33}
contact:
  normal: gonthier
  restitution:
    S235-S235: {table: ../../assets/cor/S235-S235_r5mm.csv}
    S235-AL6060: {table: ../../assets/cor/S235-AL6060_r5mm.csv}
  friction: {model: sliding, mu: 0.1}
excitation:
  direction: [1, 0, 0]
  grid:
    frequency_hz: {from: 40, to: 1000, count: 9, spacing: log}
    gamma: {from: 1, to: 40, count: 12, spacing: log}
gravity: [0, 0, -9.81]
simulation: {periods: 25, discard_periods: 5, realisations: 1, integrator: gear5, dt: auto, seed: 1}
sweep:
  variants:
    r5mm:    {particles.0.count: 58,   particles.0.radius: 0.005}
    r2.5mm:  {particles.0.count: 464,  particles.0.radius: 0.0025}
    r1.25mm: {particles.0.count: 3712, particles.0.radius: 0.00125}
