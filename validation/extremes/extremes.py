#!/usr/bin/env python3
"""The extremes matrix: the paper's scene with one parameter at an extreme, on every backend.

Each cell of cells.json sets one parameter (or a pair that belongs together) and runs
`graindamp run` on each backend it applies to. A cell passes when it ends in one of two ways:
  ran      exit status 0; every number in summary.json, timeseries.csv, accelerance.csv and
           particles.csv finite; energy.balance_error within the stated tolerance; no
           particle lost, and every particle of the last snapshot inside the container
           (the lid holds what the hammer throws); the warning the cell expects, if any;
  refused  exit status 2, a message "graindamp: error: P = 'v' is not accepted: expected
           ..." that names the cell's parameter and says what would work.
Anything else fails: a blow-up (3), another status, a crash, a time-out (a hang), or the
other outcome than the cell expects ('expect': run, refuse or either).

A step given as "LIMIT key factor" is that factor times time_step_limits.key of the same
scene, read from a run of 10 us first.

  extremes.py --graindamp BIN [--size small|full] [--only NAME...] [--backends fdtd ...]
              [--jobs N] [--output DIR] [--estimate]

--estimate runs `graindamp check` on every run instead (a step given as a LIMIT at the
scene's own step) and prints each run's estimate and the matrix's budget.

Writes DIR/extremes.json and DIR/report.md (the table of the README); exit status 1 if a
cell fails. Standard library only.
"""
import argparse
import concurrent.futures
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
DEFORMING = ["fdtd", "fem", "modal"]
# A run's peak resident memory may exceed the estimate before it (summary.json's
# estimate.memory_B, which decides the warning of a large run) by this factor and margin.
MEMORY_SLACK, MEMORY_MARGIN_B = 2.0, 64e6
REFUSAL = re.compile(r"graindamp: error: (.+?) = '(.*?)' is not accepted: expected (.+)", re.S)


def finite_json(value):
    if isinstance(value, float):
        return math.isfinite(value)
    if isinstance(value, dict):
        return all(finite_json(v) for v in value.values())
    if isinstance(value, list):
        return all(finite_json(v) for v in value)
    return True


def non_finite_in_csv(path):
    """The first non-finite field of a CSV file (None if all are finite or it is absent)."""
    if not os.path.exists(path):
        return None
    with open(path) as f:
        next(f, None)
        for number, line in enumerate(f, 2):
            for field in line.strip().split(","):
                try:
                    if not math.isfinite(float(field)):
                        return f"{os.path.basename(path)} line {number}: {field}"
                except ValueError:
                    pass
    return None


def last_snapshot_outside(path, summary):
    """Particles of the last snapshot outside the container's walls and lid."""
    scene = summary.get("scene", {})
    get = lambda key, default: float(scene.get(key, default))
    height = get("Container/Height", 0)
    if height <= 0 or not os.path.exists(path):
        return []
    lx, ly = get("Plate/Length x", 0.5), get("Plate/Length y", 0.5)
    sx, sy = get("Container/Size x", 0.1), get("Container/Size y", 0.1)
    top = 0.5 * get("Plate/Thickness", 0.01)
    rows = []
    with open(path) as f:
        header = next(f).strip().split(",")
        for line in f:
            rows.append(line.strip().split(","))
    if not rows:
        return []
    t = rows[-1][0]
    slack = 1e-3  # overlaps with the walls and the plate's deflection
    outside = []
    for r in (r for r in rows if r[0] == t):
        x, y, z = (float(r[header.index(k)]) for k in ("x_m", "y_m", "z_m"))
        if not (0.5 * (lx - sx) - slack <= x <= 0.5 * (lx + sx) + slack and
                0.5 * (ly - sy) - slack <= y <= 0.5 * (ly + sy) + slack and
                z <= top + height + slack):
            outside.append(r[1])
    return outside


