# Fig. 18 of Meyer & Seifried (an experiment there, simulated here): reduced loss factor of the aluminium
# cylinder of Fig. 17 (inner radius 20 mm, height 50 +- 5 mm set by the screwed cap) filled to a clearance of
# 4 mm, lying horizontally and shaken along its axis (x).
# The paper's 312 g of steel powder (radius 0.2-0.4 mm, about 350 000 particles) is out of reach here. The
# stand-in keeps what the figure is about, the clearance: 410 steel spheres of 2.5 mm (209 g) at the nominal
# height (cap_offset 0), where pdamp's ordered layers hold N_max = 446, so Eq. (21) gives kappa = 0.081 and a
# clearance of 4.04 mm along the axis (X_opt = 1.28 mm from Eq. (18); check with `pdamp design`).
# Sweeps: nothing but the paper's grid 40-1000 Hz x Gamma 1-40 (9 x 12 points, log spacing): 1 case x 108
# points.
# Compare with (Sect. 4.1.3): the same characteristics as Fig. 7; the bouncing-bed optimum at about 1.5 mm,
# close to the 1.27 mm of Eq. (18), so the clearance can be set accurately with the cap.
# Contact: the paper's standard setting (Sect. 3.3), sliding friction mu = 0.1 and the e(v) tables of the
# impact FEA. The shipped tables are for r = 5 mm; at 2.5 mm the strain rates double and e is somewhat higher
# (docs/fea.md, "Other radii"); `pdamp cor --radius 0.0025 ...` computes tables for 2.5 mm.
# Run time here: about 45 min on one thread (6 min to fill and tip over the bed, 38 min for the 108 points);
# both cores roughly halve it. An estimate from single points (scenarios/README.md).
name: fig18-cylinder
container:
  shape: cylinder
  cylinder: {radius: 0.02, height: 0.05, cap_offset: 0.0, axis: x}
  material: AL6060
particles: [{count: 410, radius: 0.0025, material: S235}]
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
# The random fill of this nearly full lying cylinder does not come to rest within the 3 s of settling (the run
# stops with a numerical failure); the ordered layers, filled standing on the cap and tipped over, do.
initial_state: {fill: ordered}
