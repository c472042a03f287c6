"""Backend/Type = auto's wall-time prediction, checked against measured runs.

For each of three scenes unlike each other (the paper's acrylic plate with 80 lead spheres
at 1 kHz and 0.5 %; a bare steel plate at 1.5 kHz and 0.03 % for 10 ms; a stiffly sprung
aluminium plate with 100 lead shot at 8 kHz and 3 %):
  1. `graindamp run` with Backend/Type = auto: the candidates' predictions
     (summary.json's backend_choice) and the chosen one's measured wall time;
  2. each other candidate named explicitly at the same target, measured alike, unless its
     prediction is above --cap seconds (then listed as not run).
The measured wall time is summary.json's set-up, settling and run (setup_wall_time_s +
settle_wall_time_s + wall_time_s): from the plate's construction (auto's forecasts
included) to the last step. Every run starts from an empty mode cache, as the predictions
assume. It fails (exit status 1) if a measured time is outside [1/2, 2] of its prediction,
or if the chosen backend measured more than twice the fastest measured.

usage: python3 validation/bench_wall_prediction.py [--graindamp build/graindamp]
           [--output /tmp/wall_prediction] [--cap 120] [--only SCENE]
"""
import argparse
import json
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SCENES = {
    "paper": (os.path.join(HERE, "scenes", "paper.prm"),
              ["Simulation/Accuracy=0.005", "Backend/FEM/Theory=kirchhoff", "Output/Plots=false"]),
    "steel_impulse": (os.path.join(HERE, "scenes", "prediction", "steel_impulse.prm"), []),
    "aluminium_shot": (os.path.join(HERE, "scenes", "prediction", "aluminium_shot.prm"), []),
}


def run(graindamp, scene, sets, backend, folder):
    shutil.rmtree(folder, ignore_errors=True)
    cache = folder + "-cache"
    shutil.rmtree(cache, ignore_errors=True)
    env = dict(os.environ, XDG_CACHE_HOME=cache)
    command = [graindamp, "run", scene, "--output", folder, "--set", f"Backend/Type={backend}"]
    for s in sets:
        command += ["--set", s]
    done = subprocess.run(command, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                          text=True)
    if done.returncode != 0:
        raise SystemExit(f"{scene} on {backend} failed ({done.returncode}): {done.stderr[-600:]}")
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    measured = (summary["setup_wall_time_s"] + summary["settle_wall_time_s"] +
                summary["wall_time_s"])
    return summary, measured


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--graindamp", default=os.path.join(HERE, "..", "build", "graindamp"))
    parser.add_argument("--output", default="/tmp/wall_prediction")
    parser.add_argument("--cap", type=float, default=120)
    parser.add_argument("--only", choices=sorted(SCENES))
    a = parser.parse_args()
    failures, table = [], []
    for name, (scene, sets) in SCENES.items():
        if a.only and name != a.only:
            continue
        summary, measured = run(a.graindamp, scene, sets, "auto",
                                os.path.join(a.output, name, "auto"))
        choice = summary["backend_choice"]
        times = {}
        for c in choice["candidates"]:
            if "refused" in c:
                table.append((name, c["backend"], None, None, "refused: " + c["refused"]))
                continue
            predicted = c["predicted_wall_time_s"]
            if c["backend"] == choice["chosen"]:
                got, note = measured, "chosen"
            elif predicted > a.cap:
                table.append((name, c["backend"], predicted, None, f"not run (above {a.cap} s)"))
                continue
            else:
                _, got = run(a.graindamp, scene, sets, c["backend"],
                             os.path.join(a.output, name, c["backend"]))
                note = ""
            times[c["backend"]] = got
            ratio = got / predicted
            if not 0.5 <= ratio <= 2:
                failures.append(f"{name} on {c['backend']}: measured {got:.2f} s, predicted "
                                f"{predicted:.2f} s (ratio {ratio:.2f})")
            table.append((name, c["backend"], predicted, got, note))
        fastest = min(times.values())
        if times[choice["chosen"]] > 2 * fastest:
            failures.append(f"{name}: the chosen {choice['chosen']} measured "
                            f"{times[choice['chosen']]:.2f} s, the fastest {fastest:.2f} s")
        print(f"{name}: {choice['reason']}", flush=True)
    print("\n| scene | backend | predicted s | measured s | measured / predicted | |")
    print("|---|---|---|---|---|---|")
    for name, backend, predicted, got, note in table:
        p = f"{predicted:.2f}" if predicted is not None else ""
        g = f"{got:.2f}" if got is not None else ""
        r = f"{got / predicted:.2f}" if predicted and got else ""
        print(f"| {name} | {backend} | {p} | {g} | {r} | {note} |")
    if failures:
        print("\nFAILED:\n  " + "\n  ".join(failures))
        return 1
    print("\nevery measured wall time within a factor 2 of its prediction")
    return 0


if __name__ == "__main__":
    sys.exit(main())
