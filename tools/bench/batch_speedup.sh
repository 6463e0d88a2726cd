#!/usr/bin/env bash
# Speed-up of `chord batch` from 1 to 2 workers: local worker processes (--jobs 1 -> 2) and,
# when mpirun is there and chord was built with MPI, MPI ranks (-np 1 -> 2). Each batch
# starts from an empty results folder; the gathered tables are compared (they must be equal).
#   tools/bench/batch_speedup.sh [PLAN]      default configs/ida/ida_plan.yaml
# Environment: CHORD (default build/bin/chord), WORK (scratch folder, default a mktemp dir).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
chord=${CHORD:-$root/build/bin/chord}
plan=${1:-$root/configs/ida/ida_plan.yaml}
work=${WORK:-$(mktemp -d)}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_rmaps_base_oversubscribe=1

seconds() {  # seconds of wall time of "$@"
  local start end
  start=$(date +%s.%N)
  "$@" > /dev/null
  end=$(date +%s.%N)
  echo "$end - $start" | bc -l
}

run() {  # label, out, command...
  local label=$1 out=$2
  shift 2
  rm -rf "$out"
  local t
  t=$(seconds "$@" --out "$out" --quiet)
  printf '%-28s %8.2f s   %s\n' "$label" "$t" "$(tail -1 "$out/batch.log")" >&2
  echo "$t"
}

echo "plan: $plan ($(nproc) cores)" >&2
t1=$(run "local --jobs 1" "$work/j1" "$chord" batch "$plan" --jobs 1)
t2=$(run "local --jobs 2" "$work/j2" "$chord" batch "$plan" --jobs 2)
cmp -s "$work/j1/results.csv" "$work/j2/results.csv" || { echo "tables differ (jobs)" >&2; exit 1; }
printf 'speed-up local 1 -> 2 workers: %.2f\n' "$(echo "$t1 / $t2" | bc -l)"

kernel_lib=$(dirname "$chord")/../lib/libchord_app.so
if command -v mpirun > /dev/null && [[ $(ldd "$kernel_lib" 2>/dev/null) == *libmpi* ]]; then
  m1=$(run "mpirun -np 1" "$work/m1" mpirun -np 1 "$chord" batch "$plan")
  m2=$(run "mpirun -np 2" "$work/m2" mpirun -np 2 "$chord" batch "$plan")
  cmp -s "$work/j1/results.csv" "$work/m2/results.csv" || { echo "tables differ (mpi)" >&2; exit 1; }
  printf 'speed-up MPI 1 -> 2 ranks: %.2f\n' "$(echo "$m1 / $m2" | bc -l)"
fi
[[ -n ${WORK:-} ]] || rm -rf "$work"
