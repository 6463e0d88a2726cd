#!/usr/bin/python3
"""Writes kernel/startup-order.txt: the functions of the `chord` executable that its start-up
runs, for the linker to place together (issue 23; root CMakeLists.txt, CHORD_STARTUP_ORDER).

A start touches code all over the executable's 1.8 MB of text: Lee's frame's one-step run
faulted in 23 of its 29 64-KiB windows, each fault about 10 us on the virtual machine
measured (docs/performance.md, "Start-up, session 10"). Listed first, ld.lld lays those
functions out side by side (-ffunction-sections, --symbol-ordering-file). The list comes
from callgrind runs of a Release build (valgrind, mangled names), in this order:

1. `chord run` of Lee's frame cut to one load step, outputs off, with CHORD_TRACE_STARTUP=1
   (tools/bench/startup.py's run, which measures the time to the first iteration);
2. `chord check configs/lee_frame_5.yaml`;
3. `chord run configs/lee_frame_5.yaml` with its default outputs;
4. `chord --help` (its normal exit runs the destructors the runs above skip);

each adding the functions the earlier runs did not reach (sorted by name within each run); the C run-time's `_start` (which
callgrind calls "(below main)") and `frame_dummy` (run before the static constructors) come
first. A name the code no longer has is
skipped by the linker, so a stale list costs locality, never a build; run this again after
large changes of the start-up path:

    tools/bench/startup_order.py [--chord build/bin/chord] [--out kernel/startup-order.txt]
"""

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.dirname(__file__))
from startup import one_step_run_file  # noqa: E402  (the same one-step run file)

NAME = re.compile(r"^(c?ob|c?fn)=\((\d+)\)(?: (.*))?$")


def executed_functions(callgrind_out, executable):
    """The functions of `executable` in a callgrind output file, in the file's order."""
    objects, functions, names = {}, {}, []
    current = None
    with open(callgrind_out, encoding="utf-8", errors="replace") as f:
        for line in f:
            m = NAME.match(line.rstrip("\n"))
            if not m:
                continue
            what, key, text = m.groups()
            if what in ("ob", "cob"):
                if text:
                    objects[key] = text
                if what == "ob":
                    current = objects.get(key)
                continue
            if text:
                functions[key] = text
            if what == "fn" and current and os.path.realpath(current) == executable:
                name = functions.get(key, "")
                if name and not name.startswith("0x"):
                    names.append(name)
    return names


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--chord", default=os.path.join(ROOT, "build", "bin", "chord"))
    parser.add_argument("--out", default=os.path.join(ROOT, "kernel", "startup-order.txt"))
    args = parser.parse_args()
    chord = os.path.realpath(args.chord)
    if not shutil.which("valgrind"):
        sys.exit("startup_order.py: needs valgrind (callgrind)")
    scratch = tempfile.mkdtemp(prefix="chord-startup-order.")
    try:
        lee = os.path.join(ROOT, "configs", "lee_frame_5.yaml")
        runs = [
            ["run", one_step_run_file(scratch), "--quiet", "--out", os.path.join(scratch, "one")],
            ["check", lee],
            ["run", lee, "--quiet", "--out", os.path.join(scratch, "full")],
            ["--help"],
        ]
        order = ["_start", "frame_dummy"]
        seen = set(order)
        env = dict(os.environ)
        env.pop("CHORD_TRACE_STARTUP", None)
        for i, run in enumerate(runs):
            out = os.path.join(scratch, f"callgrind.{i}")
            subprocess.run(["valgrind", "--tool=callgrind", "--demangle=no",
                            f"--callgrind-out-file={out}", chord] + run,
                           check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                           env=dict(env, CHORD_TRACE_STARTUP="1") if i == 0 else env)
            # Sorted within each run's group (callgrind's order is no execution order, and
            # a sorted list changes only where the code does).
            new = sorted(set(executed_functions(out, chord)) - seen)
            seen.update(new)
            order += new
        with open(args.out, "w") as f:
            f.write("# The functions of the chord executable its start-up runs, in the order the\n"
                    "# linker lays them out (issue 23). Written by tools/bench/startup_order.py:\n"
                    "# Lee's frame's one-step run, then `chord check`, its whole run, `chord --help`.\n")
            f.write("\n".join(order) + "\n")
        print(f"{args.out}: {len(order)} functions")
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


if __name__ == "__main__":
    main()
