#!/usr/bin/python3
"""Benchmark (not a test): chord's start-up against the floor of this machine (issue 23).

Times whole processes, each started with posix_spawn and reaped with wait4, round-robin (one
of each per round, so that all of them see the same load), after --warmup untimed rounds:

- /bin/true and a C++ "hello world" linking libstdc++ (compiled here with c++ -O2): the
  floor, what any C++ process costs on this machine;
- `chord --help` (the executable and its linked libraries, no plugin, no file);
- `chord check configs/lee_frame_5.yaml` (reading the run file, loading its plugins,
  building and checking the model);
- `chord run` of Lee's frame cut to one load step, outputs off (history.csv, summary.json,
  progress.log), with CHORD_TRACE_STARTUP=1: besides the whole process, the time to the first
  iteration counted from the fork — the wall time from just before posix_spawn to the
  CLOCK_MONOTONIC time chord prints when the first step starts, and the CPU time and minor
  page faults the kernel counted for the process up to then;
- `chord run configs/lee_frame_5.yaml` with its default outputs (--full), the whole run.

Prints a Markdown table of medians (and the least wall time) over --runs rounds: wall time,
CPU time (user + system, from wait4) and minor page faults. --baseline OTHER_CHORD times
another build's chord rows in the same rounds (before and after in one sitting).

    tools/bench/startup.py [--chord build/bin/chord] [--baseline OTHER/bin/chord] [--runs 30]
        [--warmup 3] [--full]
"""

import argparse
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
TRACE = re.compile(r"chord startup: first iteration at monotonic (\d+) ns; since the fork "
                   r"([0-9.]+) ms CPU, (\d+) minor page faults")

HELLO = '#include <iostream>\nint main() { std::cout << "hello\\n"; }\n'

# Lee's frame (configs/lee_frame_5.yaml) to its first load step only, outputs off.
ONE_STEP = """analysis:
  type: static
  phases:
    - {control: load, increment: 0.1, steps: 1, sign: keep}
  solution:
    iterations: 6
    reformations: 6
    tolerance: 1.0e-6
    norm: force
    reference: {force: 2.0, moment: 100.0}
output:
  track:
    - {node: 3, dof: uy}
  vtk: false
  plots: false
  report: false
"""


def one_step_run_file(directory):
    with open(os.path.join(ROOT, "configs", "lee_frame_5.yaml")) as f:
        text = f.read()
    model = text[:text.index("\nanalysis:") + 1]  # everything before the analysis
    path = os.path.join(directory, "lee_frame_one_step.yaml")
    with open(path, "w") as f:
        f.write(model + ONE_STEP)
    return path


def spawn(argv, env, stderr_path):
    """Runs argv; returns (wall s, CPU s, minor faults, start ns, exit status)."""
    null = os.open(os.devnull, os.O_WRONLY)
    err = os.open(stderr_path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
    actions = [(os.POSIX_SPAWN_DUP2, null, 1), (os.POSIX_SPAWN_DUP2, err, 2)]
    start = time.monotonic_ns()
    pid = os.posix_spawn(argv[0], argv, env, file_actions=actions)
    _, status, usage = os.wait4(pid, 0)
    wall = (time.monotonic_ns() - start) * 1e-9
    os.close(null)
    os.close(err)
    return wall, usage.ru_utime + usage.ru_stime, usage.ru_minflt, start, status


def median(values):
    return statistics.median(values) if values else float("nan")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--chord", default=os.path.join(ROOT, "build", "bin", "chord"))
    parser.add_argument("--runs", type=int, default=30)
    parser.add_argument("--warmup", type=int, default=3)
    parser.add_argument("--baseline", help="another chord executable, timed in the same rounds")
    parser.add_argument("--full", action="store_true",
                        help="also the whole run of configs/lee_frame_5.yaml, default outputs")
    args = parser.parse_args()
    chord = os.path.abspath(args.chord)
    builds = [("", chord)]
    if args.baseline:
        builds.insert(0, (" (baseline)", os.path.abspath(args.baseline)))
    for _, executable in builds:
        if not os.access(executable, os.X_OK):
            sys.exit(f"no chord executable at {executable} (build first, or give --chord)")

    scratch = tempfile.mkdtemp(prefix="chord-startup.")
    try:
        env = dict(os.environ)
        env.pop("CHORD_TRACE_STARTUP", None)
        traced = dict(env, CHORD_TRACE_STARTUP="1")
        one_step = one_step_run_file(scratch)
        lee = os.path.join(ROOT, "configs", "lee_frame_5.yaml")
        cases = [("`/bin/true`", ["/bin/true"], env)]
        compiler = shutil.which(os.environ.get("CXX", "c++"))
        if compiler:
            source = os.path.join(scratch, "hello.cpp")
            with open(source, "w") as f:
                f.write(HELLO)
            hello = os.path.join(scratch, "hello")
            subprocess.run([compiler, "-O2", source, "-o", hello], check=True)
            cases.append(("C++ hello world (libstdc++)", [hello], env))
        for label, executable in builds:
            cases += [
                (f"`chord --help`{label}", [executable, "--help"], env),
                (f"`chord check configs/lee_frame_5.yaml`{label}", [executable, "check", lee], env),
                (f"`chord run`, one step, outputs off{label}",
                 [executable, "run", one_step, "--quiet", "--out", os.path.join(scratch, "one")],
                 traced),
            ]
            if args.full:
                cases.append((f"`chord run configs/lee_frame_5.yaml`, default outputs{label}",
                              [executable, "run", lee, "--quiet", "--out",
                               os.path.join(scratch, "full")], env))
        results = {name: [] for name, _, _ in cases}
        first = {name: [] for name, _, _ in cases}  # (wall from the fork, CPU, faults) there
        stderr_path = os.path.join(scratch, "stderr.txt")
        for round_ in range(args.warmup + args.runs):
            for name, argv, case_env in cases:
                wall, cpu, faults, start, status = spawn(argv, case_env, stderr_path)
                if status != 0:
                    with open(stderr_path) as f:
                        sys.exit(f"{' '.join(argv)}: exit status {status}\n{f.read()}")
                if round_ < args.warmup:
                    continue
                results[name].append((wall, cpu, faults))
                if case_env is traced:
                    with open(stderr_path) as f:
                        m = TRACE.search(f.read())
                    if not m:  # a build before CHORD_TRACE_STARTUP: the whole process only
                        continue
                    first[name].append(((int(m.group(1)) - start) * 1e-9,
                                        float(m.group(2)) * 1e-3, int(m.group(3))))

        print(f"chord start-up: medians of {args.runs} processes each, round-robin, after "
              f"{args.warmup} warm-up rounds; " +
              "; ".join(f"{executable}{label}" for label, executable in builds))
        print()
        print("| process | wall ms | least wall ms | CPU ms | minor faults |")
        print("| --- | --- | --- | --- | --- |")

        def row(name, samples):
            print(f"| {name} | {median([s[0] for s in samples]) * 1e3:.2f} | "
                  f"{min(s[0] for s in samples) * 1e3:.2f} | "
                  f"{median([s[1] for s in samples]) * 1e3:.2f} | "
                  f"{median([s[2] for s in samples]):.0f} |")

        for name, _, case_env in cases:
            row(name, results[name])
            if first[name]:
                row("&nbsp;&nbsp;to its first iteration, from the fork", first[name])
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


if __name__ == "__main__":
    main()
