"""Fits the edge term of Kirchhoff's model error (src/plate/accuracy_models.h).

Kirchhoff's plate is too stiff against three-dimensional elasticity by the interior shear
and rotary inertia, (k h)^2 / 24 (1 + 2 / (kappa (1 - nu))), and by the free edges' boundary
layer, first order in h. The Reissner-Mindlin plate of the `fem` backend
(Backend/FEM/Theory = mindlin, which matches a converged CalculiX model of the paper's plate
to 0.04 %: tests/test_reissner_mindlin.cc, validation/solid_plate.py) models both. For each
bending mode up to 1 kHz of four plates unlike each other (the paper's acrylic square, an
acrylic rectangle, a 4 mm aluminium rectangle, the paper's plate twice as thick at the same
D and rho h), the gap f_kirchhoff / f_mindlin - 1 less the interior term, over h P / A (P / A
the perimeter over the area), is the mode's edge coefficient. It depends on how much of the
mode's twisting lies at the edges: about 0 to 0.12. The model takes the largest, so that it
bounds every mode; the check fails (exit status 1) if accuracy_models.h's constant is below
it.

usage: /usr/bin/python3 validation/fit_model_error.py [--graindamp build/graindamp]
"""
import argparse
import csv
import math
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SCENE = os.path.join(HERE, "scenes", "paper.prm")
MODELS = os.path.join(HERE, "..", "src", "plate", "accuracy_models.h")
BAND_Hz = 1000.0
PLATES = {
    "paper 0.5 x 0.5 x 0.01 acrylic": dict(lx=0.5, ly=0.5, h=0.01, E=4.97e9, rho=1150, nu=0.388),
    "0.5 x 0.3 x 0.01 acrylic": dict(lx=0.5, ly=0.3, h=0.01, E=4.97e9, rho=1150, nu=0.388),
    "0.4 x 0.3 x 0.004 aluminium": dict(lx=0.4, ly=0.3, h=0.004, E=70e9, rho=2700, nu=0.33),
    "paper, h = 0.02 (D, rho h kept)": dict(lx=0.5, ly=0.5, h=0.02, E=4.97e9 / 8, rho=575,
                                            nu=0.388),
}


def elastic_frequencies_Hz(graindamp, plate, theory, cell_m):
    sets = {"Plate/Length x": plate["lx"], "Plate/Length y": plate["ly"],
            "Plate/Thickness": plate["h"], "Plate/Young's modulus": plate["E"],
            "Plate/Density": plate["rho"], "Plate/Poisson's ratio": plate["nu"],
            "Backend/FEM/Theory": theory, "Backend/FEM/Cell size": cell_m,
            "Simulation/Frequency band": BAND_Hz}
    with tempfile.TemporaryDirectory() as folder:
        command = [graindamp, "modes", SCENE, "--backend", "fem", "--count", "24",
                   "--output", folder]
        for name, value in sets.items():
            command += ["--set", f"{name}={value}"]
        subprocess.run(command, capture_output=True, check=True)
        with open(os.path.join(folder, "modes.csv")) as f:
            return [float(r["frequency_Hz"]) for r in csv.DictReader(f) if r["kind"] == "elastic"]


def interior_term(plate, frequency_Hz):
    D = plate["E"] * plate["h"] ** 3 / (12 * (1 - plate["nu"] ** 2))
    k = ((2 * math.pi * frequency_Hz) ** 2 * plate["rho"] * plate["h"] / D) ** 0.25
    kappa = math.pi ** 2 / 12
    return (k * plate["h"]) ** 2 / 24 * (1 + 2 / (kappa * (1 - plate["nu"])))


def edge_coefficients(graindamp, plate):
    """(f_kirchhoff, gap, interior, edge coefficient) of each mode up to the band."""
    kirchhoff = elastic_frequencies_Hz(graindamp, plate, "kirchhoff", 0.02)
    mindlin = elastic_frequencies_Hz(graindamp, plate, "mindlin", min(0.02, 2 * plate["h"]))
    perimeter_over_area = 2 * (plate["lx"] + plate["ly"]) / (plate["lx"] * plate["ly"])
    rows = []
    for f_k, f_m in zip(kirchhoff, mindlin):
        if f_k > BAND_Hz:
            break
        gap, interior = f_k / f_m - 1, interior_term(plate, f_k)
        rows.append((f_k, gap, interior, (gap - interior) / (plate["h"] * perimeter_over_area)))
    return rows


def stated_coefficient():
    with open(MODELS) as f:
        return float(re.search(r"kirchhoff_edge_coefficient = ([0-9.]+);", f.read()).group(1))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--graindamp", default=os.path.join(HERE, "..", "build", "graindamp"))
    args = parser.parse_args()
    largest = 0.0
    print("plate | mode (Hz) | kirchhoff/mindlin - 1 | interior term | edge coefficient")
    for name, plate in PLATES.items():
        for f_k, gap, interior, edge in edge_coefficients(args.graindamp, plate):
            print(f"{name} | {f_k:.2f} | {100 * gap:.3f} % | {100 * interior:.3f} % | {edge:.4f}")
            largest = max(largest, edge)
    stated = stated_coefficient()
    print(f"largest edge coefficient {largest:.4f}; accuracy_models.h states {stated}")
    sys.exit(0 if stated >= largest else 1)


if __name__ == "__main__":
    main()
