"""Fits the models of Simulation/Accuracy (src/plate/accuracy_models.h) to measured errors.

The mode-frequency part of the speed/accuracy trade of `graindamp validate` (the worst
relative error of the plate's elastic modes against the Rayleigh-Ritz reference), taken
over every mode up to the band, as Simulation/Accuracy defines it, at each resolution of
fdtd (grid spacing) and fem (degree and cell size), on the paper's plate with a 1 kHz band.
Each model is eps = C (s / lambda_b)^q, s the spacing, lambda_b the bending wavelength at
the band, q its order (fdtd 2, fem 2 (p - 1)); C is fitted as the largest eps / (s /
lambda_b)^q over the resolutions (a bound: the prediction is then never below a measured
point), and the spread of the ratios shows how well the order holds.

usage: python3 validation/fit_accuracy_models.py [--graindamp build/graindamp]
       [--ritz build/validation/ritz/ritz_modes] [--output results/fit_accuracy_models]
Prints the fits; writes fit_accuracy_models.json in the output folder.
"""
import argparse
import csv
import json
import math
import os
import subprocess

HERE = os.path.dirname(os.path.abspath(__file__))
SCENE = os.path.join(HERE, "scenes", "paper.prm")
PLATE = {"lx": 0.5, "ly": 0.5, "h": 0.01, "E": 4.97e9, "rho": 1150, "nu": 0.388}
BAND = 1000.0


def bending_wavelength(f):
    D = PLATE["E"] * PLATE["h"] ** 3 / (12 * (1 - PLATE["nu"] ** 2))
    k = ((2 * math.pi * f) ** 2 * PLATE["rho"] * PLATE["h"] / D) ** 0.25
    return 2 * math.pi / k


def ritz(executable, count):
    out = subprocess.run([executable, "--count", str(count)], capture_output=True, text=True,
                         check=True).stdout
    return [float(line.split()[-2]) for line in out.splitlines() if line and line[0] != "#"]


def modes(graindamp, backend, settings, folder):
    command = [graindamp, "modes", SCENE, "--backend", backend, "--count", "40", "--output",
               folder, "--set", f"Simulation/Frequency band={BAND}"]
    for key, value in settings.items():
        command += ["--set", f"{key}={value}"]
    subprocess.run(command, check=True, capture_output=True)
    with open(os.path.join(folder, "modes.csv"), newline="") as f:
        return [(int(r["mode"]), float(r["frequency_Hz"]), r["kind"]) for r in csv.DictReader(f)]


def worst_error(found, reference):
    errors = [abs(f / reference[k - 1] - 1) for k, f, kind in found
              if kind != "rigid" and reference[k - 1] <= BAND]
    return max(errors)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--graindamp", default=os.path.join(HERE, "..", "build", "graindamp"))
    p.add_argument("--ritz", default=os.path.join(HERE, "..", "build", "validation", "ritz",
                                                  "ritz_modes"))
    p.add_argument("--output", default="results/fit_accuracy_models")
    a = p.parse_args()
    os.makedirs(a.output, exist_ok=True)
    reference = ritz(a.ritz, 40)
    lam = bending_wavelength(BAND)
    points = {"fdtd": [], "fem 2": [], "fem 3": [], "fem 4": []}
    for h in (0.01, 0.0075, 0.005, 0.0035):
        n = round(0.5 / h)
        e = worst_error(modes(a.graindamp, "fdtd", {"Backend/FDTD/Grid spacing": h},
                              os.path.join(a.output, f"fdtd-{h}")), reference)
        points["fdtd"].append({"spacing_m": 0.5 / n, "error": e, "order": 2})
    for degree, cells in ((2, (12, 16, 24)), (3, (6, 8, 12)), (4, (4, 6, 8))):
        for c in cells:
            e = worst_error(modes(a.graindamp, "fem", {"Backend/FEM/Degree": degree,
                                                      "Backend/FEM/Cell size": 0.5 / c},
                                  os.path.join(a.output, f"fem-{degree}-{c}")), reference)
            points[f"fem {degree}"].append({"spacing_m": 0.5 / c, "error": e,
                                            "order": 2 * (degree - 1)})
    fits = {}
    for name, rows in points.items():
        for r in rows:
            r["C"] = r["error"] / (r["spacing_m"] / lam) ** r["order"]
        fits[name] = max(r["C"] for r in rows)
        print(f"{name}: C = {fits[name]:.3g} (ratios " +
              ", ".join(f"{r['spacing_m'] * 1e3:.2f} mm: {r['error']:.3g} -> {r['C']:.3g}"
                        for r in rows) + ")")
    with open(os.path.join(a.output, "fit_accuracy_models.json"), "w") as f:
        json.dump({"band_Hz": BAND, "bending_wavelength_m": lam, "points": points, "C": fits},
                  f, indent=2)


if __name__ == "__main__":
    main()