def run_graindamp(binary, scene, settings, folder, timeout, threads):
    """(exit status or None after the time-out, stderr, wall s, peak resident bytes): the
    peak from the kernel's own count for the child (wait4's ru_maxrss)."""
    command = [binary, "run", scene, "--output", folder, "--threads", str(threads)]
    for key, value in settings.items():
        command += ["--set", f"{key}={value}"]
    start = time.time()
    with tempfile.TemporaryFile(mode="w+") as err:
        proc = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=err, text=True)
        code, peak = None, 0
        while True:
            pid, status, usage = os.wait4(proc.pid, os.WNOHANG)
            if pid:
                code, peak = os.waitstatus_to_exitcode(status), usage.ru_maxrss * 1024
                proc.returncode = code  # reaped here
                break
            if time.time() - start > timeout:
                proc.kill()
                os.wait4(proc.pid, 0)
                proc.returncode = -9
                break
            time.sleep(0.1)
        err.seek(0)
        stderr = err.read()
    if code is not None and code < 0:
        code = 128 - code  # killed by a signal, as a shell reports it
    return code, stderr, time.time() - start, peak


def resolve_limits(binary, scene, settings, folder, threads):
    """Replaces 'LIMIT key factor' values by the factor times that limit of the scene."""
    limits = {k: v for k, v in settings.items() if str(v).startswith("LIMIT ")}
    if not limits:
        return settings, None
    probe = {k: v for k, v in settings.items() if k not in limits}
    probe.update({"Simulation/End time": "1e-5", "Simulation/Settling time": "1e-5"})
    code, stderr, _, _ = run_graindamp(binary, scene, probe, folder + "-probe", 300, threads)
    if code != 0:
        return None, "the probe run for the limit failed: " + stderr.strip()[-300:]
    with open(os.path.join(folder + "-probe", "summary.json")) as f:
        step_limits = json.load(f)["time_step_limits"]
    resolved = dict(settings)
    for key, value in limits.items():
        _, name, factor = value.split()
        resolved[key] = repr(float(factor) * step_limits[name])
    return resolved, None


def judge_run(cell, backend, folder, tolerance, peak_B):
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    problems = []
    # The estimate before the run decides the warning of a large run: it must hold.
    estimate_B = summary["estimate"]["memory_B"]
    if peak_B > MEMORY_SLACK * estimate_B + MEMORY_MARGIN_B:
        problems.append(f"peak resident {peak_B / 1e6:.0f} MB, {peak_B / estimate_B:.1f} times "
                        f"the estimate of {estimate_B / 1e6:.0f} MB")
    if not finite_json(summary):
        problems.append("summary.json has a non-finite number")
    for name in ("timeseries.csv", "accelerance.csv", "particles.csv"):
        bad = non_finite_in_csv(os.path.join(folder, name))
        if bad:
            problems.append("non-finite value in " + bad)
    balance = summary["energy"]["balance_error"]
    if not balance <= tolerance:
        problems.append(f"balance_error {balance:.3g} above {tolerance:g}")
    if summary.get("particles_lost", 0):
        problems.append(f"{summary['particles_lost']} particles lost")
    outside = last_snapshot_outside(os.path.join(folder, "particles.csv"), summary)
    if outside:
        problems.append(f"{len(outside)} particles outside the container at the end")
    topics = [w["topic"] for w in summary.get("warnings", [])]
    if cell.get("warning") and cell["warning"] not in topics:
        problems.append(f"no '{cell['warning']}' warning")
    facts = {"balance_error": balance, "steps": summary["steps"] + summary["settle_steps"],
             "estimated_memory_MB": round(estimate_B / 1e6, 1),
             "time_step_s": summary["time_step_s"], "warnings": topics,
             "limited_by": summary["time_step_limits"]["limited_by"]}
    return problems, facts


def judge_refusal(cell, stderr):
    match = REFUSAL.search(stderr)
    if not match:
        return ["exit status 2 without a refusal naming a parameter"], {}
    parameter, value, accepted = match.group(1), match.group(2), match.group(3).strip()
    problems = []
    if cell.get("parameter") and cell["parameter"] != parameter:
        problems.append(f"refused {parameter}, not {cell['parameter']}")
    return problems, {"parameter": parameter, "value": value, "accepted": accepted.splitlines()[0]}


