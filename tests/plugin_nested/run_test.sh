#!/usr/bin/env bash
# Out-of-tree plugin with nested objects: install chord, build layered_bar.cpp against it
# with its own CMake project, run a run file whose element takes a list of registered
# materials, and check the force against the closed form. chord is not rebuilt.
set -euo pipefail
build_dir=$1      # chord's build tree
work=$2           # scratch folder
src=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build_dir" --prefix "$work/prefix" > "$work/install.log"
cp "$src/CMakeLists.txt" "$src/layered_bar.cpp" "$src/layered_bar.yaml" "$work/"
cmake -S "$work" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"
cmake --build "$work/build" > "$work/build.log"
cd "$work"
"$work/prefix/bin/chord" run layered_bar.yaml --out "$work/results" --quiet
# Reaction at node 1 (last column): −600 at step 5, −900 at step 10 (run file header).
awk -F, 'NR == 6 || NR == 11 {
  want = (NR == 6) ? -600 : -900; d = $NF - want; if (d < 0) d = -d;
  if (d > 1e-9 * 900) { print "wrong answer at step " $1 ": reaction " $NF ", want " want; exit 1 }
  print "step " $1 ": reaction " $NF " (closed form " want ")" }' "$work/results/history.csv"
# A wrong layer spec is refused at its location, by the material's own schema.
sed 's/fy: 150/fy: 150, typo: 1/' layered_bar.yaml > bad.yaml
if "$work/prefix/bin/chord" check bad.yaml > bad.out 2>&1; then
  echo "a layer with an unknown key was accepted"; exit 1
fi
grep -q "bad.yaml:18:" bad.out || { echo "no location in: $(cat bad.out)"; exit 1; }
grep -q "typo" bad.out || { echo "the unknown key is not named: $(cat bad.out)"; exit 1; }
echo "nested materials: ok"
