#!/usr/bin/env python3
"""Times grasp-bandit's pick trials against the MuJoCo yardstick (mujoco_trial.py), as whole processes.

Each round runs, one after the other, our `pick` with --trials N and with --trials 0 (start-up alone), then
the yardstick with --trials N and 0. A run's CPU time (user + system) is the kernel's accounting of the
finished process (wait4), its wall time the clock around it. Per round:

    ms per simulated s = (CPU of N trials - CPU of 0 trials) / simulated seconds of the N trials

and the ratio ours / MuJoCo's within the round, so that a change in the machine's speed during the runs
moves both sides of a pair alike; also the ratio per trial (the N trials' CPU seconds, start-up subtracted,
ours over the yardstick's). It prints the medians (and min-max) over the rounds after a warm-up round. The
simulated seconds of our trials come from `examples/trial_cost.rs` run on the same trials (a pick record's
`simulated_s`), the yardstick's from its own output; both count from the gripper's arrival over the object
(the object's settle before it is in neither). It prints how each side's trials ended and warns when the
two sides' simulated seconds per trial differ by more than 5 %: then they do not do the same work (e.g. a
build of ours from before the early exit against the yardstick's early exit: --mujoco-run-to-end).

Cases (--case, one or more, each measured in its own rounds): whiteout, the whiteout at arm 882 (a
success); garlic-press, the garlic press at arm 882 (a success, gripped by its closed handles); and
triangle-block, the triangle block at arm 880, closing across its 45-degree roof faces, which pinch it out
of the pads in the lift (a failure, ended by the early exit). Each is the same object on both sides
(--mujoco-object box: against the yardstick's box instead). The yardstick runs its grasp solver by default
(elliptic cones and the pads' twist friction, the friction model of ours: mujoco_trial.py SOLVERS).

Usage (from the repository root, after
`cargo build --release --features cli --bin grasp-bandit --example trial_cost` and the venv of
benches/peers/README.md):

    benches/peers/.venv/bin/python benches/peers/compare.py [--rounds 7] [--trials N]
        [--case whiteout garlic-press triangle-block] [--object whiteout] [--arm 882] [--seed 1]
        [--mujoco-object box] [--solver grasp] [--mujoco-run-to-end] [--json]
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


# The yardstick's objects (mujoco_trial.py OBJECTS), and the cases: our object and arm, and the yardstick's
# object, and how many trials a run (unless --trials). Each case is the same object on both sides.
MUJOCO_OBJECTS = ["box", "garlic-press", "triangle-block", "whiteout"]
CASES = {
    "whiteout": {"object": "whiteout", "arm": 882, "mujoco_object": "whiteout", "trials": 100},
    "garlic-press": {"object": "garlic-press", "arm": 882, "mujoco_object": "garlic-press", "trials": 100},
    # A failure ends after about a second: more trials, so that the trials' CPU time stands well above the
    # scatter of the yardstick's start-up (0.3-0.5 s of Python, numpy and MuJoCo's import under load).
    "triangle-block": {"object": "triangle-block", "arm": 880, "mujoco_object": "triangle-block", "trials": 300},
}


def parse_failures(line):
    """trial_cost's "failures: stage/reason: n, ..." line as a dict."""
    failed = re.search(r"failures: (.*)", line)
    if not failed:
        return {}
    return dict((k, int(n)) for k, n in (e.rsplit(": ", 1) for e in failed.group(1).split(", ")))


