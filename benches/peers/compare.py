#!/usr/bin/env python3
"""Times grasp-bandit's pick trials against the MuJoCo yardstick (mujoco_trial.py), as whole processes.

Each round runs, one after the other, our `pick` with --trials N and with --trials 0 (start-up alone), then
the yardstick with --trials N and 0. A run's CPU time (user + system) is the kernel's accounting of the
finished process (wait4), its wall time the clock around it. Per round:

    ms per simulated s = (CPU of N trials - CPU of 0 trials) / simulated seconds of the N trials

and the ratio ours / MuJoCo's within the round, so that a change in the machine's speed during the runs
moves both sides of a pair alike. It prints the medians (and min-max) over the rounds after a warm-up
round. The simulated seconds of our trials come from `examples/trial_cost.rs` run on the same trials (a pick
record's `simulated_s`), the yardstick's from its own output; both count from the gripper's arrival over
the object (the object's settle before it is in neither). It prints how each side's trials ended and warns
when the two sides' simulated seconds per trial differ by more than 5 %: then they do not do the same work
(e.g. a build of ours from before the early exit against the yardstick's early exit: --mujoco-run-to-end).

Cases: by default the whiteout at arm 882 on both sides (a success; --mujoco-object box: against the
yardstick's box, which under MuJoCo's default solver loses 2 of 30, one in the lift and one in the shake,
since the pads' friction is drawn per pick); --case failed is the triangle block at arm 880 on both sides, closing across its 45-degree roof
faces, which pinch it out of the pads in the lift (a failure, ended by the early exit).

Usage (from the repository root, after
`cargo build --release --features cli --bin grasp-bandit --example trial_cost` and the venv of
benches/peers/README.md):

    benches/peers/.venv/bin/python benches/peers/compare.py [--rounds 7] [--trials 30] [--case failed]
        [--object whiteout] [--arm 882] [--seed 1] [--mujoco-object box] [--solver default]
        [--mujoco-run-to-end] [--json]
"""

import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent


def target_dir():
    """Cargo's target folder: CARGO_TARGET_DIR if set, else target/ (relative to the repository)."""
    return Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target")).resolve()


def timed(cmd):
    """Runs `cmd` with its output captured; returns (CPU seconds, wall seconds, stdout)."""
    t0 = time.perf_counter()
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, cwd=ROOT)
    # wait4 gives the finished child's own rusage; read the pipes first so a full pipe cannot block it.
    out, err = p.stdout.read(), p.stderr.read()
    _, status, usage = os.wait4(p.pid, 0)
    wall = time.perf_counter() - t0
    p.returncode = os.waitstatus_to_exitcode(status)
    if p.returncode != 0:
        sys.exit(f"{' '.join(map(str, cmd))} failed ({p.returncode}): {err.decode(errors='replace')}")
    return usage.ru_utime + usage.ru_stime, wall, out.decode()


def spread(values):
    return statistics.median(values), min(values), max(values)


