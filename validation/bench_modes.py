"""`graindamp modes` on the paper's plate, timed (the issue's section 6):
  1. the 50 lowest modes at the coarsest Q3 mesh that gives them to 0.01 % against a
     converged reference (Q4, 40 x 40 cells), searched over meshes of 12 to 40 cells a side;
  2. the 50 lowest modes of a discretisation of at least 100 000 dofs: Q3 on 106 x 106 cells
     (101 761 dofs) with each direct solver (mumps, petsc, cholmod), and Q2 on 159 x 159
     cells (101 761 dofs, a sparser matrix) with mumps.
Each figure is the wall time split as summary.json gives it (assembly, factorisation,
iterations); run it on an idle core (taskset -c 0) for comparable figures.

usage: python3 validation/bench_modes.py [--graindamp build/graindamp] [--output results/bench_modes]
"""
import argparse
import csv
import json
import os
import subprocess

HERE = os.path.dirname(os.path.abspath(__file__))
SCENE = os.path.join(HERE, "scenes", "paper.prm")


def modes(graindamp, folder, degree, cells, solver="mumps", count=50):
    subprocess.run([graindamp, "modes", SCENE, "--backend", "fem", "--count", str(count),
                    "--solver", solver, "--output", folder,
                    "--set", f"Backend/FEM/Degree={degree}",
                    "--set", f"Backend/FEM/Cell size={0.5 / cells!r}",
                    "--set", "Output/Plots=false"],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(os.path.join(folder, "modes.csv"), newline="") as f:
        frequencies = [float(r["frequency_Hz"]) for r in csv.DictReader(f)]
    with open(os.path.join(folder, "summary.json")) as f:
        return frequencies, json.load(f)


def line(name, s):
    t = s["wall_time_s"]
    return (f"{name}: {s['dofs']} dofs, {s['converged']} modes in {t['total']:.2f} s "
            f"(assembly {t['assembly']:.2f}, factorisation {t['factorisation']:.2f}, "
            f"iterations {t['iterations']:.2f}, checks {t['verification']:.2f}); "
            f"largest residual {s['largest_residual']:.1e}")


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--graindamp", default=os.path.join(HERE, "..", "build", "graindamp"))
    p.add_argument("--output", default=os.path.join(HERE, "..", "results", "bench_modes"))
    a = p.parse_args()
    os.makedirs(a.output, exist_ok=True)
    reference, _ = modes(a.graindamp, os.path.join(a.output, "reference"), 4, 40)
    report = {}
    for cells in range(12, 41, 2):
        f, s = modes(a.graindamp, os.path.join(a.output, f"q3_{cells}"), 3, cells)
        worst = max(abs(x / y - 1) for x, y in zip(f[3:50], reference[3:50]))
        if worst <= 1e-4:
            print(line(f"50 modes to {100 * worst:.4f} % (Q3, {cells} x {cells})", s))
            report["to_0.01_percent"] = {"cells": cells, "error": worst, "summary": s}
            break
    for solver in ("mumps", "petsc", "cholmod"):
        _, s = modes(a.graindamp, os.path.join(a.output, f"large_{solver}"), 3, 106, solver)
        print(line(f"50 modes, Q3 106 x 106, {solver}", s))
        report[f"large_{solver}"] = s
    _, s = modes(a.graindamp, os.path.join(a.output, "large_q2"), 2, 159)
    print(line("50 modes, Q2 159 x 159, mumps", s))
    report["large_q2_mumps"] = s
    with open(os.path.join(a.output, "bench_modes.json"), "w") as out:
        json.dump(report, out, indent=2)


if __name__ == "__main__":
    main()
