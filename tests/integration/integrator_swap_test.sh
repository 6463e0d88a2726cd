#!/usr/bin/env bash
# Integrators are plugins chosen by name in the run file: install chord once, then run the same
# run file with Newmark, HHT-alpha and generalized-alpha by changing only its integrator line,
# on the INSTALLED binary (nothing is rebuilt), and check that all three complete with close
# responses.
#   integrator_swap_test.sh <chord build tree> <scratch folder> <chord source tree>
set -euo pipefail
build_dir=$1
work=$2
src=$3
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build_dir" --prefix "$work/prefix" > "$work/install.log"
chord="$work/prefix/bin/chord"
# The installed binary finds the installed integrator plugins, not the build tree's.
for name in newmark hht generalized_alpha; do
  "$chord" plugins | awk -v n="$name" -v p="$work/prefix/" '$1 == n && index($3, p) == 1 { ok = 1 }
    END { if (!ok) { print "installed chord does not load " n " from " p; exit 1 } }'
done
# The cantilever with a tip mass and a 5 % dashpot (thesis 6.5.1): omega = 13.94 rad/s,
# dt = 0.009 s (omega dt = 0.125), P = 1 kN sin(10 t), 2223 steps to 20 s.
base="$src/configs/dynamic/cantilever_tip_mass_damped.yaml"
line='integrator: {type: newmark, beta: 0.25, gamma: 0.5}'
grep -qF "$line" "$base" || { echo "no '$line' in $base"; exit 1; }
declare -A integrator=(
  [newmark]="$line"
  [hht]='integrator: {type: hht, alpha: -0.1}'
  [generalized_alpha]='integrator: {type: generalized_alpha, rho_inf: 0.8}'
)
for name in newmark hht generalized_alpha; do
  # Only the integrator line differs (checked: one changed line).
  awk -v from="$line" -v to="${integrator[$name]}" '{ i = index($0, from);
      if (i) $0 = substr($0, 1, i - 1) to substr($0, i + length(from)); print }' \
      "$base" > "$work/$name.yaml"
  changed=$(diff "$base" "$work/$name.yaml" | grep -c '^>' || true)
  if [ "$name" != newmark ] && [ "$changed" != 1 ]; then
    echo "$name: expected exactly one changed line, got $changed"; exit 1
  fi
  "$chord" run "$work/$name.yaml" --out "$work/$name" --quiet
  grep -q '"status": "completed"' "$work/$name/summary.json" || {
    echo "$name: run did not complete"; cat "$work/$name/summary.json"; exit 1; }
  grep -q "integrator $name" "$work/$name/progress.log" || {
    echo "$name: progress.log does not name the integrator"; exit 1; }
done
# Tip displacement histories (column node2.uy) step by step. At omega dt = 0.125 the three
# schemes' period errors and numerical damping ratios are a few tenths of a per cent at most
# (HHT alpha = -0.1, generalized-alpha rho_inf = 0.8), next to the 5 % physical damping: the
# histories must stay within 2 % of the peak response of one another (measured: 0.15 % and
# 0.03 %), and must differ at all (a different scheme really ran: > 1e-6 of the peak).
for name in hht generalized_alpha; do
  paste -d, "$work/newmark/history.csv" "$work/$name/history.csv" | awk -F, -v name="$name" '
    NR == 1 { n = NF / 2; for (i = 1; i <= n; ++i) { if ($i == "node2.uy") a = i; if ($i == "time") t = i }
              next }
    { if ($t != $(t + n)) { print name ": time columns differ at row " NR; bad = 1; exit 1 }
      u = $a; v = $(a + n); d = u - v; if (d < 0) d = -d; if (u < 0) u = -u;
      if (d > dmax) dmax = d; if (u > umax) umax = u; rows++ }
    END { if (bad) exit 1;
          if (rows < 2223) { print name ": only " rows " steps"; exit 1 }
          printf "%s vs newmark: max |difference| %.4g m, peak %.4g m (%.3f %%)\n", name, dmax, umax, 100 * dmax / umax;
          if (dmax > 0.02 * umax) { print name ": responses differ by more than 2 % of the peak"; exit 1 }
          if (dmax < 1e-6 * umax) { print name ": identical to newmark: was the integrator used?"; exit 1 } }'
done
echo "integrator swap on the installed binary ok"
