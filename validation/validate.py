"""The cross-method validation suite behind `graindamp validate`.

Runs the cases in validation/cases/ (one JSON file each: a scene, the backends and
resolutions to run it on, what it is compared with, and the tolerances), and writes into
the output folder:
  report.md        the tables and the plots, case by case, after a table of every figure;
  *.png            the plots;
  validation.json  every figure under its case: {"value", "tolerance", "holds"} (and the
                   unit and what the tolerance bounds).
With --doc DIR it writes the report as a document too: DIR/validation.md, its plots in
DIR/validation/ (doc/validation.md is written so, by `graindamp validate --full --doc doc`
in the source folder).
A progress line on stderr says which case runs and how long is left. The exit status is
0 when every tolerance holds, 1 when one does not (each failing figure is printed with
its margin), 2 for bad input.

The figures are graindamp's own: mode frequencies from `graindamp modes` (and the modal
backend's kept modes from its summary.json), accelerance differences from
`graindamp compare` (src/io/spectral_metrics.h: one definition of dB RMS and of the peaks),
energy balances from each run's summary.json. The independent reference is the
Rayleigh-Ritz solver of validation/ritz (it shares no code with the backends).

The suite is the package validation/validate_suite/ (its __init__.py lists the modules;
one module per case kind in validate_suite/cases/); this file reads the command line.

usage (through the graindamp executable, which passes --graindamp and --ritz):
  graindamp validate [--quick | --full] [--only CASE...] [--output DIR] [--cases DIR]
                     [--jobs N] [--threads N] [--doc DIR]
--threads: the threads of each run (default: the cores over the jobs, at least 1).
"""
import argparse
import os
import subprocess
import sys
import time

from validate_suite.common import VALIDATION_FOLDER
from validate_suite.figures import InputProblem
from validate_suite.report import print_verdict, write_doc, write_report
from validate_suite.runner import Runner
from validate_suite.suite import load_cases, run_cases


def parse_arguments():
    p = argparse.ArgumentParser(prog="graindamp validate", description=__doc__.split("\n")[0])
    p.add_argument("--graindamp", required=True)
    p.add_argument("--ritz", required=True)
    speed = p.add_mutually_exclusive_group()
    speed.add_argument("--quick", action="store_true", help="the default: within 5 minutes")
    speed.add_argument("--full", action="store_true", help="every case, the long ones too (about 2 hours on 2 cores)")
    speed.add_argument("--extremes", action="store_true",
                       help="the extremes matrix at full size (validation/extremes/)")
    p.add_argument("--only", nargs="+", default=[], metavar="CASE")
    p.add_argument("--output", default="results/validation")
    p.add_argument("--cases", default=os.path.join(VALIDATION_FOLDER, "cases"))
    p.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    p.add_argument("--threads", type=int, default=0,
                   help="threads of each run (default: the cores over the jobs, at least 1)")
    p.add_argument("--doc", metavar="DIR",
                   help="after the run, write the report as DIR/validation.md too, its plots "
                        "copied into DIR/validation/ (doc/validation.md is written by "
                        "`graindamp validate --full --doc doc` in the source folder)")
    a = p.parse_args()
    if a.extremes and a.doc:
        p.error("--doc is not accepted with --extremes: the document is the suite's report")
    if a.jobs < 1 or a.threads < 0:
        p.error("--jobs takes a whole number from 1 on, --threads from 1 on")
    a.threads = a.threads or max(1, (os.cpu_count() or 1) // a.jobs)
    return a


def run_extremes(a):
    """--extremes: the extremes matrix at full size, into OUTPUT/extremes."""
    return subprocess.call([sys.executable, os.path.join(VALIDATION_FOLDER, "extremes", "extremes.py"),
                            "--graindamp", a.graindamp, "--size", "full", "--jobs", str(a.jobs),
                            "--threads", str(a.threads),
                            "--output", os.path.join(a.output, "extremes")]
                           + (["--only"] + a.only if a.only else []))


def main():
    a = parse_arguments()
    if a.extremes:
        return run_extremes(a)
    mode = "full" if a.full else "quick"
    try:
        cases = load_cases(a.cases, a.only)
        os.makedirs(a.output, exist_ok=True)
    except (InputProblem, OSError) as e:
        print(f"graindamp: error: {e}", file=sys.stderr)
        return 2
    runner = Runner(a.graindamp, a.ritz, a.output, a.jobs, a.threads)
    try:
        results, skipped = run_cases(runner, cases, mode)
    except InputProblem as e:
        print(f"\ngraindamp: error: {e}", file=sys.stderr)
        return 2
    wall = time.monotonic() - runner.started
    holds = write_report(a.output, mode, results, wall, skipped)
    print_verdict(a.output, mode, results, wall)
    if a.doc:
        try:
            document = write_doc(a.doc, a.output, mode, results, wall, skipped, a.only)
        except OSError as e:
            print(f"graindamp: error: --doc = '{a.doc}' is not accepted: {e}", file=sys.stderr)
            return 2
        print(f"graindamp: validation: the document in {document}", file=sys.stderr)
    return 0 if holds else 1


if __name__ == "__main__":
    sys.exit(main())
