"""The `claims` kind: the paper's five claims (validation/paper_claims.py) on each backend."""
import os
import shutil
import subprocess
import sys

from ..common import VALIDATION_FOLDER, read_json
from ..figures import Figure


def claims_case(runner, name, spec, mode, folder, result):
    """The paper's five claims (validation/paper_claims.py) on each backend: each claim a
    figure that holds (1) or not (0), and the largest energy balance error of its runs."""
    jobs = {}
    for backend in spec["backends"]:
        # A variant (spec["variants"]) is a backend with settings: modal on fem's mindlin.
        variant = spec.get("variants", {}).get(backend, {"backend": backend, "set": []})
        where = os.path.join(folder, backend)
        args = [sys.executable, os.path.join(VALIDATION_FOLDER, "paper_claims.py"),
                "--graindamp", runner.graindamp, "--backend", variant["backend"], "--output", where,
                "--jobs", "1"]
        for setting in variant["set"]:
            args += ["--set", setting]

        def job(a=args, w=where):
            os.makedirs(w, exist_ok=True)
            with open(os.path.join(w, "log.txt"), "w") as log:
                subprocess.run(a, stdout=log, stderr=subprocess.STDOUT)
            return w
        jobs[backend] = job
    runner.progress = f"{name}: the claims on {len(jobs)} backends"
    done = runner.parallel(jobs)
    rows = []
    for backend in spec["backends"]:
        report = read_json(os.path.join(done[backend], "paper_claims.json"))
        for k, c in enumerate(report["claims"]):
            result.add(f"{backend}_claim_{k + 1}",
                       Figure(1.0 if c["holds"] else 0.0, 1.0, "(1 = holds)", "min", c["claim"]))
            rows.append([backend, k + 1, c["claim"], "yes" if c["holds"] else "**no**", c["measured"]])
        worst = max(report["energy_balance_errors"].values())
        result.add(f"{backend}_worst_balance_error", Figure(worst, spec["balance_tolerance"], "", "max",
                                                            "the largest balance_error of the claims' 9 runs"))
        png = f"{name}_{backend}.png"
        shutil.copy(os.path.join(done[backend], "accelerance_by_force.png"), os.path.join(runner.output, png))
        result.plots.append(png)
    result.table("The paper's claims (0.5 s records, 80 particles at 20-200 N, none at 10-100 N)",
                 ["backend", "claim", "", "holds", "measured"], rows)
