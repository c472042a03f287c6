"""`modal`'s two ways of reading its contact points (Backend/Modal/Shape evaluation, see
modal/entry_shapes.h), timed against each other on beds that cover more and more of the
plate, and the choice `auto` makes checked against the faster of the two.

The scene is validation/scenes/large_bed.prm (steel spheres of 2 mm on the paper's plate,
band 1 kHz: a source of 1849 nodes, a basis of 497 vectors) with --counts spheres, settled
for --settle s and run for --end s, on --threads threads. For each count the two settings
run --repeat times, alternating; the figure is the median over the repeats of the plate's
and the coupling's time per plate step after settling (summary.json's timings), the part
the setting changes. The choice of `auto` (summary.json's modal_shape_evaluation) must not
be slower than the other setting by more than --slack (the machine's noise), else the
script exits with status 1.

usage: python3 validation/bench_shape_evaluation.py [--graindamp build/graindamp]
       [--counts 200 1000 4000 20000] [--settle 0.004] [--end 0.001] [--repeat 2]
       [--threads 2] [--slack 0.15] [--output results/bench_shape_evaluation]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SCENE = os.path.join(HERE, "scenes", "large_bed.prm")
SETTINGS = ["cached rows", "nodal fields"]


def run(options, folder, count, setting):
    settings = [f"Particles/Count={count}", f"Simulation/Settling time={options.settle}",
                f"Simulation/End time={options.end}", f"Backend/Modal/Shape evaluation={setting}",
                "Output/Plots=false", "Output/Particle interval=0"]
    command = [options.graindamp, "run", SCENE, "--output", folder,
               "--threads", str(options.threads)]
    for s in settings:
        command += ["--set", s]
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(os.path.join(folder, "summary.json")) as f:
        return json.load(f)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--graindamp", default="build/graindamp")
    parser.add_argument("--counts", type=int, nargs="+", default=[200, 1000, 4000, 20000])
    parser.add_argument("--settle", type=float, default=0.004)
    parser.add_argument("--end", type=float, default=0.001)
    parser.add_argument("--repeat", type=int, default=2)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--slack", type=float, default=0.15)
    parser.add_argument("--output", default="results/bench_shape_evaluation")
    options = parser.parse_args()
    os.makedirs(options.output, exist_ok=True)

    rows, failed = [], False
    print(f"{'spheres':>8} {'points':>7} {'cached rows us/step':>20} {'nodal fields us/step':>21} "
          f"{'auto':>13}  verdict")
    for count in options.counts:
        times = {s: [] for s in SETTINGS}
        points = 0
        for r in range(options.repeat):
            for setting in SETTINGS:
                folder = os.path.join(options.output, f"{count}_{setting.replace(' ', '_')}_{r}")
                summary = run(options, folder, count, setting)
                t = summary["timings_s"]
                times[setting].append(1e6 * (t["plate"] + t["coupling"]) / summary["steps"])
                points = summary["modal_shape_entries"]
        auto = run(options, os.path.join(options.output, f"{count}_auto"), count, "auto")
        chosen = auto["modal_shape_evaluation"]
        median = {s: statistics.median(v) for s, v in times.items()}
        other = SETTINGS[1 - SETTINGS.index(chosen)]
        ok = median[chosen] <= (1 + options.slack) * median[other]
        failed |= not ok
        print(f"{count:8d} {points:7d} {median['cached rows']:20.1f} {median['nodal fields']:21.1f} "
              f"{chosen:>13}  {'ok' if ok else 'SLOWER than ' + other}")
        rows.append({"spheres": count, "entries": points, "us_per_plate_step": median,
                     "auto": chosen, "ok": ok})
    with open(os.path.join(options.output, "bench_shape_evaluation.json"), "w") as f:
        json.dump(rows, f, indent=1)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
