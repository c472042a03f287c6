"""The `modal` backend's speed and accuracy, measured in one run beside `fdtd` and `fem`
(the modal issue's section 4):

  1. cut-off table (1 kHz band): for each Backend/Modal/Cutoff factor, the bare plate's
     accelerance against `fem` on the same mesh (a 2 s record: half-power bands of at least
     4 bins) as dB RMS over [20 Hz, band] and the worst peak frequency (parabolic peaks),
     and the paper's scene's wall time and plate share on `modal`;
  2. speed: the paper's scene (80 particles, settling 0.3 s, then --end s) on `fdtd` at 5 mm,
     `fem` and `modal` at their defaults, for a 1 kHz and a 5 kHz band; each --repeat times,
     the backends alternating, on one core (taskset -c 0); medians and ratios. The split of
     each coupled step: plate (mode updates and loads), coupling (locating the contacts and
     reading the surface there) and DEM, from summary.json's timings, medians over the
     repeats (the share is the median of the runs' own shares).

Every accelerance comparison reads the bins in [20 Hz, band]; the hammer's spectrum is
within 0.33 dB of its peak there (validation/scenes/paper.prm), so every bin counts.

usage: python3 validation/bench_modal.py [--graindamp build/graindamp] [--end 0.5]
       [--bands 1000 5000] [--repeat 3] [--cutoffs 1.25 1.5 2 3] [--fem-bands 1000]
       [--output results/bench_modal]
Prints the tables and writes bench_modal.json in the output folder.
"""
import argparse
import csv
import json
import math
import os
import shutil
import statistics
import subprocess

HERE = os.path.dirname(os.path.abspath(__file__))
SCENE = os.path.join(HERE, "scenes", "paper.prm")


