"""The paper's claims (shared/REFERENCES.md), checked on its scene on a plate backend
(`--backend`, default fdtd).

Runs graindamp on validation/scenes/paper.prm:
  - without particles at 10, 50 and 100 N (paper Fig. 5),
  - with 80 particles at 20, 50, 80, 120 and 200 N (Fig. 6),
and reports
  1. linearity without particles: the largest relative spread of the accelerance between
     force levels (20 Hz - 1 kHz, the scene's frequency band);
  2. nonlinearity with particles: the same spread;
  3. the (1,1) resonance (the strongest peak between 60 and 150 Hz) with and without
     particles at 100 N: frequency and level;
  4. the peak and the RMS acceleration in time (first 50 ms) at 100 N with and without
     particles.
Writes OUTPUT/paper_claims.json, OUTPUT/paper_claims.md and two plots.

usage: python3 validation/paper_claims.py [--graindamp build/graindamp] [--backend fdtd|fem]
       [--output results/paper_claims] [--jobs 2]
"""
import argparse
import concurrent.futures
import csv
import json
import math
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
SCENE = os.path.join(HERE, "scenes", "paper.prm")


def run(graindamp, folder, force, particles, backend, extra=()):
    settings = ["--set", f"Excitation/Peak force={force}", "--set", "Output/Plots=false",
                "--set", "Output/Particle interval=0", "--set", f"Backend/Type={backend}"]
    for setting in extra:
        settings += ["--set", setting]
    if particles == 0:
        settings += ["--set", "Particles/Count=0"]
    subprocess.run([graindamp, "run", SCENE, "--output", folder] + settings, check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return folder


def columns(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return {name: [float(r[k]) for r in rows[1:]] for k, name in enumerate(rows[0])}


def accelerance(folder):
    a = columns(os.path.join(folder, "accelerance.csv"))
    return a["frequency_Hz"], a["center_mag_m_s2_N"]


def spread(curves, low=20.0, high=1000.0):
    """Largest relative difference between any curve and the first, over [low, high] Hz."""
    f, reference = curves[0]
    worst = 0.0
    for _, h in curves[1:]:
        for fk, a, b in zip(f, reference, h):
            if low <= fk <= high and a > 0:
                worst = max(worst, abs(b - a) / a)
    return worst


def resonance(f, h, low=60.0, high=150.0):
    band = [(hk, fk) for fk, hk in zip(f, h) if low <= fk <= high]
    level, frequency = max(band)
    return frequency, 20 * math.log10(level)


def peak_acceleration(folder):
    t = columns(os.path.join(folder, "timeseries.csv"))
    return max(abs(a) for a in t["center_a_m_s2"])


def rms_acceleration(folder, until=0.05):
    t = columns(os.path.join(folder, "timeseries.csv"))
    # From t = 0: the rows before it hold the anti-alias filter's answer to the hammer's onset.
    values = [a for time, a in zip(t["time_s"], t["center_a_m_s2"]) if 0 <= time <= until]
    return math.sqrt(sum(a * a for a in values) / len(values))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--graindamp", default=os.path.join(HERE, "..", "build", "graindamp"))
    parser.add_argument("--output", default=os.path.join("results", "paper_claims"))
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--backend", default="fdtd")
    parser.add_argument("--set", action="append", default=[], metavar="Section/Name=value",
                        help="a setting of every run (e.g. Backend/FEM/Theory=mindlin)")
    args = parser.parse_args()
    os.makedirs(args.output, exist_ok=True)

    cases = [(0, f) for f in (10, 50, 100)] + [(80, f) for f in (20, 50, 80, 100, 120, 200)]
    folders = {}
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        futures = {pool.submit(run, args.graindamp, os.path.join(args.output, f"p{n}_F{force}"),
                               force, n, args.backend, args.set): (n, force) for n, force in cases}
        for future in concurrent.futures.as_completed(futures):
            folders[futures[future]] = future.result()

    bare = [accelerance(folders[(0, f)]) for f in (10, 50, 100)]
    loaded = [accelerance(folders[(80, f)]) for f in (20, 50, 80, 120, 200)]
    bare_100, loaded_100 = accelerance(folders[(0, 100)]), accelerance(folders[(80, 100)])
    f_bare, db_bare = resonance(*bare_100)
    f_loaded, db_loaded = resonance(*loaded_100)
    per_force = {f: resonance(*accelerance(folders[(80, f)])) for f in (20, 50, 80, 120, 200)}
    a_bare, a_loaded = peak_acceleration(folders[(0, 100)]), peak_acceleration(folders[(80, 100)])
    rms_bare, rms_loaded = rms_acceleration(folders[(0, 100)]), rms_acceleration(folders[(80, 100)])
    energy = {f"{n}_particles_{force}N": json.load(open(os.path.join(folders[(n, force)], "summary.json")))["energy"]["balance_error"]
              for n, force in cases}

    report = {
        "backend": args.backend,
        "settings": args.set,
        "linearity_without_particles_max_relative_spread": spread(bare),
        "nonlinearity_with_particles_max_relative_spread": spread(loaded),
        "resonance_11_without_particles": {"frequency_Hz": f_bare, "level_dB": db_bare},
        "resonance_11_with_particles": {"frequency_Hz": f_loaded, "level_dB": db_loaded},
        "resonance_11_with_particles_by_force": {str(f): {"frequency_Hz": r[0], "level_dB": r[1]}
                                                 for f, r in per_force.items()},
        "peak_acceleration_100N_m_s2": {"without_particles": a_bare, "with_particles": a_loaded},
        "rms_acceleration_first_50ms_100N_m_s2": {"without_particles": rms_bare,
                                                   "with_particles": rms_loaded},
        "energy_balance_errors": energy,
    }
    claims = [
        ("without particles the accelerance does not depend on the force (linear)",
         report["linearity_without_particles_max_relative_spread"] < 1e-6,
         f"largest relative spread {report['linearity_without_particles_max_relative_spread']:.1e}"),
        ("with particles it does (nonlinear)",
         report["nonlinearity_with_particles_max_relative_spread"] > 0.05,
         f"largest relative spread {report['nonlinearity_with_particles_max_relative_spread']:.2f}"),
        ("particles lower the (1,1) resonance frequency", f_loaded < f_bare,
         f"{f_bare:.1f} Hz -> {f_loaded:.1f} Hz"),
        ("particles lower the (1,1) peak accelerance", db_loaded < db_bare,
         f"{db_bare:.1f} dB -> {db_loaded:.1f} dB"),
        ("particles reduce the peak acceleration in time", a_loaded < a_bare,
         f"peak {a_bare:.0f} -> {a_loaded:.0f} m/s^2, RMS over 50 ms {rms_bare:.0f} -> "
         f"{rms_loaded:.0f} m/s^2 at 100 N"),
    ]
    levels = ", ".join(f"{f} N {r[1]:.1f} dB at {r[0]:.0f} Hz" for f, r in per_force.items())
    claims[1] = (claims[1][0], claims[1][1], claims[1][2] + f"; (1,1) peak by force: {levels}")
    report["claims"] = [{"claim": c, "holds": bool(ok), "measured": m} for c, ok, m in claims]
    with open(os.path.join(args.output, "paper_claims.json"), "w") as out:
        json.dump(report, out, indent=2)
    with open(os.path.join(args.output, "paper_claims.md"), "w") as out:
        out.write("| claim (paper) | holds | measured |\n|---|---|---|\n")
        for c, ok, m in claims:
            out.write(f"| {c} | {'yes' if ok else 'NO'} | {m} |\n")

    fig, (ax0, ax1) = plt.subplots(1, 2, figsize=(12, 4.5), sharey=True)
    for (f, h), force in zip(bare, (10, 50, 100)):
        ax0.semilogx(f[1:], [20 * math.log10(x) for x in h[1:]], lw=0.8, label=f"{force} N")
    for (f, h), force in zip(loaded, (20, 50, 80, 120, 200)):
        ax1.semilogx(f[1:], [20 * math.log10(x) for x in h[1:]], lw=0.8, label=f"{force} N")
    # The backend and the settings that make it a variant (modal on fem's mindlin).
    what = args.backend + (" (" + "; ".join(s.split("/")[-1] for s in args.set) + ")" if args.set else "")
    ax0.set_title(f"no particles (paper Fig. 5), {what}")
    ax1.set_title(f"80 particles (paper Fig. 6), {what}")
    for ax in (ax0, ax1):
        ax.set_xlim(20, max(bare[0][0]))  # to the highest frequency written: the scene's band
        ax.set_xlabel("frequency (Hz)")
        ax.grid(True, which="both", lw=0.3)
        ax.legend()
    ax0.set_ylabel("accelerance (dB re 1 (m/s²)/N)")
    fig.tight_layout()
    fig.savefig(os.path.join(args.output, "accelerance_by_force.png"), dpi=120)

    fig, ax = plt.subplots(figsize=(8, 4))
    for n, label in ((0, "no particles"), (80, "80 particles")):
        t = columns(os.path.join(folders[(n, 100)], "timeseries.csv"))
        ax.plot(t["time_s"], t["center_a_m_s2"], lw=0.6, label=label)
    ax.set_xlim(0, 0.05)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("acceleration at the centre (m/s²)")
    ax.set_title("100 N hammer (paper Fig. 4)")
    ax.grid(True, lw=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(args.output, "acceleration_with_and_without.png"), dpi=120)

    for c, ok, m in claims:
        print(f"[{'holds' if ok else 'FAILS'}] {c}: {m}")
    return 0 if all(ok for _, ok, _ in claims) else 1


if __name__ == "__main__":
    sys.exit(main())
