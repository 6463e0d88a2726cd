#!/usr/bin/env bash
# Out-of-tree plugin proof: install chord (kernel and chord::beam), build this folder against
# it with its own CMake project, and run the run files that load the plugins by path: a truss
# from the SDK alone, and a beam element built on chord::beam's BeamElement2d with a user
# law. chord is not rebuilt.
set -euo pipefail
build_dir=$1      # chord's build tree
work=$2           # scratch folder
src=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build_dir" --prefix "$work/prefix" > "$work/install.log"
cp "$src/CMakeLists.txt" "$src/user_truss.cpp" "$src/two_bar_truss.yaml" "$src/user_beam.cpp" \
   "$src/cantilever.yaml" "$work/"
cmake -S "$work" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"
cmake --build "$work/build" -j2 > "$work/build.log"
cd "$work"
"$work/prefix/bin/chord" run two_bar_truss.yaml --out "$work/results" --quiet
# Expected apex deflection −0.0390625 and support reaction 5 (hand results in the run file).
awk -F, 'NR == 2 {
  d = $8 + 0.0390625; r = $9 - 5;
  if (d < 0) d = -d; if (r < 0) r = -r;
  if (d > 1e-12 || r > 1e-9) { print "wrong answer: uy=" $8 " reaction=" $9; exit 1 }
  print "user plugin answer ok: uy=" $8 " reaction=" $9 }' "$work/results/history.csv"
grep -q user_truss "$work/results/summary.json"

# The beam element: tip deflection P L^3/(3 EI) and rotation P L^2/(2 EI) (cantilever.yaml)
# to a relative 1e-9 (the large-displacement chord element differs by O(theta^2) = 4e-12).
"$work/prefix/bin/chord" run cantilever.yaml --out "$work/beam_results" --quiet
awk -F, 'NR == 2 {
  uy = -1.0 * 8 / (3 * 1e6); rz = -1.0 * 4 / (2 * 1e6);
  du = ($8 - uy) / uy; dr = ($9 - rz) / rz;
  if (du < 0) du = -du; if (dr < 0) dr = -dr; du += 0; dr += 0;
  if (du > 1e-9 || dr > 1e-9) { printf "wrong answer: uy=%.15g (%.15g) rz=%.15g (%.15g)\n", $8, uy, $9, rz; exit 1 }
  printf "user beam answer ok: uy=%.15g (closed form %.15g, rel. %.2g), rz=%.15g (%.15g, rel. %.2g)\n", $8, uy, du, $9, rz, dr }' \
  "$work/beam_results/history.csv"
grep -q user_beam "$work/beam_results/summary.json"
# The plugin needs libchord_beam.so of the installed package.
readelf -d "$work/build/libuser_beam.so" | grep -q 'libchord_beam.so'
