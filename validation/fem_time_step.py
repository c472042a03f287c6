"""The `fem` backend's automatic plate step, measured: the bare paper plate's accelerance
at the automatic `Backend/FEM/Time step` against the same plate stepped at the DEM step
of the paper's scene (0.647 us), over the band.

The automatic step puts Newmark's period error (omega dt)^2/12 at 0.01 % at the band's top
(5.5 us at 1 kHz). The acceptance (the issue's section 3): the accelerance within 0.1 dB
over the band and the peak frequencies within 0.05 %. Peaks are located on a 0.25 s record
(4 Hz bins) by fitting a parabola to the dB curve at the three bins around each maximum.

usage: python3 validation/fem_time_step.py [--graindamp build/graindamp] [--band 1000]
       [--end 0.25] [--output results/fem_time_step]
Prints the figures and writes OUTPUT/fem_time_step.json; exit status 1 if a bound fails.
"""
import argparse
import csv
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SCENE = os.path.join(HERE, "scenes", "paper.prm")
DEM_STEP_S = 6.472167205786768e-07  # the paper scene's contact-limited DEM step


def run(graindamp, folder, band, end, step, reuse=False):
    settings = ["--set", "Backend/Type=fem", "--set", "Particles/Count=0",
                "--set", f"Simulation/Frequency band={band}", "--set", f"Simulation/End time={end}",
                "--set", "Output/Plots=false", "--set", f"Backend/FEM/Time step={step}"]
    if not reuse:
        subprocess.run([graindamp, "run", SCENE, "--output", folder] + settings, check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(os.path.join(folder, "accelerance.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    return ([float(r["frequency_Hz"]) for r in rows], [float(r["center_dB"]) for r in rows],
            summary)


def peaks(f, db, low, high):
    """Local maxima of the dB curve in [low, high], refined by a parabola through 3 bins."""
    found = []
    for k in range(1, len(f) - 1):
        if low <= f[k] <= high and db[k] > db[k - 1] and db[k] >= db[k + 1]:
            a, b, c = db[k - 1], db[k], db[k + 1]
            shift = 0.5 * (a - c) / (a - 2 * b + c)
            found.append((f[k] + shift * (f[1] - f[0]), b - 0.25 * (a - c) * shift))
    return found


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--graindamp", default=os.path.join(HERE, "..", "build", "graindamp"))
    p.add_argument("--band", type=float, default=1000)
    p.add_argument("--end", type=float, default=0.25)
    p.add_argument("--output", default=os.path.join(HERE, "..", "results", "fem_time_step"))
    p.add_argument("--reuse-reference", action="store_true",
                   help="read the DEM-step run of an earlier call from OUTPUT/dem_step")
    a = p.parse_args()
    os.makedirs(a.output, exist_ok=True)
    f, automatic, s_auto = run(a.graindamp, os.path.join(a.output, "automatic"), a.band, a.end, 0)
    g, reference, s_ref = run(a.graindamp, os.path.join(a.output, "dem_step"), a.band, a.end,
                              DEM_STEP_S * (1 + 1e-9), a.reuse_reference)
    assert len(f) == len(g)
    band = [k for k in range(len(f)) if 20 <= f[k] <= a.band]
    worst_db = max(abs(automatic[k] - reference[k]) for k in band)
    pa, pr = peaks(f, automatic, 20, a.band), peaks(g, reference, 20, a.band)
    shifts = []
    for (fa, la), (fr, lr) in zip(pa, pr):
        shifts.append({"reference_Hz": fr, "automatic_Hz": fa, "relative": fa / fr - 1,
                       "level_dB": la - lr})
    worst_shift = max(abs(s["relative"]) for s in shifts) if shifts else float("nan")
    result = {
        "band_Hz": a.band, "record_s": a.end,
        "automatic_step_s": s_auto["plate_time_step_s"], "reference_step_s": s_ref["plate_time_step_s"],
        "largest_accelerance_difference_dB": worst_db,
        "largest_peak_frequency_shift": worst_shift,
        "peaks": shifts,
        "wall_time_s": {"automatic": s_auto["wall_time_s"], "reference": s_ref["wall_time_s"]},
        "holds": worst_db <= 0.1 and worst_shift <= 5e-4,
    }
    with open(os.path.join(a.output, "fem_time_step.json"), "w") as out:
        json.dump(result, out, indent=2)
    print(f"automatic step {result['automatic_step_s']:.4g} s against {result['reference_step_s']:.4g} s; "
          f"accelerance within {worst_db:.4f} dB over 20 Hz - {a.band:g} Hz (bound 0.1); "
          f"peak frequencies within {100 * worst_shift:.4f} % (bound 0.05) over {len(shifts)} peaks; "
          f"wall {s_auto['wall_time_s']:.1f} s against {s_ref['wall_time_s']:.1f} s")
    for s in shifts:
        print(f"  peak {s['reference_Hz']:9.3f} Hz: {100 * s['relative']:+.5f} %, {s['level_dB']:+.4f} dB")
    return 0 if result["holds"] else 1


if __name__ == "__main__":
    sys.exit(main())
