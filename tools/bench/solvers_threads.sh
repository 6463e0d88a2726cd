#!/usr/bin/env bash
# Benchmark (not a test), issue 12: whole runs with the frontal and the sparse solver, on 1
# and 2 threads; and peak memory against model size at a fixed front. Prints Markdown rows:
# median wall time of N runs (default 3) of the whole process, iterations and status from
# summary.json, peak resident memory (/usr/bin/time -v).
#
#   tools/bench/solvers_threads.sh [N] [--big]    --big: add the 20-storey 3D frame
#
# Environment: CHORD (default build/bin/chord). The machine is shared: medians, and say so.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
runs=${1:-3}
big=${2:-}
chord=${CHORD:-$root/build/bin/chord}
gen="python3 $root/tools/genframe"
out=$(mktemp -d "${TMPDIR:-/tmp}/chord-bench.XXXXXX")
trap 'rm -rf "$out"' EXIT

median() { sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
field() { sed -n "s/.*\"$2\": *\"\{0,1\}\([^,\"}]*\).*/\1/p" "$1/summary.json" | head -1; }
elements() { sed -n 's/.*"elements": *{\(.*\)}.*/\1/p' "$1/summary.json" | tr ',' '\n' | awk -F: '{s += $2} END {print s}'; }

row() {  # label config solver threads
  local label=$1 config=$2 solver=$3 threads=$4 r=$out/run
  : > "$out/wall"; : > "$out/mem"
  for ((i = 0; i < runs; ++i)); do
    /usr/bin/time -v -o "$out/time" "$chord" run "$config" --out "$r" --quiet --solver "$solver" \
      --threads "$threads" > /dev/null || true
    awk -F': ' '/Elapsed \(wall clock\)/ {n = split($2, t, ":"); s = 0; for (k = 1; k <= n; ++k) s = s * 60 + t[k]; print s}' "$out/time" >> "$out/wall"
    awk -F': ' '/Maximum resident/ {printf "%.0f\n", $2 / 1024}' "$out/time" >> "$out/mem"
  done
  printf '| %s | %s | %s | %s | %s | %s | %.2f | %s |\n' "$label" "$(elements "$r")" \
    "$solver" "$threads" "$(field "$r" iterations)" "$(field "$r" status)" "$(median < "$out/wall")" \
    "$(median < "$out/mem")"
}

$gen --dim 2 --storeys 9 --bays 3 --elements quartic --analysis ground_motion --duration 20 \
  --dt 0.01 --out "$out/gm9.yaml" > /dev/null
echo "| case | elements | solver | threads | iterations | status | wall s (median of $runs) | peak MB |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- |"
for s in frontal sparse; do
  row "Lee's frame (5 quartics), snap-back" "$root/configs/lee_frame_5.yaml" $s 1
  row "K-frame adaptive (quartic_spread)" "$root/configs/spread/k_frame.yaml" $s 1
  row "K-frame fine mesh (40 cubics)" "$root/configs/spread/k_frame_fine.yaml" $s 1
  row "K-frame uniform mesh (96 cubics)" "$root/configs/spread/k_frame_uniform.yaml" $s 1
  row "dome (B.6) dynamic" "$root/configs/dynamic/dome_dynamic.yaml" $s 1
  row "2D 9 storeys x 3 bays, El Centro 20 s" "$out/gm9.yaml" $s 1
done
if [[ $big == --big ]]; then
  $gen --dim 3 --storeys 20 --bays 10 --frames 11 --elements quartic_hinge --analysis pushover \
    --drift 0.01 --steps 5 --out "$out/f3d.yaml" > /dev/null
  for s in frontal sparse; do for t in 1 2; do
    row "3D 20 storeys x 10 x 10 bays, quartic_hinge pushover 1 % drift" "$out/f3d.yaml" $s $t
  done; done
fi
echo
echo "Memory at a fixed front (2D, 5 bays, quartics, the front set by the bay count):"
echo "| storeys | members | peak MB frontal | peak MB sparse |"
echo "| --- | --- | --- | --- |"
for n in 10 20 40 80 160; do
  $gen --dim 2 --storeys $n --bays 5 --elements quartic --analysis pushover --drift 0.002 --steps 2 \
    --out "$out/m$n.yaml" > /dev/null
  m=()
  for s in frontal sparse; do
    /usr/bin/time -v -o "$out/time" "$chord" run "$out/m$n.yaml" --out "$out/mr" --quiet --solver $s > /dev/null || true
    m+=("$(awk -F': ' '/Maximum resident/ {printf "%.1f", $2 / 1024}' "$out/time")")
  done
  printf '| %s | %s | %s | %s |\n' $n $((n * 11)) "${m[0]}" "${m[1]}"
done
