"""The paper's scene on `fem` against `fdtd`, timed in one run, with the accuracy each
reaches beside its time (the issue's section 6):
  - wall time of the paper's scene (80 particles, settling 0.3 s, then END s) on `fdtd`
    at 5 mm and on `fem` at its defaults, for a 1 kHz and a 5 kHz band;
  - the accuracy of each: the bare plate's mode frequencies in the band (the peaks of its
    accelerance) against converged `fem` (Q4, 32 x 32 cells), largest relative error.

Each scene is timed --repeat times, the backends alternating, on one core (taskset -c 0
where it exists); the medians are compared.

usage: python3 validation/bench_fem.py [--graindamp build/graindamp] [--end 0.05]
       [--bands 1000 5000] [--repeat 3] [--output results/bench_fem]
"""
import argparse
import csv
import json
import os
import shutil
import statistics
import subprocess

HERE = os.path.dirname(os.path.abspath(__file__))
SCENE = os.path.join(HERE, "scenes", "paper.prm")


def graindamp(exe, args):
    subprocess.run([exe] + args, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def frequencies(exe, folder, backend, band, extra=()):
    graindamp(exe, ["modes", SCENE, "--backend", backend, "--output", folder, "--set",
                    f"Simulation/Frequency band={band}", "--set", "Output/Plots=false"] + list(extra))
    with open(os.path.join(folder, "modes.csv"), newline="") as f:
        return [float(r["frequency_Hz"]) for r in csv.DictReader(f)]


def scene_time(exe, folder, backend, band, end):
    one_core = ["taskset", "-c", "0"] if shutil.which("taskset") else []
    subprocess.run(one_core + [exe, "run", SCENE, "--output", folder, "--set", f"Backend/Type={backend}",
                    "--set", f"Simulation/Frequency band={band}", "--set", f"Simulation/End time={end}",
                    "--set", "Output/Plots=false", "--set", "Output/Particle interval=0"],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(os.path.join(folder, "summary.json")) as f:
        s = json.load(f)
    return s["wall_time_s"] + s["settle_wall_time_s"], s


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--graindamp", default=os.path.join(HERE, "..", "build", "graindamp"))
    p.add_argument("--end", type=float, default=0.05)
    p.add_argument("--bands", type=float, nargs="+", default=[1000, 5000])
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--output", default=os.path.join(HERE, "..", "results", "bench_fem"))
    a = p.parse_args()
    os.makedirs(a.output, exist_ok=True)
    report = {}
    for band in a.bands:
        band = int(band)
        converged = frequencies(a.graindamp, os.path.join(a.output, f"converged_{band}"), "fem",
                                band, ["--set", "Backend/FEM/Degree=4", "--set", "Backend/FEM/Cell size=0.015625"])
        in_band = len([x for x in converged if x <= band])
        row = {}
        for backend in ("fdtd", "fem"):
            f = frequencies(a.graindamp, os.path.join(a.output, f"modes_{backend}_{band}"), backend,
                            band, ["--count", str(in_band)])
            row[backend] = {"mode_error_in_band":
                            max(abs(x / y - 1) for x, y in zip(f[3:], converged[3:]) if y <= band),
                            "walls_s": []}
        for _ in range(a.repeat):
            for backend in ("fdtd", "fem"):
                wall, s = scene_time(a.graindamp, os.path.join(a.output, f"scene_{backend}_{band}"),
                                     backend, band, a.end)
                r = row[backend]
                r["walls_s"].append(wall)
                r.update({"plate_step_s": s["plate_time_step_s"], "dem_step_s": s["time_step_s"],
                          "balance_error": s["energy"]["balance_error"], "timings_s": s["timings_s"]})
        for backend in ("fdtd", "fem"):
            r = row[backend]
            r["wall_s"] = statistics.median(r["walls_s"])
            print(f"{band} Hz band, {backend}: {r['wall_s']:.1f} s (median of "
                  f"{', '.join(f'{w:.1f}' for w in r['walls_s'])}) for settling + {a.end} s "
                  f"(plate step {r['plate_step_s']:.3g} s, DEM step {r['dem_step_s']:.3g} s); "
                  f"modes in the band within {100 * r['mode_error_in_band']:.3f} % of converged "
                  f"fem; balance error {r['balance_error']:.1e}")
        row["time_ratio_fem_over_fdtd"] = row["fem"]["wall_s"] / row["fdtd"]["wall_s"]
        print(f"{band} Hz band: fem / fdtd wall time {row['time_ratio_fem_over_fdtd']:.2f}")
        report[str(band)] = row
    with open(os.path.join(a.output, "bench_fem.json"), "w") as out:
        json.dump(report, out, indent=2)


if __name__ == "__main__":
    main()
