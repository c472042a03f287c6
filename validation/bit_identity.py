#!/usr/bin/env python3
"""The paper's scene on every backend, its outputs fingerprinted to the bit: a refactoring
that changes nothing for a user leaves every fingerprint as it was, and so does the number
of threads a run uses.

    validation/bit_identity.py --graindamp build/graindamp --write BASELINE.json
    ... change the code, build ...
    validation/bit_identity.py --graindamp build/graindamp --against BASELINE.json
    validation/bit_identity.py --graindamp build/graindamp --threads 1 2 3

With --threads, every backend runs once per count, and every count's fingerprints must be
the first count's (exit 1 if not); --scene and --set choose another scene and settings.

Each backend (fdtd, fem, modal, rigid) runs validation/scenes/paper.prm for a short record
(Simulation/End time 0.05 s after the scene's settling, the particles' records every 5 ms).
The fingerprint of a run is the SHA-256 of timeseries.csv, accelerance.csv and
particles.csv, and of summary.json's physical figures: everything but the clock (wall
times, timings, the estimate made before the run and the warnings that quote it) and the
run's own folder. --against prints every fingerprint that differs and exits 1.
"""

import argparse
import hashlib
import json
import os
import subprocess
import sys
import tempfile

BACKENDS = ["fdtd", "fem", "modal", "rigid"]
FILES = ["timeseries.csv", "accelerance.csv", "particles.csv"]
# summary.json's keys that are not physics: the clock, and what quotes it or the folder.
CLOCK_KEYS = {"wall_time_s", "settle_wall_time_s", "setup_wall_time_s", "steps_per_second", "threads",
              "fem_assembly_time_s", "fem_factorisation_time_s", "modal_mode_solve_s",
              "modal_augmentation_s", "timings_s", "estimate", "warnings",
              "checkpoints", "results", "output"}
SETTINGS = {"Simulation/End time": "0.05", "Output/Plots": "false",
            "Output/Particle interval": "0.005", "Backend/Modal/Cache": "none"}


def physical(summary):
    """summary.json without the clock's keys, at any depth."""
    if isinstance(summary, dict):
        return {k: physical(v) for k, v in summary.items() if k not in CLOCK_KEYS}
    if isinstance(summary, list):
        return [physical(v) for v in summary]
    return summary


def sha256_of_file(path):
    digest = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def fingerprint(graindamp, scene, backend, folder, threads=None, settings=()):
    args = [graindamp, "run", scene, "--set", f"Backend/Type={backend}", "--output", folder]
    for key, value in SETTINGS.items():
        args += ["--set", f"{key}={value}"]
    for setting in settings:
        args += ["--set", setting]
    if threads is not None:
        args += ["--threads", str(threads)]
    status = subprocess.run(args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if status.returncode != 0:
        sys.exit(f"bit_identity: {backend} exited with {status.returncode}:\n{status.stderr[-1500:]}")
    prints = {name: sha256_of_file(os.path.join(folder, name)) for name in FILES
              if os.path.exists(os.path.join(folder, name))}
    with open(os.path.join(folder, "summary.json")) as f:
        summary = physical(json.load(f))
    prints["summary.json (physical figures)"] = hashlib.sha256(
        json.dumps(summary, sort_keys=True).encode()).hexdigest()
    return prints


def compare(prints, baseline, name_of_baseline):
    """Prints every fingerprint of `prints` that differs from `baseline`'s; their count."""
    differ = [(b, name) for b, files in prints.items() for name, digest in files.items()
              if baseline.get(b, {}).get(name) != digest]
    for b, name in differ:
        print(f"bit_identity: {b}: {name} differs from {name_of_baseline}")
    same = sum(len(p) for p in prints.values()) - len(differ)
    print(f"bit_identity: {same} of {same + len(differ)} fingerprints as in {name_of_baseline}")
    return len(differ)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--graindamp", required=True)
    what = parser.add_mutually_exclusive_group()
    what.add_argument("--write", metavar="BASELINE.json")
    what.add_argument("--against", metavar="BASELINE.json")
    parser.add_argument("--backends", nargs="+", default=BACKENDS)
    parser.add_argument("--threads", nargs="+", type=int, metavar="N",
                        help="run at each thread count; all must agree")
    parser.add_argument("--scene", help="default: validation/scenes/paper.prm")
    parser.add_argument("--set", action="append", default=[], metavar="Section/Name=value")
    options = parser.parse_args()
    if not (options.write or options.against or options.threads):
        parser.error("one of --write, --against or --threads")
    scene = options.scene or os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                          "scenes", "paper.prm")
    counts = options.threads or [None]
    with tempfile.TemporaryDirectory(prefix="graindamp-bits-") as scratch:
        runs = {n: {b: fingerprint(options.graindamp, scene, b,
                                   os.path.join(scratch, f"{b}-{n}"), n, options.set)
                    for b in options.backends}
                for n in counts}
    prints = runs[counts[0]]
    if options.write:
        with open(options.write, "w") as f:
            json.dump(prints, f, indent=1, sort_keys=True)
        print(f"bit_identity: {sum(len(p) for p in prints.values())} fingerprints of "
              f"{len(prints)} backends written to {options.write}")
    differ = 0
    for n in counts[1:]:
        print(f"bit_identity: {n} threads against {counts[0]}:")
        differ += compare(runs[n], prints, f"the run on {counts[0]} thread(s)")
    if options.against:
        with open(options.against) as f:
            differ += compare(prints, json.load(f), options.against)
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