# The yardstick's objects (mujoco_trial.py OBJECTS), and the cases whose defaults --case sets.
MUJOCO_OBJECTS = ["box", "triangle-block", "whiteout"]
CASES = {
    "success": {"object": "whiteout", "arm": 882, "mujoco_object": "whiteout"},
    "failed": {"object": "triangle-block", "arm": 880, "mujoco_object": "triangle-block"},
}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--rounds", type=int, default=7, help="counted rounds (after one warm-up round)")
    ap.add_argument("--trials", type=int, default=30)
    ap.add_argument("--case", default="success", choices=sorted(CASES),
                    help="the defaults of --object, --arm and --mujoco-object: success (the whiteout 882 on both "
                         "sides), failed (the triangle block 880 on both sides)")
    ap.add_argument("--object", help="our object id (default: the case's)")
    ap.add_argument("--arm", type=int, help="the arm (default: the case's)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--mujoco-object", choices=MUJOCO_OBJECTS, help="the yardstick's object (default: the case's)")
    ap.add_argument("--solver", default="default", choices=["default", "grasp"])
    ap.add_argument("--mujoco-run-to-end", action="store_true",
                    help="the yardstick without the early exit (against a build of ours from before it)")
    ap.add_argument("--json", action="store_true", help="print the figures as one JSON object")
    args = ap.parse_args()
    for key, value in CASES[args.case].items():
        if getattr(args, key) is None:
            setattr(args, key, value)

    release = target_dir() / "release"
    cli, trial_cost = release / "grasp-bandit", release / "examples" / "trial_cost"
    for binary in (cli, trial_cost):
        if not binary.exists():
            sys.exit(f"{binary} not found: cargo build --release --features cli --bin grasp-bandit --example trial_cost")

    def ours(n):
        return [cli, "pick", "--object", args.object, "--arm", str(args.arm), "--seed", str(args.seed), "--trials", str(n)]

    # An object of the catalog grips in MuJoCo at the height our scan gives the cell (the 1 cm model, as our
    # trial does); the box, which has no scan of its own, at 4 cm below its true top.
    height = []
    if args.mujoco_object != "box":
        scan = json.loads(timed([cli, "scan", "--object", args.mujoco_object, "--seed", str(args.seed), "--json"])[2])
        cell, _ = divmod(args.arm, 4)
        height = ["--model-height-m", repr(scan["depth"][cell // 21][cell % 21])]

    def mujoco(n):
        return [sys.executable, HERE / "mujoco_trial.py", "--trials", str(n), "--object", args.mujoco_object,
                "--solver", args.solver, "--arm", str(args.arm), "--seed", str(args.seed), *height,
                *(["--run-to-end"] if args.mujoco_run_to_end else [])]

    # What each side simulates (and whether it holds the object), from the same trials.
    line = timed([trial_cost, args.object, str(args.arm), str(args.seed), str(args.trials)])[2]
    m = re.search(r"(\d+) successes, ([0-9.]+) simulated s per trial", line)
    if not m:
        sys.exit(f"unexpected trial_cost output: {line}")
    our_successes, our_sim_s = int(m.group(1)), float(m.group(2)) * args.trials
    failed = re.search(r"failures: (.*)", line)
    our_failures = dict((k, int(n)) for k, n in (e.rsplit(": ", 1) for e in failed.group(1).split(", "))) if failed else {}
    theirs = json.loads(timed(mujoco(args.trials))[2])
    their_sim_s = theirs["simulated_s"]
    same_work = our_sim_s / their_sim_s if their_sim_s else float("nan")
    warning = None
    if not 0.95 <= same_work <= 1.05:
        warning = (f"warning: ours simulates {our_sim_s / args.trials:.3f} s a trial, the yardstick "
                   f"{their_sim_s / args.trials:.3f} s: not the same work (x{same_work:.2f})")

    rows = {"ours": [], "ours0": [], "mujoco": [], "mujoco0": []}
    for round_ in range(args.rounds + 1):
        sample = {
            "ours": timed(ours(args.trials)),
            "ours0": timed(ours(0)),
            "mujoco": timed(mujoco(args.trials)),
            "mujoco0": timed(mujoco(0)),
        }
        if round_ == 0:
            continue  # warm-up: caches, page cache, CPU frequency
        for k, v in sample.items():
            rows[k].append(v[:2])

    cpu = {k: [c for c, _ in v] for k, v in rows.items()}
    wall = {k: [w for _, w in v] for k, v in rows.items()}
    ours_ms = [1e3 * (a - b) / our_sim_s for a, b in zip(cpu["ours"], cpu["ours0"])]
    theirs_ms = [1e3 * (a - b) / their_sim_s for a, b in zip(cpu["mujoco"], cpu["mujoco0"])]
    ratio = [a / b for a, b in zip(ours_ms, theirs_ms)]
    load = os.getloadavg()
    report = {
        "rounds": args.rounds,
        "trials": args.trials,
        "load_average": [round(x, 2) for x in load],
        "ours": {
            "command": " ".join(map(str, ours(args.trials)[1:])),
            "successes": our_successes,
            "failures": our_failures,
            "simulated_s_per_trial": our_sim_s / args.trials,
            "cpu_s": spread(cpu["ours"]),
            "wall_s": spread(wall["ours"]),
            "startup_cpu_s": spread(cpu["ours0"]),
            "ms_per_simulated_s": spread(ours_ms),
        },
        "mujoco": {
            "command": " ".join(map(str, mujoco(args.trials)[1:])).replace(str(HERE) + "/", ""),
            "engine": theirs["engine"],
            "successes": theirs["successes"],
            "held_through_shake": theirs["held_through_shake"],
            "failures": theirs["failures"],
            "run_to_end": theirs["run_to_end"],
            "simulated_s_per_trial": their_sim_s / args.trials,
            "cpu_s": spread(cpu["mujoco"]),
            "wall_s": spread(wall["mujoco"]),
            "startup_cpu_s": spread(cpu["mujoco0"]),
            "ms_per_simulated_s": spread(theirs_ms),
        },
        "simulated_s_ours_to_mujoco": same_work,
        "ratio_ours_to_mujoco": spread(ratio),
    }
    if args.json:
        print(json.dumps(report, indent=1))
        if warning:
            print(warning, file=sys.stderr)
        return
    print(f"{args.rounds} rounds after a warm-up, {args.trials} trials a run, load average {load[0]:.2f} "
          f"{load[1]:.2f} {load[2]:.2f}; median [min, max] over the rounds")
    print(f"{'':10} {'successes':>9} {'sim s/trial':>11} {'CPU s':>22} {'start-up CPU s':>22} {'ms per sim s':>22}")
    for name in ("ours", "mujoco"):
        r = report[name]
        f = lambda t, p: f"{t[0]:.{p}f} [{t[1]:.{p}f}, {t[2]:.{p}f}]"
        print(f"{name:10} {r['successes']:>9} {r['simulated_s_per_trial']:>11.3f} {f(r['cpu_s'], 3):>22} "
              f"{f(r['startup_cpu_s'], 3):>22} {f(r['ms_per_simulated_s'], 2):>22}")
    q = report["ratio_ours_to_mujoco"]
    print(f"ours / MuJoCo per simulated second, pair by pair: {q[0]:.2f} [{q[1]:.2f}, {q[2]:.2f}]")
    ends = lambda failures: ", ".join(f"{k}: {n}" for k, n in failures.items()) or "none"
    print(f"failures: ours {ends(our_failures)}; mujoco {ends(theirs['failures'])} "
          f"(held through the shake: {theirs['held_through_shake']}); simulated s ours / mujoco x{same_work:.3f}")
    print(f"  ours:   {report['ours']['command']}")
    print(f"  mujoco: {report['mujoco']['command']} ({theirs['engine']})")
    if warning:
        sys.stdout.flush()
        print(warning, file=sys.stderr)


if __name__ == "__main__":
    main()
