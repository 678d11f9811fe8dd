# A CAD cavity with convex edges: the ribbed pocket of assets/meshes/ribbed_pocket_60x30x30_mm.stl, 60 mm
# long along the excitation, 30 mm wide and high, with a rib 4 mm thick and 10 mm high across the middle of
# the floor (28 triangles, in mm, normals out of the solid; the import flips them). 18 steel spheres of
# radius 5 mm, as many as the loose grid of the random fill holds here, stand about twice as high as the
# rib, so the bed sloshes over it between the two bays.
# `pdamp design`: N_max = 38, kappa = 1 - 18/38 = 0.526, h = 31.6 mm along x (the lump rule ignores the rib).
# Run time here: 0.9 s CPU as given (15 periods), 0.8 s for 6 periods; most of it is filling the bed.
name: ribbed-pocket-mesh
container:
  shape: mesh
  mesh: {file: ../../assets/meshes/ribbed_pocket_60x30x30_mm.stl, units: mm}
  material: AL6060
particles: [{count: 18, radius: 0.005, material: S235}]
materials:
  S235:   {density: 7800, youngs_modulus: 208e9,  poisson_ratio: 0.30}
  AL6060: {density: 2702, youngs_modulus: 67.7e9, poisson_ratio: 0.33}
contact: {normal: gonthier, restitution: 0.8, friction: {model: sliding, mu: 0.1}}
excitation: {direction: [1, 0, 0], frequency_hz: 100, gamma: 10}
gravity: [0, 0, -9.81]
simulation: {periods: 15, discard_periods: 5, integrator: gear5, dt: auto, seed: 1}
