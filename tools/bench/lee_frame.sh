#!/usr/bin/env bash
# Benchmark (not a test): run Lee's frame end to end N times and print the median wall time.
#
#   tools/bench/lee_frame.sh [N]          N runs (default 30)
#
# Each run is a whole `chord run` process on configs/lee_frame_5.yaml (start-up, plugin loading,
# reading the run file, the analysis through the snap-back, writing the result files), timed
# from outside. The analysis alone is reported too: summary.json's wall_seconds.
#
# Environment: CHORD (the executable; default build/bin/chord), CONFIG (default
# configs/lee_frame_5.yaml), WARMUP (untimed runs first, default 3).
set -euo pipefail

root=$(cd "$(dirname "$0")/../.." && pwd)
runs=${1:-30}
chord=${CHORD:-$root/build/bin/chord}
config=${CONFIG:-$root/configs/lee_frame_5.yaml}
warmup=${WARMUP:-3}

[[ $runs =~ ^[1-9][0-9]*$ ]] || { echo "usage: $0 [N]   (N > 0 runs)" >&2; exit 2; }
[[ -x $chord ]] || { echo "no chord executable at $chord (build first, or set CHORD)" >&2; exit 2; }
[[ -f $config ]] || { echo "no run file $config" >&2; exit 2; }

out=$(mktemp -d "${TMPDIR:-/tmp}/chord-bench.XXXXXX")
trap 'rm -rf "$out"' EXIT

for ((i = 0; i < warmup; ++i)); do "$chord" run "$config" --out "$out/run" --quiet > /dev/null; done

: > "$out/process.txt"
: > "$out/analysis.txt"
for ((i = 0; i < runs; ++i)); do
  start=$(date +%s%N)
  "$chord" run "$config" --out "$out/run" --quiet > /dev/null
  end=$(date +%s%N)
  echo $(( (end - start) / 1000 )) >> "$out/process.txt"   # microseconds
  sed -n 's/.*"wall_seconds": *\([0-9.eE+-]*\).*/\1/p' "$out/run/summary.json" >> "$out/analysis.txt"
  status=$(sed -n 's/.*"status": *"\([a-z]*\)".*/\1/p' "$out/run/summary.json")
  [[ $status == completed ]] || { echo "run $((i + 1)) ended with status '$status'" >&2; exit 1; }
done

# Median, minimum and maximum of the numbers in a file, scaled by $2 (awk: no bc needed).
stats() {
  sort -g "$1" | awk -v scale="$2" '{ x[NR] = $1 * scale }
    END { m = (NR % 2) ? x[(NR + 1) / 2] : (x[NR / 2] + x[NR / 2 + 1]) / 2; print m, x[1], x[NR] }'
}

read -r pmed pmin pmax < <(stats "$out/process.txt" 0.001)     # microseconds -> ms
read -r amed amin amax < <(stats "$out/analysis.txt" 1000)     # seconds -> ms
steps=$(sed -n 's/.*"steps": *\([0-9]*\).*/\1/p' "$out/run/summary.json")
echo "Lee's frame end to end: $(basename "$config"), $runs runs after $warmup warm-up, $steps steps each"
printf 'median wall time, whole process:   %8.3f ms   (min %.3f, max %.3f)\n' "$pmed" "$pmin" "$pmax"
printf 'median wall time, analysis only:   %8.3f ms   (min %.3f, max %.3f; summary.json wall_seconds)\n' \
  "$amed" "$amin" "$amax"