def run(exe, folder, settings, one_core=True):
    prefix = ["taskset", "-c", "0"] if one_core and shutil.which("taskset") else []
    common = ["--set", "Output/Plots=false", "--set", "Output/Particle interval=0"]
    subprocess.run(prefix + [exe, "run", SCENE, "--output", folder] + common + settings,
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(os.path.join(folder, "summary.json")) as f:
        return json.load(f)


def accelerance(folder):
    with open(os.path.join(folder, "accelerance.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    return [float(r["frequency_Hz"]) for r in rows], [float(r["center_mag_m_s2_N"]) for r in rows]


def peaks(f, h, low, high):
    """Local maxima of h in [low, high], refined by a parabola through three bins."""
    found = []
    for k in range(1, len(h) - 1):
        if low <= f[k] <= high and h[k] > h[k - 1] and h[k] > h[k + 1]:
            l, c, r = h[k - 1], h[k], h[k + 1]
            found.append(f[k] + 0.5 * (l - r) / (l - 2 * c + r) * (f[1] - f[0]))
    return found


def compare(reference, other, band):
    f, a = reference
    _, b = other
    terms = [(20 * math.log10(y / x)) ** 2 for fk, x, y in zip(f, a, b) if 20 <= fk <= band]
    rms = math.sqrt(sum(terms) / len(terms))
    worst = 0.0
    theirs = peaks(f, b, 20, band * 1.02)
    for p in peaks(f, a, 20, band):
        near = [q for q in theirs if abs(q / p - 1) < 0.02]
        worst = max(worst, min(abs(q / p - 1) for q in near) if near else 1.0)
    return rms, worst


def split(s):
    """plate, coupling, DEM (s), and of the coupling the part in the plate's own calls
    (locate, surface, surface_patches; the rest is the DEM reading the patches it holds)."""
    t = s["timings_s"]
    return t["plate"], t["coupling"], t["dem"], t.get("coupling_plate_calls", t["coupling"])


def cutoff_table(a):
    band = 1000
    bare = ["--set", "Particles/Count=0", "--set", "Simulation/End time=2",
            "--set", f"Simulation/Frequency band={band}"]
    reference = os.path.join(a.output, "bare_fem")
    run(a.graindamp, reference, bare + ["--set", "Backend/Type=fem"], one_core=False)
    rows = []
    for factor in a.cutoffs:
        folder = os.path.join(a.output, f"bare_modal_{factor}")
        s = run(a.graindamp, folder, bare + ["--set", "Backend/Type=modal",
                                             "--set", f"Backend/Modal/Cutoff factor={factor}"])
        rms, worst = compare(accelerance(reference), accelerance(folder), band)
        coupled = run(a.graindamp, os.path.join(a.output, f"paper_modal_{factor}"),
                      ["--set", "Backend/Type=modal", "--set", f"Backend/Modal/Cutoff factor={factor}",
                       "--set", f"Simulation/End time={a.end}"])
        plate, coupling, dem, _ = split(coupled)
        rows.append({"cutoff_factor": factor, "modes": s["modal_modes"],
                     "basis_coupled": coupled["modal_basis_size"], "dB_rms": rms,
                     "worst_peak_frequency": worst,
                     "wall_s": coupled["wall_time_s"] + coupled["settle_wall_time_s"],
                     "plate_share_of_dem": (plate + coupling) / dem})
    print("\nCut-off table, 1 kHz band (bare plate against fem on the same mesh; the paper's "
          "scene for the time):")
    print("| cut-off factor | modes | basis with particles | dB RMS | worst peak frequency | "
          "wall s | plate share of DEM |")
    print("|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['cutoff_factor']} | {r['modes']} | {r['basis_coupled']} | {r['dB_rms']:.4f} | "
              f"{100 * r['worst_peak_frequency']:.4f} % | {r['wall_s']:.2f} | "
              f"{r['plate_share_of_dem']:.2f} |")
    return rows


def speed(a):
    results = {}
    for band in a.bands:
        band = int(band)
        backends = ["fdtd", "modal"] + (["fem"] if band in [int(b) for b in a.fem_bands] else [])
        times = {b: [] for b in backends}
        last, splits = {}, {}
        for k in range(a.repeat):
            for b in backends:
                if b == "fem" and k > 0:
                    continue  # once: it takes minutes
                s = run(a.graindamp, os.path.join(a.output, f"speed_{b}_{band}"),
                        ["--set", f"Backend/Type={b}", "--set", f"Simulation/Frequency band={band}",
                         "--set", f"Simulation/End time={a.end}"])
                times[b].append(s["wall_time_s"] + s["settle_wall_time_s"])
                splits.setdefault(b, []).append(split(s))
                last[b] = s
        results[band] = {}
        print(f"\nPaper's scene, {band} Hz band, settling 0.3 s + {a.end} s, one core "
              f"(medians of {a.repeat}; fem once):")
        print("| backend | wall s | vs fdtd | plate s | coupling s (in the plate's calls) | DEM s | "
              "(plate + coupling) / DEM | (plate + its calls) / DEM | basis / grid |")
        print("|---|---|---|---|---|---|---|---|---|")
        for b in backends:
            median = statistics.median(times[b])
            # Each part's median over the repeats, and the median of the runs' shares.
            plate, coupling, dem, calls = (statistics.median(x[i] for x in splits[b]) for i in range(4))
            share = statistics.median((x[0] + x[1]) / x[2] for x in splits[b])
            share_calls = statistics.median((x[0] + x[3]) / x[2] for x in splits[b])
            size = last[b].get("modal_basis_size", last[b].get("fem_dofs", last[b].get("grid_points")))
            results[band][b] = {"wall_s": median, "all_s": times[b], "plate_s": plate,
                                "coupling_s": coupling, "coupling_plate_calls_s": calls,
                                "dem_s": dem, "share": share, "share_plate_calls": share_calls,
                                "all_shares": [(x[0] + x[1]) / x[2] for x in splits[b]],
                                "size": size}
            print(f"| {b} | {median:.2f} | {median / statistics.median(times['fdtd']):.3f} | "
                  f"{plate:.2f} | {coupling:.2f} ({calls:.2f}) | {dem:.2f} | {share:.2f} | "
                  f"{share_calls:.2f} | {size} |")
    return results


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--graindamp", default=os.path.join(HERE, "..", "build", "graindamp"))
    p.add_argument("--end", type=float, default=0.5)
    p.add_argument("--bands", type=float, nargs="*", default=[1000, 5000])
    p.add_argument("--fem-bands", type=float, nargs="*", default=[1000])
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--cutoffs", type=float, nargs="*", default=[1.25, 1.5, 2, 3])
    p.add_argument("--output", default=os.path.join(HERE, "..", "results", "bench_modal"))
    a = p.parse_args()
    os.makedirs(a.output, exist_ok=True)
    report = {"cutoffs": cutoff_table(a) if a.cutoffs else [], "speed": speed(a)}
    with open(os.path.join(a.output, "bench_modal.json"), "w") as f:
        json.dump(report, f, indent=2)


if __name__ == "__main__":
    main()
