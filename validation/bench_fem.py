"""The paper's scene on `fem` against `fdtd`, timed in one run, with the accuracy each
reaches beside its time (the issue's section 6):
  - wall time of the paper's scene (80 particles, settling 0.3 s, then END s) on `fdtd`
    at 5 mm and on `fem` at its defaults, for a 1 kHz and a 5 kHz band;
  - the accuracy of each: the bare plate's mode frequencies in the band (the peaks of its
    accelerance) against converged `fem` (Q4, 32 x 32 cells), largest relative error.

usage: python3 validation/bench_fem.py [--graindamp build/graindamp] [--end 0.05]
       [--output results/bench_fem]
"""
import argparse
import csv
import json
import os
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
    graindamp(exe, ["run", SCENE, "--output", folder, "--set", f"Backend/Type={backend}",
                    "--set", f"Simulation/Frequency band={band}", "--set", f"Simulation/End time={end}",
                    "--set", "Output/Plots=false", "--set", "Output/Particle interval=0"])
    with open(os.path.join(folder, "summary.json")) as f:
        s = json.load(f)
    return s["wall_time_s"] + s["settle_wall_time_s"], s


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--graindamp", default=os.path.join(HERE, "..", "build", "graindamp"))
    p.add_argument("--end", type=float, default=0.05)
    p.add_argument("--output", default=os.path.join(HERE, "..", "results", "bench_fem"))
    a = p.parse_args()
    os.makedirs(a.output, exist_ok=True)
    report = {}
    for band in (1000, 5000):
        converged = frequencies(a.graindamp, os.path.join(a.output, f"converged_{band}"), "fem",
                                band, ["--set", "Backend/FEM/Degree=4", "--set", "Backend/FEM/Cell size=0.015625"])
        row = {}
        for backend in ("fdtd", "fem"):
            f = frequencies(a.graindamp, os.path.join(a.output, f"modes_{backend}_{band}"), backend,
                            band, ["--count", str(len([x for x in converged if x <= band]))])
            error = max(abs(x / y - 1) for x, y in zip(f[3:], converged[3:]) if y <= band)
            wall, s = scene_time(a.graindamp, os.path.join(a.output, f"scene_{backend}_{band}"),
                                 backend, band, a.end)
            row[backend] = {"wall_s": wall, "mode_error_in_band": error,
                            "plate_step_s": s["plate_time_step_s"], "dem_step_s": s["time_step_s"],
                            "balance_error": s["energy"]["balance_error"], "timings_s": s["timings_s"]}
            print(f"{band} Hz band, {backend}: {wall:.1f} s for settling + {a.end} s "
                  f"(plate step {s['plate_time_step_s']:.3g} s, DEM step {s['time_step_s']:.3g} s); "
                  f"modes in the band within {100 * error:.3f} % of converged fem; "
                  f"balance error {s['energy']['balance_error']:.1e}")
        row["time_ratio_fem_over_fdtd"] = row["fem"]["wall_s"] / row["fdtd"]["wall_s"]
        print(f"{band} Hz band: fem / fdtd wall time {row['time_ratio_fem_over_fdtd']:.2f}")
        report[str(band)] = row
    with open(os.path.join(a.output, "bench_fem.json"), "w") as out:
        json.dump(report, out, indent=2)


if __name__ == "__main__":
    main()
