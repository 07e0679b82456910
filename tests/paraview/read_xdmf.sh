#!/usr/bin/env bash
# ctest -L paraview: a small run, then ParaView's XDMF reader on its index (tests/paraview/read_xdmf.py).
set -euo pipefail
sphfrac=$1 pvbatch=$2 source=$3
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$sphfrac" run "$source/cases/paper/disc.toml" -o "$dir" -q --set target_count=300 --set time.end=1e-4 \
  --set output.every=2e-5 --checkpoint-every -1 > /dev/null
frames=$(ls "$dir/disc.frames" | grep -c '^[0-9]*\.h5$')
"$pvbatch" "$source/tests/paraview/read_xdmf.py" "$dir/disc.xdmf" "$frames" 300

# A 3D run (a convex polyhedron from cases/shapes/): the same reader, and the z extent must be there.
"$sphfrac" run "$source/cases/shapes/convex_polyhedron.toml" -o "$dir" -q --set spacing=0.004 \
  --set 'bodies.0.center=[0, 0.025, 0]' --set time.end=2e-5 \
  --set output.every=1e-5 --checkpoint-every -1 > /dev/null
frames=$(ls "$dir/convex_polyhedron.frames" | grep -c '^[0-9]*\.h5$')
particles=$(grep -o 'NumberOfElements="[0-9]*"' "$dir/convex_polyhedron.xdmf" | head -1 | grep -o '[0-9]*')
"$pvbatch" "$source/tests/paraview/read_xdmf.py" "$dir/convex_polyhedron.xdmf" "$frames" "$particles" 3
