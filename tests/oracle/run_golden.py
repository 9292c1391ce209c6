#!/usr/bin/env python3
"""Runs `clearance solve` on every golden instance for the given solvers and prints a table.

usage: /usr/bin/python3 tests/oracle/run_golden.py CLEARANCE_BINARY [SOLVER ...] [--only NAME ...]

Per instance and solver: status, reported cost, gap to the reference optimum in %, recomputed
violation, and PASS/FAIL of check_solution.check (the same check the golden CTests run).
A developer tool; the CTests are registered in tests/CMakeLists.txt.
"""
import argparse
import glob
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import check_solution  # noqa: E402
import reference_ocp  # noqa: E402

GOLDEN = os.path.normpath(os.path.join(HERE, "..", "data", "golden"))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("clearance")
    ap.add_argument("solvers", nargs="*", default=["nlopt"])
    ap.add_argument("--only", nargs="*")
    args = ap.parse_args()
    names = sorted(os.path.basename(f)[:-len(".expected.json")]
                   for f in glob.glob(os.path.join(GOLDEN, "*.expected.json")))
    if args.only:
        names = [n for n in names if n in args.only]
    n_fail = 0
    print("%-40s %-8s %-14s %16s %16s %10s %9s  %s" % ("instance", "solver", "status", "cost", "reference",
                                                       "gap %", "viol", "check"))
    for name in names:
        prob_path = os.path.join(GOLDEN, name + ".json")
        with open(prob_path) as f:
            problem = json.load(f)
        with open(os.path.join(GOLDEN, name + ".expected.json")) as f:
            expected = json.load(f)
        for solver in args.solvers:
            r = subprocess.run([args.clearance, "solve", "--problem", prob_path, "--solver", solver],
                               capture_output=True, text=True)
            if r.returncode != 0:
                n_fail += 1
                print("%-40s %-8s exit %d: %s" % (name, solver, r.returncode, r.stderr.strip()[:200]))
                continue
            sol = json.loads(r.stdout)
            failures, _ = check_solution.check(problem, sol, expected, name)
            cost, viol = reference_ocp.evaluate(problem, sol["u"], sol.get("s"), sol["slack"])
            gap = 100.0 * (cost - expected["cost"]) / max(abs(expected["cost"]), 1e-12)
            n_fail += bool(failures)
            print("%-40s %-8s %-14s %16.10g %16.10g %+10.2e %9.1e  %s" % (
                name, solver, sol.get("status"), sol["cost"], expected["cost"], gap, viol,
                "PASS" if not failures else "FAIL"))
            for f in failures:
                print("    " + f)
    return 1 if n_fail else 0


if __name__ == "__main__":
    sys.exit(main())
