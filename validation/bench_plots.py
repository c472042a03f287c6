"""The memory and time of a run's plots at a long run length.

Runs the paper's scene for --end-time seconds (default 10: a million rows of timeseries.csv
at its 10 us sample interval) on `modal`, the fastest backend, and measures:
  - the command's peak resident memory: the largest of graindamp and the plot script it
    starts (getrusage of the children), beside the run's own estimate (summary.json);
  - the plot script alone on that folder: its wall time and peak memory.
It fails (exit status 1) if the command's peak exceeds --memory-mb (300) or the plots take
longer than --plot-seconds (10).

usage: python3 validation/bench_plots.py [--graindamp build/graindamp] [--end-time 10]
           [--output /tmp/bench_plots]
"""
import argparse
import json
import os
import resource
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def peak_of_children_MB():
    return resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--graindamp", default=os.path.join(ROOT, "build", "graindamp"))
    p.add_argument("--end-time", type=float, default=10)
    p.add_argument("--output", default="/tmp/bench_plots")
    p.add_argument("--memory-mb", type=float, default=300)
    p.add_argument("--plot-seconds", type=float, default=10)
    a = p.parse_args()
    shutil.rmtree(a.output, ignore_errors=True)
    run = os.path.join(a.output, "run")
    start = time.monotonic()
    subprocess.run([a.graindamp, "run", os.path.join(HERE, "scenes", "paper.prm"),
                    "--set", "Backend/Type=modal", "--set", f"Simulation/End time={a.end_time}",
                    "--set", "Output/Particle interval=0", "--output", run],
                   check=True, stdout=subprocess.DEVNULL)
    command_s = time.monotonic() - start
    command_MB = peak_of_children_MB()
    summary = json.load(open(os.path.join(run, "summary.json")))
    rows = sum(1 for _ in open(os.path.join(run, "timeseries.csv"))) - 1
    # The plot script alone, in a process of its own, measured by time(1).
    script = os.path.join(ROOT, "src", "io", "plot_results.py")
    start = time.monotonic()
    plot = subprocess.run(["/usr/bin/time", "-f", "%M", sys.executable, script, run, "bench"],
                          check=True, capture_output=True, text=True)
    plot_s = time.monotonic() - start
    plot_MB = float(plot.stderr.strip().splitlines()[-1]) / 1024
    print(f"paper scene on modal, {a.end_time:g} s: {rows} rows of timeseries.csv")
    print(f"  the command (run and plots): {command_s:.1f} s, peak {command_MB:.0f} MB "
          f"(the run's estimate {summary['estimate']['memory_B'] / 1e6:.0f} MB)")
    print(f"  the plots alone: {plot_s:.2f} s, peak {plot_MB:.0f} MB")
    failed = []
    if command_MB > a.memory_mb:
        failed.append(f"the command peaked at {command_MB:.0f} MB, above {a.memory_mb:g} MB")
    if plot_s > a.plot_seconds:
        failed.append(f"the plots took {plot_s:.1f} s, above {a.plot_seconds:g} s")
    for f in failed:
        print("bench_plots: " + f, file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
