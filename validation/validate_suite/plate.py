"""The plate's parameters and mode frequencies: graindamp's, and the Rayleigh-Ritz
reference's (validation/ritz, which shares no code with the backends)."""
import math
import os
import subprocess

from .common import read_json, settings


def mode_solve_args(scene, backend, count, overrides):
    """The run that gives a backend's mode frequencies (mode_frequencies reads them): the
    modes command on a discretised plate, a moment's bare run on modal (its summary lists
    the modes it keeps)."""
    if backend == "modal":
        return ["run", scene] + settings({**overrides, "Backend/Type": "modal", "Particles/Count": "0",
                                          "Simulation/End time": "0.001", "Output/Plots": "false"})
    return ["modes", scene, "--backend", backend, "--count", str(count)] + settings(
        {**overrides, "Output/Plots": "false"})


def mode_frequencies(backend, folder):
    """The frequencies (Hz), lowest first, of a mode_solve_args run in folder."""
    if backend == "modal":
        return read_json(os.path.join(folder, "summary.json"))["modal_kept_frequencies_Hz"]
    with open(os.path.join(folder, "modes.csv")) as f:
        return [float(line.split(",")[1]) for line in f.readlines()[1:]]


def plate_of(runner, scene, overrides, folder):
    """The scene's plate parameters (SI), as graindamp parses them."""
    runner.graindamp_command(["parameters", scene, "--json"] + settings(overrides), folder)
    p = read_json(os.path.join(folder, "parameters.json"))["Plate"]
    value = lambda name: float(p[name]["value"])  # noqa: E731
    return {"a": value("Length x"), "b": value("Length y"), "h": value("Thickness"),
            "E": value("Young's modulus"), "rho": value("Density"), "nu": value("Poisson's ratio"),
            "k": value("Corner spring stiffness")}


def lambda_to_Hz(plate, lam):
    """f = lambda / (2 pi a^2) sqrt(D / rho h), a the side along x."""
    D = plate["E"] * plate["h"] ** 3 / (12 * (1 - plate["nu"] ** 2))
    return lam / (2 * math.pi * plate["a"] ** 2) * math.sqrt(D / (plate["rho"] * plate["h"]))


def ritz_plate_args(plate):
    """The plate's parameters as the Ritz programs' options."""
    return ["--lx", str(plate["a"]), "--ly", str(plate["b"]), "--h", str(plate["h"]),
            "--E", str(plate["E"]), "--rho", str(plate["rho"]), "--nu", str(plate["nu"]),
            "--k", str(plate["k"])]


def ritz_frequencies(runner, plate, count, terms):
    """The Ritz reference's converged estimates (Hz) and their last relative changes, all
    count modes, rigid ones first, and its convergence table (the N columns, the rows)."""
    out = subprocess.run(
        [runner.ritz] + ritz_plate_args(plate) + ["--count", str(count), "--terms", str(terms)],
        check=True, capture_output=True, text=True).stdout
    rows = [line.split() for line in out.splitlines() if line and not line.startswith("#")]
    header = [line for line in out.splitlines() if line.startswith("# mode")][0].split()[2:-2]
    table = (header, [[float(x) for x in r[1:-2]] for r in rows])
    return [float(r[-2]) for r in rows], [float(r[-1]) for r in rows], table
