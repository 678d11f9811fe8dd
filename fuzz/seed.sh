#!/usr/bin/env bash
# Builds the seed corpora of the fuzz targets from the project's own good and bad files, into
# BUILD/fuzz-corpus/TARGET/ (BUILD defaults to build-fuzz). The mesh target's first byte picks the format
# (0: STL, 1: OBJ, 2: PLY), so its seeds are the files with that byte in front.
set -euo pipefail
src="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:-$src/build-fuzz}/fuzz-corpus"
rm -rf "$out"
mkdir -p "$out"/{scenario,set,mesh,state,cor,results}
cp "$src"/scenarios/*.yaml "$src"/scenarios/*/*.yaml "$src"/tests/scenarios/bad/*.yaml "$out/scenario/"
printf 'excitation.frequency_hz=60\nparticles.0.count=40\n' >"$out/set/two"
printf 'excitation={direction: [1, 0, 0], grid: {frequency_hz: [120, 400], gamma: [4, 15]}}\n' >"$out/set/grid"
printf 'sweep={contact.friction.mu: [0.1, 0.3]}\ncontainer.size.0=0.05\n' >"$out/set/sweep"
printf 'simulation.dt={steps_per_contact: 30}\n' >"$out/set/dt"
for f in "$src"/assets/meshes/*.stl; do
  { printf '\0'; cat "$f"; } >"$out/mesh/$(basename "$f")"
done
# A small ASCII STL, OBJ and PLY of one tetrahedron.
{ printf '\0'; printf 'solid t\n'; for tri in "0 0 0  0 10 0  10 0 0" "0 0 0  10 0 0  0 0 10" \
  "0 0 0  0 0 10  0 10 0" "10 0 0  0 10 0  0 0 10"; do set -- $tri
  printf 'facet normal 0 0 0\nouter loop\nvertex %s %s %s\nvertex %s %s %s\nvertex %s %s %s\nendloop\nendfacet\n' "$@"
done; printf 'endsolid t\n'; } >"$out/mesh/tet.stl"
{ printf '\1'; printf 'v 0 0 0\nv 10 0 0\nv 0 10 0\nv 0 0 10\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n'; } >"$out/mesh/tet.obj"
{ printf '\2'; printf 'ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n'
  printf 'element face 4\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n10 0 0\n0 10 0\n0 0 10\n'
  printf '3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n'; } >"$out/mesh/tet.ply"
h='id,radius,density,x,y,z,vx,vy,vz,wx,wy,wz'
printf '%s\n0,0.005,7800,0,0,0,0,0,0,0,0,0\n1,0.005,7800,0.011,0,0,0,0,0,0,0,0\n' "$h" >"$out/state/two"
printf '%s\n2,0.005,7800,0.011,0,0,0,0,0,0,0,0\n1,0.005,2702,0,0,0,1,0,0,0,0,0\n' "$h" >"$out/state/liggghts"
cp "$src"/assets/cor/*.csv "$out/cor/"
# Results files: any the build tree's tests left behind (a few small ones are enough).
find "$src/build" -name '*.h5' -size -200k 2>/dev/null | head -20 | while read -r f; do
  cp "$f" "$out/results/$(echo "$f" | md5sum | cut -c1-12).h5"
done
for d in "$out"/*; do
  # Each target also replays its regression inputs (fuzz/regressions/TARGET) as seeds.
  t="$(basename "$d")"
  if [ -d "$src/fuzz/regressions/$t" ]; then cp "$src/fuzz/regressions/$t"/* "$d/" 2>/dev/null || true; fi
  echo "$t: $(ls "$d" | wc -l) seeds"
done
