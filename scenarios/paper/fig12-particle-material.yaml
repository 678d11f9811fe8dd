# Fig. 12 of Meyer & Seifried (an experiment there, simulated here): reduced loss factor of 58 spheres of
# radius 5 mm of steel (V2A), tungsten and polypropylene (PP) in the 4 cm aluminium cube, shaken horizontally.
# Sweeps: three variants of the sphere material with density and Young's modulus from the paper's Table 4 (V2A
# 7800 kg/m^3, 210 GPa; tungsten 19250 kg/m^3, 406 GPa; PP 900 kg/m^3, 1.45 GPa) on the paper's grid 40-1000
# Hz x Gamma 1-40 (9 x 12 points, log spacing): 3 cases x 108 points.
# Compare with (Sect. 4.1.2): only small quantitative differences between the three, the same form as Fig. 7:
# eta* is only weakly coupled to the particle material (the dissipation scales with the density).
# Contact: sliding friction mu = 0.1 and the steel e(v) tables of the impact FEA for all three: there is no
# FEA for tungsten or PP, and keeping e(v) fixed changes only the tabulated density and modulus, as the
# simulations of Figs. 19 and 20 do (PP, being viscoelastic, would really restitute less). Table 4 gives no
# Poisson ratio: 0.30 for all three.
# Run time here: about 4 min (0.7-2 min per case), on one thread; both cores roughly halve it. An estimate
# from single points (scenarios/README.md).
name: fig12-particle-material
container: {shape: box, size: [0.04, 0.04, 0.04], material: AL6060}
particles: [{count: 58, radius: 0.005, material: sphere}]
materials:
  sphere: {density: 7800, youngs_modulus: 210e9,  poisson_ratio: 0.30}
  AL6060: {density: 2702, youngs_modulus: 67.7e9, poisson_ratio: 0.33}
contact:
  normal: gonthier
  restitution:
    sphere-sphere: {table: ../../assets/cor/S235-S235_r5mm.csv}
    sphere-AL6060: {table: ../../assets/cor/S235-AL6060_r5mm.csv}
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
    steel:    {materials.sphere.density: 7800,  materials.sphere.youngs_modulus: 210e9}
    tungsten: {materials.sphere.density: 19250, materials.sphere.youngs_modulus: 406e9}
    plastic:  {materials.sphere.density: 900,   materials.sphere.youngs_modulus: 1.45e9}
