"""The `fem` plate's own step with particles (issue: `fem`, section 3): the paper's scene
(80 particles, 100 N) run with m = 1, 2, 4 and 8 DEM steps per plate step, and at the
automatic step, each compared with m = 1:
  - the coupled (1,1) peak (the strongest between 60 and 150 Hz, parabolic fit on dB):
    its frequency and its level;
  - the energy the particles dissipate;
  - the coupling defect (the work the particles did on the surface they saw minus the
    work the plate received) and the energy balance, relative to the input;
  - the order of the defect in m: the slope of log |defect(m) - defect(1)| against log m.
Fails (exit 1) unless, at the automatic step, peak frequency, level and dissipation are
within 1 % of m = 1 and |defect| <= 1e-3 of the input. Writes OUTPUT/fem_coupling_ratio.json.
Since the extremes issue a plate step beyond the coupling's stability limit (on the paper's
scene about 5 DEM steps per plate step) is refused: m = 8 now ends in that refusal.

usage: python3 validation/fem_coupling_ratio.py [--graindamp build/graindamp]
       [--end 0.5] [--jobs 2] [--reuse] [--output results/fem_coupling_ratio]
(--reuse keeps the runs at fixed m already in OUTPUT and runs only the automatic step.)
"""
import argparse
import concurrent.futures
import csv
import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SCENE = os.path.join(HERE, "scenes", "paper.prm")
RATIOS = (1, 2, 4, 8)


def run(exe, folder, plate_step, end, extra=()):
    settings = ["--set", "Backend/Type=fem", "--set", f"Simulation/End time={end}",
                "--set", "Output/Plots=false", "--set", "Output/Particle interval=0"] + list(extra)
    if plate_step is not None:
        settings += ["--set", f"Backend/FEM/Time step={plate_step!r}"]
    subprocess.run([exe, "run", SCENE, "--output", folder] + settings, check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(os.path.join(folder, "summary.json")) as f:
        return json.load(f)


def peak(folder, low=60.0, high=150.0):
    with open(os.path.join(folder, "accelerance.csv"), newline="") as f:
        rows = [(float(r["frequency_Hz"]), float(r["center_dB"])) for r in csv.DictReader(f)]
    band = [k for k, (freq, _) in enumerate(rows) if low <= freq <= high]
    k = max(band, key=lambda i: rows[i][1])
    (_, a), (f1, b), (f2, c) = rows[k - 1], rows[k], rows[k + 1]
    shift = 0.5 * (a - c) / (a - 2 * b + c)  # the vertex of the parabola through three bins
    return f1 + shift * (f2 - f1), b - 0.25 * (a - c) * shift


def dem_step(exe, folder):
    """The scene's DEM step (set by its contacts, not by settling): a short run reports it."""
    s = run(exe, folder, None, 1e-5, ["--set", "Simulation/Settling time=0"])
    return s["time_step_s"]


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--graindamp", default=os.path.join(HERE, "..", "build", "graindamp"))
    p.add_argument("--end", type=float, default=0.5)
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--reuse", action="store_true")
    p.add_argument("--output", default=os.path.join(HERE, "..", "results", "fem_coupling_ratio"))
    a = p.parse_args()
    os.makedirs(a.output, exist_ok=True)
    dt = dem_step(a.graindamp, os.path.join(a.output, "probe"))
    # A hair above m dt, so that rounding down to a multiple of the DEM step gives m.
    cases = {f"m{m}": m * dt * (1 + 1e-9) for m in RATIOS}
    cases["automatic"] = None
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        futures = {}
        for name, step in cases.items():
            summary = os.path.join(a.output, name, "summary.json")
            if a.reuse and step is not None and os.path.exists(summary):
                continue
            futures[name] = pool.submit(run, a.graindamp, os.path.join(a.output, name), step, a.end)
        summaries = {name: f.result() for name, f in futures.items()}
    for name in cases:
        if name not in summaries:
            with open(os.path.join(a.output, name, "summary.json")) as f:
                summaries[name] = json.load(f)

    rows = {}
    for name, s in summaries.items():
        frequency, level = peak(os.path.join(a.output, name))
        e = s["energy"]
        rows[name] = {"substeps": s["substeps"], "plate_step_s": s["plate_time_step_s"],
                      "peak_Hz": frequency, "peak_dB": level,
                      "dissipated_particles_J": e["dissipated_particles_J"],
                      "defect_over_input": e["coupling_defect_J"] / e["input_J"],
                      "balance_error": e["balance_error"],
                      "wall_s": s["wall_time_s"] + s["settle_wall_time_s"]}
    base = rows["m1"]
    for r in rows.values():
        r["peak_Hz_vs_m1"] = r["peak_Hz"] / base["peak_Hz"] - 1
        # The level compared as an amplitude (dB difference -> relative amplitude change).
        r["peak_level_vs_m1"] = 10 ** ((r["peak_dB"] - base["peak_dB"]) / 20) - 1
        r["dissipation_vs_m1"] = r["dissipated_particles_J"] / base["dissipated_particles_J"] - 1

    print(f"{'case':>9} {'m':>3} {'plate step':>11} {'(1,1) Hz':>9} {'vs m=1':>9} {'dB':>7} "
          f"{'ampl.':>9} {'dissip.':>9} {'defect':>10} {'balance':>9} {'wall s':>7}")
    for name, r in rows.items():
        print(f"{name:>9} {r['substeps']:3d} {r['plate_step_s']:11.3e} {r['peak_Hz']:9.3f} "
              f"{100 * r['peak_Hz_vs_m1']:8.3f}% {r['peak_dB']:7.2f} {100 * r['peak_level_vs_m1']:8.3f}% "
              f"{100 * r['dissipation_vs_m1']:8.3f}% {r['defect_over_input']:10.2e} "
              f"{r['balance_error']:9.2e} {r['wall_s']:7.1f}")
    # The defect's order in m, from its growth beyond m = 1.
    growth = [(m, abs(rows[f"m{m}"]["defect_over_input"] - base["defect_over_input"])) for m in RATIOS[1:]]
    orders = [math.log(g2 / g1) / math.log(m2 / m1)
              for (m1, g1), (m2, g2) in zip(growth, growth[1:]) if g1 > 0 and g2 > 0]
    print("order of defect(m) - defect(1) in m, between successive ratios:",
          ", ".join(f"{o:.2f}" for o in orders))

    auto = rows["automatic"]
    checks = {
        "(1,1) frequency within 1 %": abs(auto["peak_Hz_vs_m1"]) <= 0.01,
        "(1,1) level within 1 %": abs(auto["peak_level_vs_m1"]) <= 0.01,
        "particle dissipation within 1 %": abs(auto["dissipation_vs_m1"]) <= 0.01,
        "|coupling defect| <= 1e-3 of the input": abs(auto["defect_over_input"]) <= 1e-3,
    }
    for what, ok in checks.items():
        print(f"automatic step (m = {auto['substeps']}): {what}: {'holds' if ok else 'FAILS'}")
    with open(os.path.join(a.output, "fem_coupling_ratio.json"), "w") as out:
        json.dump({"dem_step_s": dt, "rows": rows, "defect_orders": orders,
                   "checks": checks}, out, indent=2)
    sys.exit(0 if all(checks.values()) else 1)


if __name__ == "__main__":
    main()
