# A CAD cavity: the hexagonal pocket of assets/meshes/hex_prism_af40_l40_mm.stl (40 mm across the flats,
# which face the excitation, 40 mm deep, axis vertical; 20 triangles, in mm, normals out of the solid as a
# CAD tool writes them; the import flips them into the cavity and says so). 24 steel spheres of radius
# 5 mm: as many as the loose grid of the random fill holds in this lid-less cavity; more are placed on
# ordered sites instead (with a note).
# `pdamp design`: N_max = 42, kappa = 1 - 24/42 = 0.429, h = 17.1 mm along x.
# Run time here: 0.8 s CPU as given (15 periods), 0.7 s for 6 periods; most of it is filling the bed.
name: hex-prism-mesh
container:
  shape: mesh
  mesh: {file: ../../assets/meshes/hex_prism_af40_l40_mm.stl, units: mm}
  material: AL6060
particles: [{count: 24, radius: 0.005, material: S235}]
materials:
  S235:   {density: 7800, youngs_modulus: 208e9,  poisson_ratio: 0.30}
  AL6060: {density: 2702, youngs_modulus: 67.7e9, poisson_ratio: 0.33}
contact: {normal: gonthier, restitution: 0.8, friction: {model: sliding, mu: 0.1}}
excitation: {direction: [1, 0, 0], frequency_hz: 100, gamma: 10}
gravity: [0, 0, -9.81]
simulation: {periods: 15, discard_periods: 5, integrator: gear5, dt: auto, seed: 1}