def run_cell(args, spec, cell, backend, size):
    settings = dict(spec["sizes"][size]["set"])
    settings["Backend/Type"] = backend
    settings.update(cell["set"])
    settings.update(cell.get(size + "_set", {}))
    label = re.sub(r"[^A-Za-z0-9.]+", "_", cell["name"]) + "-" + backend
    folder = os.path.join(args.output, "runs", label)
    scene = os.path.join(HERE, cell.get("scene", spec["scene"]))
    settings, error = resolve_limits(args.graindamp, scene, settings, folder, args.threads)
    outcome = {"cell": cell["name"], "backend": backend, "expect": cell["expect"]}
    if error:
        return dict(outcome, result="fail", problems=[error], wall_s=0)
    code, stderr, wall, peak = run_graindamp(args.graindamp, scene, settings, folder,
                                             time_out(args, spec, cell, backend, size),
                                             args.threads)
    outcome.update(wall_s=round(wall, 2), exit_status=code, set=cell["set"],
                   peak_resident_MB=round(peak / 1e6, 1))
    if code == 0:
        tolerance = cell.get("balance_tolerance", spec["balance_tolerance"])
        problems, facts = judge_run(cell, backend, folder, tolerance, peak)
        outcome.update(result="ran", **facts)
        if cell["expect"] == "refuse":
            problems.append("ran, but the cell should be refused")
    elif code == 2:
        problems, facts = judge_refusal(cell, stderr)
        outcome.update(result="refused", **facts)
        if cell["expect"] == "run":
            problems.append("refused, but the cell should run: " + stderr.strip()[-400:])
    else:
        what = "timed out" if code is None else (
            "blew up" if code == 3 else f"exit status {code}")
        problems = [what + ": " + stderr.strip()[-400:]]
        outcome.update(result="fail")
    outcome["problems"] = problems
    if problems:
        outcome["result"] = "fail"
    return outcome


def time_out(args, spec, cell, backend, size):
    """The hang detector's limit of one run: the size's timeout_s, or timeout_times_estimate
    times graindamp check's estimate of the run if that is longer (the 10 000 particles on
    modal took 6653 s at full size, 2.4 times their estimate, near the 2 h; on fem 5887 s,
    7.4 times, on a shared machine)."""
    sizes = spec["sizes"][size]
    if "timeout_times_estimate" not in sizes:
        return sizes["timeout_s"]
    seconds, _ = estimate_cell(args, spec, cell, backend, size)
    return max(sizes["timeout_s"], sizes["timeout_times_estimate"] * (seconds or 0))


def estimate_cell(args, spec, cell, backend, size):
    """graindamp check's estimate of one run: (seconds, what check said last) or (None, why)."""
    settings = dict(spec["sizes"][size]["set"])
    settings["Backend/Type"] = backend
    settings.update(cell["set"])
    settings.update(cell.get(size + "_set", {}))
    settings = {k: v for k, v in settings.items() if not str(v).startswith("LIMIT ")}
    command = [args.graindamp, "check", os.path.join(HERE, cell.get("scene", spec["scene"])),
               "--output", os.path.join(args.output, "estimate")]
    for key, value in settings.items():
        command += ["--set", f"{key}={value}"]
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=120)
    except subprocess.TimeoutExpired:
        return None, "check took more than 120 s (modal's eigen-solve?)"
    found = re.search(r"estimate:\s+about ([0-9.e+]+) s", done.stdout + done.stderr)
    if done.returncode == 2:
        return 0.0, "refused"
    return (float(found.group(1)), "") if found else (None, (done.stdout + done.stderr)[-200:])


def print_estimates(args, spec, work):
    """Each run's estimate, the longest first, and the budget on args.jobs jobs."""
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        found = list(pool.map(lambda w: estimate_cell(args, spec, w[0], w[1], args.size), work))
    rows = sorted(zip(work, found), key=lambda r: -(r[1][0] or 0))
    for (cell, backend), (seconds, note) in rows:
        shown = "?" if seconds is None else f"{seconds:.0f} s"
        print(f"{shown:>9s}  {cell['name']} [{backend}] {note}")
    total = sum(f[0] or 0 for f in found)
    print(f"{len(work)} runs, about {total:.0f} s of runs, {total / args.jobs / 60:.0f} min on "
          f"{args.jobs} jobs (settling included; graindamp check's estimates)")
    return 0


def cell_backends(cell, size):
    if size == "full" and "full_backends" in cell:
        return cell["full_backends"]
    if "backends" in cell:
        return cell["backends"]
    return DEFORMING + (["rigid"] if cell.get("particles") else [])


