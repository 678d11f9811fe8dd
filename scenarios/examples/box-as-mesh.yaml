# The baseline (58 steel spheres of radius 5 mm in the 4 cm cube) with `walls: mesh`: the box is tessellated
# (12 triangles) and the run takes the mesh path (Bullet BVH candidates, sphere-triangle contacts with edge
# and vertex ownership) instead of the six analytic planes. The bed, the contacts and eta* are those of the
# analytic run (--set container.walls=auto) to every printed digit; a step costs about a third more here.
# `pdamp mesh export box-as-mesh.yaml box.stl` writes the tessellated box.
# Run time here: 2.6 s CPU as given (15 periods), 2.6 s for 6 periods; most of it is filling the bed.
name: box-as-mesh
container: {shape: box, size: [0.04, 0.04, 0.04], walls: mesh, material: AL6060}
particles: [{count: 58, radius: 0.005, material: S235}]
materials:
  S235:   {density: 7800, youngs_modulus: 208e9,  poisson_ratio: 0.30}
  AL6060: {density: 2702, youngs_modulus: 67.7e9, poisson_ratio: 0.33}
contact: {normal: gonthier, restitution: 0.8, friction: {model: sliding, mu: 0.1}}
excitation: {direction: [1, 0, 0], frequency_hz: 100, gamma: 10}
gravity: [0, 0, -9.81]
simulation: {periods: 15, discard_periods: 5, integrator: gear5, dt: auto, seed: 1}
