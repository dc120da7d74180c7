#!/usr/bin/env python3
"""Paired whole-process timing of two builds of one command: the ratio new / baseline in one run.

Runs the command with the new binary and with the baseline binary in turn (new, baseline, new, ...), so a
drift of the shared machine's speed hits both alike, and takes the ratio pair by pair: CPU seconds (user +
system of the finished child, as the kernel accounts them) and wall seconds. Prints the median ratio with
the smallest and largest pair. Standard library only.

    benches/paired.py --new target/release/grasp-bandit --baseline ../baseline/target/release/grasp-bandit \\
        --rounds 5 -- table1 --seed 1

Every argument after `--` goes to both binaries. Each command's output is discarded; a non-zero exit
stops the run.
"""

import argparse
import os
import resource
import statistics
import subprocess
import sys
import time


def run_once(argv):
    """CPU and wall seconds of one whole process."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.monotonic()
    done = subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False)
    wall = time.monotonic() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if done.returncode != 0:
        sys.exit(f"{' '.join(argv)} exited with {done.returncode}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return cpu, wall


def spread(values):
    return f"{statistics.median(values):.3f} [{min(values):.3f}, {max(values):.3f}]"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--new", required=True, help="the binary under test")
    parser.add_argument("--baseline", required=True, help="the binary it is compared with")
    parser.add_argument("--rounds", type=int, default=5, help="pairs counted (after the warm-up pairs)")
    parser.add_argument("--warmup", type=int, default=1, help="pairs run first and not counted")
    parser.add_argument("--label", default="", help="a name for the printed row")
    parser.add_argument("args", nargs=argparse.REMAINDER, help="-- then the command's arguments")
    a = parser.parse_args()
    args = a.args[1:] if a.args[:1] == ["--"] else a.args
    if a.rounds < 1:
        parser.error("--rounds must be at least 1")
    for binary in (a.new, a.baseline):
        if not os.access(binary, os.X_OK):
            parser.error(f"{binary} is not an executable")
    for _ in range(a.warmup):
        run_once([a.new, *args])
        run_once([a.baseline, *args])
    pairs = []
    for _ in range(a.rounds):
        new = run_once([a.new, *args])
        base = run_once([a.baseline, *args])
        pairs.append((new, base))
    cpu_ratio = [n[0] / b[0] for n, b in pairs]
    wall_ratio = [n[1] / b[1] for n, b in pairs]
    label = a.label or " ".join(args)
    print(f"{label}: {a.rounds} pairs, median [min, max]")
    print(f"  cpu s   new {spread([n[0] for n, _ in pairs])}  baseline {spread([b[0] for _, b in pairs])}")
    print(f"  wall s  new {spread([n[1] for n, _ in pairs])}  baseline {spread([b[1] for _, b in pairs])}")
    print(f"  ratio new/baseline: cpu {spread(cpu_ratio)}, wall {spread(wall_ratio)}")


if __name__ == "__main__":
    main()
