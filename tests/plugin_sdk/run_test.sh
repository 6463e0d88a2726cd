#!/usr/bin/env bash
# Out-of-tree plugin proof: install the chord kernel, build this folder against it with its
# own CMake project, and run a run file that loads the plugin by path. chord is not rebuilt.
set -euo pipefail
build_dir=$1      # chord's build tree
work=$2           # scratch folder
src=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build_dir" --prefix "$work/prefix" > "$work/install.log"
cp "$src/CMakeLists.txt" "$src/user_truss.cpp" "$src/two_bar_truss.yaml" "$work/"
cmake -S "$work" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"
cmake --build "$work/build" > "$work/build.log"
cd "$work"
"$work/prefix/bin/chord" run two_bar_truss.yaml --out "$work/results" --quiet
# Expected apex deflection −0.0390625 and support reaction 5 (hand results in the run file).
awk -F, 'NR == 2 {
  d = $8 + 0.0390625; r = $9 - 5;
  if (d < 0) d = -d; if (r < 0) r = -r;
  if (d > 1e-12 || r > 1e-9) { print "wrong answer: uy=" $8 " reaction=" $9; exit 1 }
  print "user plugin answer ok: uy=" $8 " reaction=" $9 }' "$work/results/history.csv"
grep -q user_truss "$work/results/summary.json"