def measure(case, args, cli, trial_cost):
    """The paired rounds of one case; returns its report and a warning (or None)."""

    def ours(n):
        return [cli, "pick", "--object", case["object"], "--arm", str(case["arm"]), "--seed", str(args.seed),
                "--trials", str(n)]

    # What each side simulates (and whether it holds the object), from the same trials, and the model height
    # our trials grip from (the scan a session with the seed makes: `pick`'s).
    line = timed([trial_cost, case["object"], str(case["arm"]), str(args.seed), str(case["trials"])])[2]
    m = re.search(r"(\d+) successes, ([0-9.]+) simulated s per trial", line)
    model = re.search(r"model height at the cell: (\S+) m", line)
    if not m or not model:
        sys.exit(f"unexpected trial_cost output: {line}")
    # An object of the catalog grips in MuJoCo at that height, as ours does; the box, which is not in the
    # catalog, at 4 cm below its true top.
    height = [] if case["mujoco_object"] == "box" else ["--model-height-m", model.group(1)]

    def mujoco(n):
        return [sys.executable, HERE / "mujoco_trial.py", "--trials", str(n), "--object", case["mujoco_object"],
                "--solver", args.solver, "--arm", str(case["arm"]), "--seed", str(args.seed), *height,
                *(["--run-to-end"] if args.mujoco_run_to_end else [])]

    our_successes, our_sim_s = int(m.group(1)), float(m.group(2)) * case["trials"]
    our_failures = parse_failures(line)
    theirs = json.loads(timed(mujoco(case["trials"]))[2])
    their_sim_s = theirs["simulated_s"]
    same_work = our_sim_s / their_sim_s if their_sim_s else float("nan")
    warning = None
    if not 0.95 <= same_work <= 1.05:
        warning = (f"warning: {case['object']}: ours simulates {our_sim_s / case['trials']:.3f} s a trial, the "
                   f"yardstick {their_sim_s / case['trials']:.3f} s: not the same work (x{same_work:.2f})")

    # The rounds alternate the two sides' whole processes: ours, ours' start-up, the yardstick, its start-up.
    rows = {"ours": [], "ours0": [], "mujoco": [], "mujoco0": []}
    for round_ in range(args.rounds + 1):
        sample = {
            "ours": timed(ours(case["trials"])),
            "ours0": timed(ours(0)),
            "mujoco": timed(mujoco(case["trials"])),
            "mujoco0": timed(mujoco(0)),
        }
        if round_ == 0:
            continue  # warm-up: caches, page cache, CPU frequency
        for k, v in sample.items():
            rows[k].append(v[:2])

    cpu = {k: [c for c, _ in v] for k, v in rows.items()}
    wall = {k: [w for _, w in v] for k, v in rows.items()}
    ours_trials_s = [a - b for a, b in zip(cpu["ours"], cpu["ours0"])]
    theirs_trials_s = [a - b for a, b in zip(cpu["mujoco"], cpu["mujoco0"])]
    ours_ms = [1e3 * t / our_sim_s for t in ours_trials_s]
    theirs_ms = [1e3 * t / their_sim_s for t in theirs_trials_s]
    ratio = [a / b for a, b in zip(ours_ms, theirs_ms)]
    ratio_per_trial = [a / b for a, b in zip(ours_trials_s, theirs_trials_s)]
    report = {
        "case": case,
        "ours": {
            "command": " ".join(map(str, ours(case["trials"])[1:])),
            "successes": our_successes,
            "failures": our_failures,
            "simulated_s_per_trial": our_sim_s / case["trials"],
            "cpu_s": spread(cpu["ours"]),
            "wall_s": spread(wall["ours"]),
            "startup_cpu_s": spread(cpu["ours0"]),
            "ms_per_trial": spread([1e3 * t / case["trials"] for t in ours_trials_s]),
            "ms_per_simulated_s": spread(ours_ms),
        },
        "mujoco": {
            "command": " ".join(map(str, mujoco(case["trials"])[1:])).replace(str(HERE) + "/", ""),
            "engine": theirs["engine"],
            "successes": theirs["successes"],
            "held_through_shake": theirs["held_through_shake"],
            "failures": theirs["failures"],
            "run_to_end": theirs["run_to_end"],
            "simulated_s_per_trial": their_sim_s / case["trials"],
            "cpu_s": spread(cpu["mujoco"]),
            "wall_s": spread(wall["mujoco"]),
            "startup_cpu_s": spread(cpu["mujoco0"]),
            "ms_per_trial": spread([1e3 * t / case["trials"] for t in theirs_trials_s]),
            "ms_per_simulated_s": spread(theirs_ms),
        },
        "simulated_s_ours_to_mujoco": same_work,
        "ratio_ours_to_mujoco": spread(ratio),
        "ratio_per_trial_ours_to_mujoco": spread(ratio_per_trial),
    }
    return report, warning


