#!/bin/sh
# solid_helix.sh D_MM PITCH_MM NCOIL [NQ NL]: the rate of a solid helix (docs/helix.md 8), both end
# faces clamped, the END face moved 0.01 mm along the axis z without rotation; ccx 2.20, C3D20R,
# E = 206 GPa, nu = 0.3, d = 1.6 mm.  Prints the rate in N/mm.  Runs in a temporary folder.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
gmsh -3 "$here/solid_helix.geo" -setnumber D "$1" -setnumber p "$2" -setnumber ncoil "$3" \
     -setnumber nq "${4:-4}" -setnumber nl "${5:-24}" -format inp -o mesh.inp > gmsh.log 2>&1
# keep the nodes, the 20-node bricks (as C3D20R) and the node sets of gmsh's file
awk '/^\*ELEMENT/ { keep = ($0 ~ /C3D20/); if (keep) print "*ELEMENT, TYPE=C3D20R, ELSET=EALL"; next }
     /^\*NSET/ { keep = 1; print; next }
     /^\*NODE/ { keep = 1; print "*NODE, NSET=NALL"; next }
     /^\*/ { keep = 0; next }
     keep { print }' mesh.inp > solid.inp
cat >> solid.inp <<EOD
*MATERIAL, NAME=STEEL
*ELASTIC
206000., 0.3
*SOLID SECTION, ELSET=EALL, MATERIAL=STEEL
*BOUNDARY
START, 1, 3, 0.
END, 1, 2, 0.
*STEP
*STATIC
*BOUNDARY
END, 3, 3, -0.01
*NODE PRINT, NSET=END, TOTALS=ONLY
RF
*END STEP
EOD
OMP_NUM_THREADS=1 ccx -i solid > ccx.log 2>&1
awk '/total force/ { getline; getline; printf "%.6f N/mm\n", -$3 / 0.01 }' solid.dat
