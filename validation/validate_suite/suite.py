"""Reading the case files and running the cases of a mode one after another."""
import json
import os
import shutil
import sys
import time

from .cases import KINDS
from .common import read_json
from .figures import CaseResult, Figure, InputProblem

MODES = ["quick", "full"]  # a case runs in the modes its file lists, in both without a list


def runs_in(spec, mode):
    return mode in spec.get("modes", MODES)


def other_mode(mode):
    return "full" if mode == "quick" else "quick"


def estimate(spec, mode):
    """A case's expected wall time (s) on 2 cores, from its file."""
    if not runs_in(spec, mode):
        return 0
    return spec.get("estimate_s", {}).get(mode, 30)


def load_cases(folder, only):
    """The cases (name, spec) of the folder's case files, or of those named in only."""
    if not os.path.isdir(folder):
        raise InputProblem(f"--cases = '{folder}' is not accepted: expected a folder of case files")
    names = sorted(f[:-5] for f in os.listdir(folder) if f.endswith(".json"))
    for o in only:
        if o not in names:
            raise InputProblem(f"--only = '{o}' is not accepted: expected one of {', '.join(names)}")
    cases = []
    for n in (only or names):
        try:
            spec = read_json(os.path.join(folder, n + ".json"))
        except json.JSONDecodeError as e:
            raise InputProblem(f"case file {n}.json is not accepted: expected JSON ({e})")
        spec["_folder"] = os.path.abspath(folder)  # the scene's path is relative to it
        if spec.get("kind") not in KINDS:
            raise InputProblem(f"case {n}: kind = '{spec.get('kind')}' is not accepted: "
                               f"expected one of {', '.join(KINDS)}")
        cases.append((n, spec))
    return cases


def coupling_defects(spec, folder, result):
    """Every coupled run of a case: its coupling defect as a fraction of the energy that moved
    (summary.json's coupling_defect_fraction; a run above its limit, 1 %, ends 'coupling
    unstable'), the worst a figure of the case and all in a table."""
    rows = []
    for root, _, files in sorted(os.walk(folder)):
        if "summary.json" not in files:
            continue
        energy = read_json(os.path.join(root, "summary.json")).get("energy", {})
        if "coupling_defect_fraction" in energy:
            rows.append([os.path.relpath(root, folder), energy["coupling_defect_fraction"],
                         energy["coupling_defect_J"], energy["input_J"]])
    if not rows:
        return
    tolerance = spec.get("coupling_defect_fraction_tolerance", 0.01)
    result.add("worst_coupling_defect_fraction",
               Figure(max(r[1] for r in rows), tolerance, "", "max",
                      "the largest |coupling defect| / (input + largest stored change) of the case's runs"))
    result.table("Every run's coupling defect (fraction of the energy that moved)",
                 ["run", "defect fraction", "defect J", "input J"],
                 [[r[0], f"{r[1]:.2e}", f"{r[2]:.3e}", f"{r[3]:.3e}"] for r in rows])


def run_case(runner, name, spec, mode):
    """One case into the output's runs/NAME (emptied first): its result, with a figure 'ran'
    that does not hold when the case failed. InputProblem passes through."""
    result = CaseResult(name, spec)
    folder = os.path.join(runner.output, "runs", name)
    shutil.rmtree(folder, ignore_errors=True)
    start = time.monotonic()
    runner.say(f"{name}: starting")
    try:
        KINDS[spec["kind"]](runner, name, spec, mode, folder, result)
    except InputProblem:
        raise
    except (RuntimeError, KeyError, ValueError, OSError) as e:
        result.add("ran", Figure(float("nan"), 0, "", "max", f"the case did not run: {e}"))
    coupling_defects(spec, folder, result)
    result.wall_s = time.monotonic() - start
    return result


def run_cases(runner, cases, mode):
    """The cases that run in mode, one after another: their results, and the names of the
    cases left to the other mode (named on stderr and in the report)."""
    runner.case_count = len(cases)
    total = sum(estimate(s, mode) for _, s in cases)
    runner.predicted_total_s = total
    skipped = [name for name, spec in cases if not runs_in(spec, mode)]
    if skipped:
        print(f"graindamp: validation ({mode}): {len(cases) - len(skipped)} cases; left to "
              f"--{other_mode(mode)}: {', '.join(skipped)}", file=sys.stderr)
    results = []
    for i, (name, spec) in enumerate(cases):
        runner.case_index = i + 1
        if not runs_in(spec, mode):
            continue
        results.append(run_case(runner, name, spec, mode))
        # The predicted total scales the estimates by how fast the cases have run so far.
        done = sum(estimate(s, mode) for _, s in cases[:i + 1])
        runner.predicted_total_s = (time.monotonic() - runner.started) * total / done
    return results, skipped
