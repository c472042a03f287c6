"""The speed-up of `graindamp ensemble` on 2 MPI ranks against one process, measured in one
run on the same machine (the ensembles issue's MPI target: at least 1.6 on 2 cores).

The paper's scene (validation/scenes/paper.prm, 80 particles, 100 N) as an ensemble of
--members members with its bare plate, once serially and once under `mpirun -np 2`, the
two alternating, --repeat times; the wall time of each command from its start to its end
(the plots off). Prints each run, the medians and their ratio, and checks that every
run's accelerance.csv is the same bytes. Writes bench_ensemble_mpi.json in the output
folder, and keeps the last two-rank ensemble there (ensemble-8/ for 8 members): the
ensemble of the closing note, with its plot.

usage: python3 validation/bench_ensemble_mpi.py [--graindamp build/graindamp]
       [--members 8] [--repeat 3] [--output results/bench_ensemble_mpi]
"""
import argparse
import json
import os
import shutil
import statistics
import subprocess
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SCENE = os.path.join(HERE, "scenes", "paper.prm")


def timed(command, env):
    start = time.perf_counter()
    result = subprocess.run(command, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            text=True)
    seconds = time.perf_counter() - start
    if result.returncode != 0:
        raise SystemExit(f"{' '.join(command)} failed ({result.returncode}):\n{result.stderr}")
    return seconds


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--graindamp", default=os.path.join(HERE, "..", "build", "graindamp"))
    p.add_argument("--members", type=int, default=8)
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--output", default="results/bench_ensemble_mpi")
    a = p.parse_args()
    mpirun = shutil.which("mpirun") or shutil.which("mpiexec")
    if not mpirun:
        raise SystemExit("no mpirun: install Debian's openmpi-bin (scripts/setup does)")
    os.makedirs(a.output, exist_ok=True)
    env = {**os.environ, "OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1"}
    args = ["ensemble", SCENE, "--members", str(a.members), "--set", "Output/Plots=false"]
    times = {"1 process": [], "2 ranks": []}
    curves = []
    for r in range(a.repeat):
        for label, prefix in (("1 process", []), ("2 ranks", [mpirun, "-np", "2"])):
            folder = os.path.join(a.output, f"run-{r + 1}-{label.replace(' ', '-')}")
            shutil.rmtree(folder, ignore_errors=True)
            seconds = timed(prefix + [a.graindamp] + args + ["--output", folder], env)
            times[label].append(seconds)
            with open(os.path.join(folder, "accelerance.csv"), "rb") as f:
                curves.append(f.read())
            print(f"run {r + 1}, {label}: {seconds:.1f} s", flush=True)
            keep = os.path.join(a.output, f"ensemble-{a.members}")
            if label == "2 ranks" and r == a.repeat - 1:
                shutil.rmtree(keep, ignore_errors=True)
                os.rename(folder, keep)
            else:
                shutil.rmtree(folder)
    medians = {label: statistics.median(t) for label, t in times.items()}
    speed_up = medians["1 process"] / medians["2 ranks"]
    identical = all(c == curves[0] for c in curves)
    print(f"median: 1 process {medians['1 process']:.1f} s, 2 ranks {medians['2 ranks']:.1f} s; "
          f"speed-up {speed_up:.2f} (target 1.6); accelerance.csv identical in every run: "
          f"{identical}")
    with open(os.path.join(a.output, "bench_ensemble_mpi.json"), "w") as f:
        json.dump({"members": a.members, "repeat": a.repeat, "wall_time_s": times,
                   "median_s": medians, "speed_up": speed_up, "target": 1.6,
                   "accelerance_identical": identical, "cores": os.cpu_count()}, f, indent=2)
    return 0 if identical and speed_up >= 1.6 else 1


if __name__ == "__main__":
    raise SystemExit(main())
