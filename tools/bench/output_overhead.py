#!/usr/bin/python3
"""Benchmark (not a test): what the default outputs cost (issue 23).

For every run file of configs/ (batch plans left out) and the genframe frames 9 x 3 and
20 x 10 under 20 s of El Centro, the CPU time (user + system of the chord process and any
child, e.g. gnuplot) of a whole `chord run` with the default outputs (history.csv,
summary.json, progress.log, the ParaView series, the plots, report.md) against the same run
with `output: {vtk: false, plots: false, report: false}` ("the analysis": the same whole
process with those outputs off; history.csv, summary.json and progress.log are written in
both).

    ratio = median CPU(defaults) / median CPU(outputs off)

over --runs runs of each (default 5), or --short-runs (default 21) when the first run with
outputs off takes under 0.1 s of CPU (a millisecond is 10 % of such a run); the two variants
alternate run by run, so a change of the machine's load falls on both. The least of the runs
and its ratio are printed too (stderr and the table). Prints a Markdown table and the cases
above --limit (default 1.2).

    tools/bench/output_overhead.py [--chord build/bin/chord] [--runs 5] [--short-runs 21]
        [--only SUBSTRING] [--below SECONDS] [--no-genframe] [--extra "plot_formats: [svg, png]"]

--extra adds output keys to the default run (e.g. the PNG plots), to measure them too.
"""

import argparse
import os
import re
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def cpu_of(command, cwd):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    r = subprocess.run(command, cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return cpu, r.returncode


def with_output_keys(text, keys):
    """The run file with extra top-level output keys (the catalogue's output maps are block
    maps at two spaces; a file without one gets a flow map)."""
    if re.search(r"^output:\s*$", text, re.M):
        lines = "".join(f"  {k}\n" for k in keys)
        return re.sub(r"^output:\s*\n", "output:\n" + lines, text, count=1, flags=re.M)
    return text.rstrip("\n") + "\noutput: {" + ", ".join(keys) + "}\n"


def absolute_files(text, folder):
    """`file: REL` (curve records) made absolute: the copies live in a temporary folder."""
    def repl(m):
        path = m.group(2)
        return m.group(1) + (path if os.path.isabs(path) else os.path.normpath(os.path.join(folder, path)))
    return re.sub(r"(\bfile:\s*)([^,}\s]+)", repl, text)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--chord", default=os.path.join(ROOT, "build", "bin", "chord"))
    p.add_argument("--runs", type=int, default=5)
    p.add_argument("--short-runs", type=int, default=21)
    p.add_argument("--only", default="")
    p.add_argument("--limit", type=float, default=1.2)
    p.add_argument("--below", type=float, default=0.0,
                   help="only the runs whose first run with outputs off takes less CPU (s)")
    p.add_argument("--no-genframe", action="store_true")
    p.add_argument("--extra", action="append", default=[], help="output key for the default run")
    a = p.parse_args()
    work = tempfile.mkdtemp(prefix="chord_outputs_")
    cases = []
    for folder, _, files in sorted(os.walk(os.path.join(ROOT, "configs"))):
        for f in sorted(files):
            if f.endswith(".yaml") and not ("/ida" in folder and "plan" in f):
                cases.append(os.path.join(folder, f))
    cases = [c for c in cases if a.only in c]
    generated = []
    if not a.no_genframe:
        for storeys, bays in ((9, 3), (20, 10)):
            name = f"genframe_{storeys}x{bays}_elcentro"
            if a.only not in name:
                continue
            path = os.path.join(work, name + ".yaml")
            subprocess.run([sys.executable, os.path.join(ROOT, "tools", "genframe"), "--storeys",
                            str(storeys), "--bays", str(bays), "--analysis", "ground_motion",
                            "--duration", "20", "--out", path], check=True, capture_output=True)
            generated.append(path)
    rows = []
    for case in cases + generated:
        with open(case, encoding="utf-8") as f:
            text = absolute_files(f.read(), os.path.dirname(case))
        key = (os.path.relpath(case, os.path.join(ROOT, "configs")) if case in cases else os.path.basename(case))[:-5]
        stem = re.sub(r"[^A-Za-z0-9_.-]", "_", key)
        on, off = os.path.join(work, stem + "_on.yaml"), os.path.join(work, stem + "_off.yaml")
        with open(on, "w", encoding="utf-8") as f:
            f.write(with_output_keys(text, a.extra) if a.extra else text)
        with open(off, "w", encoding="utf-8") as f:
            f.write(with_output_keys(text, ["vtk: false", "plots: false", "report: false"]))
        cpus = {"on": [], "off": []}
        codes = {}

        def once(label, run):
            out = os.path.join(work, stem + "_" + label)
            shutil.rmtree(out, ignore_errors=True)
            cpu, codes[label] = cpu_of([a.chord, "run", run, "--out", out, "--quiet"], work)
            cpus[label].append(cpu)

        once("off", off)
        if a.below > 0 and cpus["off"][0] >= a.below:
            continue
        runs = a.short_runs if cpus["off"][0] < 0.1 else a.runs
        for i in range(runs):
            for label, run in (("on", on), ("off", off)) if i % 2 == 0 else (("off", off), ("on", on)):
                if len(cpus[label]) < runs:
                    once(label, run)
        med = {k: statistics.median(v) for k, v in cpus.items()}
        least = {k: min(v) for k, v in cpus.items()}
        ratio = med["on"] / med["off"] if med["off"] > 0 else float("nan")
        least_ratio = least["on"] / least["off"] if least["off"] > 0 else float("nan")
        rows.append((key, med["off"], med["on"], ratio, codes["on"], least_ratio, runs))
        print(f"{key}: medians of {runs}: off {med['off']:.4f} s, defaults {med['on']:.4f} s, "
              f"{ratio:.2f} (least {least['off']:.4f}, {least['on']:.4f}: {least_ratio:.2f})",
              file=sys.stderr, flush=True)
    shutil.rmtree(work, ignore_errors=True)
    print("| run | outputs off, CPU s | default outputs, CPU s | ratio | least-of ratio | runs | exit |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for key, off_s, on_s, ratio, rc, least_ratio, runs in rows:
        print(f"| {key} | {off_s:.4f} | {on_s:.4f} | {ratio:.2f} | {least_ratio:.2f} | {runs} | {rc} |")
    over = [r for r in rows if r[3] > a.limit]
    print(f"\n{len(rows)} runs; above {a.limit}: " +
          (", ".join(f"{r[0]} ({r[3]:.2f})" for r in over) if over else "none"))
    ratios = [r[3] for r in rows]
    if ratios:
        print(f"{sum(r <= a.limit for r in ratios)} of {len(ratios)} at or under {a.limit}; "
              f"median ratio {statistics.median(ratios):.2f}, largest {max(ratios):.2f}")


if __name__ == "__main__":
    main()