def matrix(outcomes):
    """One row per cell, one column per backend: 'ran' with the balance, 'refused', or FAIL."""
    backends = [b for b in DEFORMING + ["rigid"] if any(o["backend"] == b for o in outcomes)]
    cells = list(dict.fromkeys(o["cell"] for o in outcomes))
    lines = ["| cell | " + " | ".join(backends) + " |", "|---" * (len(backends) + 1) + "|"]
    for cell in cells:
        row = []
        for b in backends:
            o = next((o for o in outcomes if o["cell"] == cell and o["backend"] == b), None)
            if o is None:
                row.append("")
            elif o["result"] == "ran":
                row.append(f"runs ({o['balance_error']:.1g})")
            elif o["result"] == "refused":
                row.append("refused")
            else:
                row.append("**FAIL**")
        lines.append(f"| {cell} | " + " | ".join(row) + " |")
    return lines


def report(outcomes, size, wall, tolerance):
    lines = [f"# The extremes matrix ({size} size)", "",
             f"{sum(o['result'] != 'fail' for o in outcomes)} of {len(outcomes)} runs pass "
             f"in {wall:.0f} s; balance tolerance {tolerance:g} (the balance error in brackets).",
             ""] + matrix(outcomes) + ["", "## Each run", "",
             "| cell | backend | outcome | figure |", "|---|---|---|---|"]
    for o in outcomes:
        if o["result"] == "ran":
            figure = f"balance {o['balance_error']:.2g}, step {o['time_step_s']:.3g} s"
            if o["warnings"]:
                figure += "; warns: " + ", ".join(o["warnings"])
        elif o["result"] == "refused":
            figure = f"{o['parameter']}: {o['accepted'][:160]}"
        else:
            figure = "; ".join(o["problems"])[:300]
        if o["result"] != "fail" and o["problems"]:
            figure += " (" + "; ".join(o["problems"]) + ")"
        lines.append(f"| {o['cell']} | {o['backend']} | {o['result']} | {figure} |")
    return "\n".join(lines) + "\n"


def save_outcomes(args, outcomes, wall, planned):
    with open(os.path.join(args.output, "extremes.json"), "w") as f:
        json.dump({"size": args.size, "wall_s": wall, "runs_planned": planned,
                   "outcomes": outcomes}, f, indent=1)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--graindamp", required=True)
    p.add_argument("--size", choices=["small", "full"], default="small")
    p.add_argument("--only", nargs="+", default=[], metavar="NAME")
    p.add_argument("--backends", nargs="+", default=[])
    p.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    p.add_argument("--threads", type=int, default=0,
                   help="threads of each run (default: the cores over the jobs, at least 1)")
    p.add_argument("--output", default="results/extremes")
    p.add_argument("--cells", default=os.path.join(HERE, "cells.json"))
    p.add_argument("--estimate", action="store_true",
                   help="print each run's estimate (graindamp check) and the budget; run nothing")
    args = p.parse_args()
    args.threads = args.threads or max(1, (os.cpu_count() or 1) // args.jobs)
    with open(args.cells) as f:
        spec = json.load(f)
    os.makedirs(args.output, exist_ok=True)
    # --only NAME: the cell of that name, else every cell whose name contains it ("count 1"
    # is the one particle, not also the 10 000).
    names = {cell["name"] for cell in spec["cells"]}
    work = [(cell, b) for cell in spec["cells"]
            if not args.only or any(o == cell["name"] or (o not in names and o in cell["name"])
                                    for o in args.only)
            for b in cell_backends(cell, args.size)
            if not args.backends or b in args.backends]
    if args.estimate:
        return print_estimates(args, spec, work)
    start = time.time()
    done = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = {pool.submit(run_cell, args, spec, c, b, args.size): i
                   for i, (c, b) in enumerate(work)}
        # Printed and saved as each run ends: a matrix stopped half-way keeps what it ran.
        for future in concurrent.futures.as_completed(futures):
            o = future.result()
            done[futures[future]] = o
            print(f"[{len(done)}/{len(work)}, {time.time() - start:.0f} s] {o['result']:8s} "
                  f"{o['cell']} [{o['backend']}] {o['wall_s']} s "
                  + ("; ".join(o["problems"])[:300] if o["problems"] else ""), flush=True)
            save_outcomes(args, [done[i] for i in sorted(done)], time.time() - start, len(work))
    outcomes = [done[i] for i in sorted(done)]
    wall = time.time() - start
    text = report(outcomes, args.size, wall, spec["balance_tolerance"])
    with open(os.path.join(args.output, "report.md"), "w") as f:
        f.write(text)
    failed = [o for o in outcomes if o["result"] == "fail"]
    print(f"{len(outcomes) - len(failed)} of {len(outcomes)} runs pass in {wall:.0f} s; "
          f"report in {args.output}/report.md")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