def print_report(report, warning):
    f = lambda t, p: f"{t[0]:.{p}f} [{t[1]:.{p}f}, {t[2]:.{p}f}]"
    case = report["case"]
    print(f"{case['object']} at arm {case['arm']} against the yardstick's {case['mujoco_object']}, "
          f"{case['trials']} trials a run:")
    print(f"{'':10} {'successes':>9} {'sim s/trial':>11} {'CPU s':>22} {'start-up CPU s':>22} "
          f"{'ms per trial':>22} {'ms per sim s':>22}")
    for name in ("ours", "mujoco"):
        r = report[name]
        print(f"{name:10} {r['successes']:>9} {r['simulated_s_per_trial']:>11.3f} {f(r['cpu_s'], 3):>22} "
              f"{f(r['startup_cpu_s'], 3):>22} {f(r['ms_per_trial'], 2):>22} {f(r['ms_per_simulated_s'], 2):>22}")
    q, t = report["ratio_ours_to_mujoco"], report["ratio_per_trial_ours_to_mujoco"]
    print(f"ours / MuJoCo, pair by pair: per simulated second {q[0]:.2f} [{q[1]:.2f}, {q[2]:.2f}], "
          f"per trial {t[0]:.2f} [{t[1]:.2f}, {t[2]:.2f}]")
    ends = lambda failures: ", ".join(f"{k}: {n}" for k, n in failures.items()) or "none"
    theirs = report["mujoco"]
    print(f"failures: ours {ends(report['ours']['failures'])}; mujoco {ends(theirs['failures'])} "
          f"(held through the shake: {theirs['held_through_shake']}); simulated s ours / mujoco "
          f"x{report['simulated_s_ours_to_mujoco']:.3f}")
    print(f"  ours:   {report['ours']['command']}")
    print(f"  mujoco: {theirs['command']} ({theirs['engine']})")
    if warning:
        sys.stdout.flush()
        print(warning, file=sys.stderr)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--rounds", type=int, default=7, help="counted rounds (after one warm-up round)")
    ap.add_argument("--trials", type=int, help="trials a run (default: the case's, 100 or 300)")
    ap.add_argument("--case", nargs="+", default=["whiteout"], choices=sorted(CASES), metavar="CASE",
                    help=f"one or more of {', '.join(CASES)}: our object and arm, and the same object in the "
                         "yardstick (default: whiteout); measured one after the other")
    ap.add_argument("--object", help="our object id (default: the case's; one case only)")
    ap.add_argument("--arm", type=int, help="the arm (default: the case's; one case only)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--mujoco-object", choices=MUJOCO_OBJECTS,
                    help="the yardstick's object (default: the case's; one case only)")
    ap.add_argument("--solver", default="grasp", choices=["default", "grasp"],
                    help="the yardstick's solver (mujoco_trial.py; default: grasp, the friction of ours)")
    ap.add_argument("--mujoco-run-to-end", action="store_true",
                    help="the yardstick without the early exit (against a build of ours from before it)")
    ap.add_argument("--json", action="store_true", help="print the figures as one JSON object")
    args = ap.parse_args()
    overrides = {k: getattr(args, k) for k in ("object", "arm", "mujoco_object") if getattr(args, k) is not None}
    if overrides and len(args.case) > 1:
        ap.error("--object, --arm and --mujoco-object apply to one case only")
    if args.trials is not None:
        overrides["trials"] = args.trials
    cases = [{**CASES[name], **overrides} for name in args.case]

    release = target_dir() / "release"
    cli, trial_cost = release / "grasp-bandit", release / "examples" / "trial_cost"
    for binary in (cli, trial_cost):
        if not binary.exists():
            sys.exit(f"{binary} not found: cargo build --release --features cli --bin grasp-bandit --example trial_cost")

    results = [measure(case, args, cli, trial_cost) for case in cases]
    load = os.getloadavg()
    if args.json:
        print(json.dumps({"rounds": args.rounds, "load_average": [round(x, 2) for x in load],
                          "cases": [r for r, _ in results]}, indent=1))
        for _, warning in results:
            if warning:
                print(warning, file=sys.stderr)
        return
    print(f"{args.rounds} rounds after a warm-up, load average at the end {load[0]:.2f} "
          f"{load[1]:.2f} {load[2]:.2f}; median [min, max] over the rounds")
    for report, warning in results:
        print_report(report, warning)


if __name__ == "__main__":
    main()
