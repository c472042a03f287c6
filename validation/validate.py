"""The cross-method validation suite behind `graindamp validate`.

Runs the cases in validation/cases/ (one JSON file each: a scene, the backends and
resolutions to run it on, what it is compared with, and the tolerances), and writes into
the output folder:
  report.md        the tables and the plots, case by case, after a table of every figure;
  *.png            the plots;
  validation.json  every figure under its case: {"value", "tolerance", "holds"} (and the
                   unit and what the tolerance bounds).
A progress line on stderr says which case runs and how long is left. The exit status is
0 when every tolerance holds, 1 when one does not (each failing figure is printed with
its margin), 2 for bad input.

The figures are graindamp's own: mode frequencies from `graindamp modes` (and the modal
backend's kept modes from its summary.json), accelerance differences from
`graindamp compare` (src/io/spectral_metrics.h: one definition of dB RMS and of the peaks),
energy balances from each run's summary.json. The independent reference is the
Rayleigh-Ritz solver of validation/ritz (it shares no code with the backends).

usage (through the graindamp executable, which passes --graindamp and --ritz):
  graindamp validate [--quick | --full] [--only CASE...] [--output DIR] [--cases DIR]
                     [--jobs N]
"""
import argparse
import concurrent.futures
import json
import math
import os
import shutil
import subprocess
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.text  # noqa: E402
import matplotlib.transforms  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))


class InputProblem(Exception):
    """Bad input to the suite: exit status 2."""


# ----------------------------------------------------------------------------- figures

class Figure:
    """A value with its tolerance. sense 'max': value <= tolerance holds; 'min': >=."""

    def __init__(self, value, tolerance, unit="", sense="max", note=""):
        self.value, self.tolerance, self.unit, self.sense, self.note = (
            value, tolerance, unit, sense, note)

    @property
    def holds(self):
        if self.value is None or not math.isfinite(self.value):
            return False
        return self.value <= self.tolerance if self.sense == "max" else self.value >= self.tolerance

    def margin(self):
        """How far beyond the tolerance a failing value is, as text."""
        if self.value is None or not math.isfinite(self.value):
            return "no finite value"
        excess = self.value - self.tolerance if self.sense == "max" else self.tolerance - self.value
        ratio = abs(self.value / self.tolerance) if self.tolerance else float("inf")
        return f"{excess:.3g} {self.unit} beyond (value/tolerance = {ratio:.3g})".replace("  ", " ")

    def shown(self, number):
        """A value or tolerance as the report gives it: a dimensionless figure (a relative error,
        a fraction) in percent, everything else in its unit."""
        if self.unit:
            return f"{number:.4g} {self.unit}"
        return f"{100 * number:.4g} %"

    def json(self):
        return {"value": self.value, "tolerance": self.tolerance, "holds": self.holds,
                "unit": self.unit, "bound": "at most" if self.sense == "max" else "at least",
                **({"note": self.note} if self.note else {})}


class CaseResult:
    def __init__(self, name, spec):
        self.name, self.title = name, spec.get("title", name)
        self.description = spec.get("description", "")
        self.figures, self.sections, self.plots = {}, [], []
        self.wall_s = 0.0

    def add(self, key, figure):
        self.figures[key] = figure

    def table(self, heading, header, rows):
        lines = [f"**{heading}**", "", "| " + " | ".join(header) + " |",
                 "|" + "---|" * len(header)]
        lines += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
        self.sections.append("\n".join(lines))


# ------------------------------------------------------------------------------ running

class Runner:
    """Runs graindamp and the Ritz reference, several at once, with a progress line."""

    def __init__(self, graindamp, ritz, output, jobs):
        self.graindamp, self.ritz, self.output, self.jobs = graindamp, ritz, output, jobs
        self.progress = ""
        self.case_index = self.case_count = 0
        self.started = time.monotonic()
        self.predicted_total_s = 0.0

    def say(self, text):
        elapsed = time.monotonic() - self.started
        line = (f"[{self.case_index}/{self.case_count}] {text}; {elapsed:5.0f} s elapsed, "
                f"about {max(self.predicted_total_s - elapsed, 0):.0f} s left")
        if sys.stderr.isatty():
            sys.stderr.write("\r" + line[:150].ljust(150))
        else:
            sys.stderr.write(line + "\n")
        sys.stderr.flush()

    def graindamp_command(self, args, folder, allowed=(0,)):
        """graindamp ARGS --output FOLDER; its output in FOLDER/log.txt. Returns the status."""
        os.makedirs(folder, exist_ok=True)
        with open(os.path.join(folder, "log.txt"), "w") as log:
            status = subprocess.run([self.graindamp] + args + ["--output", folder],
                                    stdout=log, stderr=subprocess.STDOUT).returncode
        if status not in allowed:
            with open(os.path.join(folder, "log.txt")) as log:
                tail = log.read()[-1500:]
            raise RuntimeError(f"graindamp {' '.join(args[:2])} exited with {status} "
                               f"(in {folder}):\n{tail}")
        return status

    def job(self, args, folder):
        """A job for parallel(): graindamp ARGS into FOLDER, returning FOLDER."""
        return lambda: (self.graindamp_command(args, folder), folder)[1]

    def parallel(self, jobs):
        """Runs the callables in jobs (label -> callable) on self.jobs workers."""
        results, done = {}, 0
        with concurrent.futures.ThreadPoolExecutor(self.jobs) as pool:
            futures = {pool.submit(f): label for label, f in jobs.items()}
            for future in concurrent.futures.as_completed(futures):
                done += 1
                results[futures[future]] = future.result()
                self.say(f"{self.progress}: {done} of {len(jobs)} runs done")
        return results


def settings(overrides):
    args = []
    for key, value in overrides.items():
        args += ["--set", f"{key}={value}"]
    return args


def read_json(path):
    with open(path) as f:
        return json.load(f)


def scene_of(spec):
    """The case's scene file: its path is relative to the case file's folder."""
    return os.path.normpath(os.path.join(spec["_folder"], spec["scene"]))


def save_plot(runner, result, fig, name):
    """Writes fig as NAME.png into the output folder and lists it under the case."""
    fig.tight_layout()
    png = f"{name}.png"
    fig.savefig(os.path.join(runner.output, png), dpi=110)
    plt.close(fig)
    result.plots.append(png)


def mode_solve_args(scene, backend, count, overrides):
    """The run that gives a backend's mode frequencies (mode_frequencies reads them): the
    modes command on a discretised plate, a moment's bare run on modal (its summary lists
    the modes it keeps)."""
    if backend == "modal":
        return ["run", scene] + settings({**overrides, "Backend/Type": "modal", "Particles/Count": "0",
                                          "Simulation/End time": "0.001", "Output/Plots": "false"})
    return ["modes", scene, "--backend", backend, "--count", str(count)] + settings(
        {**overrides, "Output/Plots": "false"})


def mode_frequencies(backend, folder):
    """The frequencies (Hz), lowest first, of a mode_solve_args run in folder."""
    if backend == "modal":
        return read_json(os.path.join(folder, "summary.json"))["modal_kept_frequencies_Hz"]
    with open(os.path.join(folder, "modes.csv")) as f:
        return [float(line.split(",")[1]) for line in f.readlines()[1:]]


def plate_of(runner, scene, overrides, folder):
    """The scene's plate parameters (SI), as graindamp parses them."""
    runner.graindamp_command(["parameters", scene, "--json"] + settings(overrides), folder)
    p = read_json(os.path.join(folder, "parameters.json"))["Plate"]
    value = lambda name: float(p[name]["value"])  # noqa: E731
    return {"a": value("Length x"), "b": value("Length y"), "h": value("Thickness"),
            "E": value("Young's modulus"), "rho": value("Density"), "nu": value("Poisson's ratio"),
            "k": value("Corner spring stiffness")}


def lambda_to_Hz(plate, lam):
    """f = lambda / (2 pi a^2) sqrt(D / rho h), a the side along x."""
    D = plate["E"] * plate["h"] ** 3 / (12 * (1 - plate["nu"] ** 2))
    return lam / (2 * math.pi * plate["a"] ** 2) * math.sqrt(D / (plate["rho"] * plate["h"]))


def ritz_frequencies(runner, plate, count, terms):
    """The Ritz reference's converged estimates (Hz) and their last relative changes, all
    count modes, rigid ones first, and its convergence table (the N columns, the rows)."""
    out = subprocess.run(
        [runner.ritz, "--lx", str(plate["a"]), "--ly", str(plate["b"]), "--h", str(plate["h"]),
         "--E", str(plate["E"]), "--rho", str(plate["rho"]), "--nu", str(plate["nu"]),
         "--k", str(plate["k"]), "--count", str(count), "--terms", str(terms)],
        check=True, capture_output=True, text=True).stdout
    rows = [line.split() for line in out.splitlines() if line and not line.startswith("#")]
    header = [line for line in out.splitlines() if line.startswith("# mode")][0].split()[2:-2]
    table = (header, [[float(x) for x in r[1:-2]] for r in rows])
    return [float(r[-2]) for r in rows], [float(r[-1]) for r in rows], table


# ------------------------------------------------------------------------ the case kinds

def modes_case(runner, name, spec, mode, folder, result):
    """Mode frequencies on each backend and resolution against a published list or the
    Ritz reference; the figure per backend: the worst relative error over the compared
    modes at the backend's default resolution (the other resolutions show convergence)."""
    scene = scene_of(spec)
    base = spec.get("set", {})
    plate = plate_of(runner, scene, base, os.path.join(folder, "parameters"))
    skip, count = spec.get("rigid_modes", 3), spec["compare_modes"]
    ref = spec["reference"]
    if "lambda" in ref:
        reference = [lambda_to_Hz(plate, lam) for lam in ref["lambda"]][:count]
        source = ref["source"]
    elif "frequencies_Hz" in ref:
        reference, source = ref["frequencies_Hz"][:count], ref["source"]
    else:
        ritz, change, (header, table) = ritz_frequencies(runner, plate, skip + count,
                                                         ref.get("ritz_terms", 20))
        reference, source = ritz[skip:skip + count], (
            f"Rayleigh-Ritz, {ref.get('ritz_terms', 20)} Legendre terms per direction "
            f"(largest relative change from the terms before: "
            f"{max(abs(c) for c in change[skip:skip + count]):.1e})")
        result.table("The Rayleigh-Ritz reference's own convergence (Hz; N Legendre polynomials "
                     "per direction: the spaces are nested, so each row decreases to its limit)",
                     ["mode"] + header, [[k + 1] + [f"{v:.5f}" for v in row]
                                         for k, row in enumerate(table) if skip <= k < skip + count])
    if len(reference) < count:
        raise InputProblem(f"case {name}: the reference has {len(reference)} modes, "
                           f"compare_modes asks for {count}")

    jobs = {}
    for backend, b in spec["backends"].items():
        for point in b["points"][mode] if isinstance(b["points"], dict) else b["points"]:
            label = f"{backend} {point['label']}"
            where = os.path.join(folder, label.replace(" ", "_").replace("/", "-"))
            args = mode_solve_args(scene, backend, skip + count + 2, {**base, **point.get("set", {})})
            jobs[(backend, point["label"])] = runner.job(args, where)
    runner.progress = f"{name}: {len(jobs)} mode solves"
    done = runner.parallel(jobs)

    rows, curves = [], {}
    for (backend, label), where in sorted(done.items(), key=lambda kv: list(jobs).index(kv[0])):
        freqs = mode_frequencies(backend, where)
        summary = read_json(os.path.join(where, "summary.json"))
        size = (f"{summary['modal_basis_size']} basis vectors" if backend == "modal"
                else f"{summary['dofs']} dofs")
        elastic = freqs[skip:skip + count]
        if len(elastic) < count:
            raise RuntimeError(f"case {name}: {backend} {label} gave {len(freqs)} modes")
        errors = [e / r - 1 for e, r in zip(elastic, reference)]
        worst = max(abs(e) for e in errors)
        curves[(backend, label)] = errors
        default = label == spec["backends"][backend].get("default")
        rows.append([backend, label + (" (default)" if default else ""), size,
                     f"{100 * worst:.3f} %"] + [f"{e:.4f}" for e in elastic[:6]])
        if default:
            result.add(f"{backend}_worst_frequency_error",
                       Figure(worst, spec["tolerance"][backend], "", "max",
                              f"modes {skip + 1}-{skip + count} against {source}"))
    result.table(f"Frequencies (Hz) of the first elastic modes; reference: {source}",
                 ["backend", "resolution", "size", f"worst error (modes 1-{count})"]
                 + [f"mode {k + 1}" for k in range(6)],
                 [["reference", "", "", ""] + [f"{r:.4f}" for r in reference[:6]]] + rows)
    for figure in spec.get("extra_figures", []):
        # A figure on one mode of one backend's default: e.g. the corner-supported limit.
        backend, k = figure["backend"], figure["mode"]
        label = spec["backends"][backend]["default"]
        freq = mode_frequencies(backend, done[(backend, label)])[skip + k - 1]
        target = lambda_to_Hz(plate, figure["lambda"])
        result.add(figure["key"], Figure(abs(freq / target - 1), figure["tolerance"], "", "max",
                                         figure["note"]))
        result.table(figure["note"], ["backend", "mode", "frequency Hz", "target Hz", "error"],
                     [[backend, k, f"{freq:.4f}", f"{target:.4f}",
                       f"{100 * (freq / target - 1):.3f} %"]])

    fig, ax = plt.subplots(figsize=(7, 4))
    style = {"fdtd": ("o", "-"), "fem": ("s", "-"), "modal": ("x", "--")}
    for (backend, label), errors in curves.items():
        marker, line = style.get(backend, ("o", "-"))
        ax.semilogy(range(1, count + 1), [max(abs(e), 1e-7) for e in errors], marker=marker,
                    ls=line, ms=4, lw=0.8, label=f"{backend} {label}")
    ax.set_xlabel("mode" if skip == 0 else f"elastic mode (after {skip} rigid)")
    ax.set_ylabel("|relative frequency error|")
    ax.set_title(f"{result.title}\nreference: {source}"[:200], fontsize=8)
    ax.grid(True, which="both", lw=0.3)
    ax.legend(fontsize=7)
    save_plot(runner, result, fig, name)


def accelerance_case(runner, name, spec, mode, folder, result):
    """One scene's accelerance on each backend against a reference run (graindamp compare):
    dB RMS over the band, the worst peak frequency error and level difference; and each
    run's energy balance."""
    scene = scene_of(spec)
    base = {**spec.get("set", {}), **spec.get(mode, {}).get("set", {}), "Output/Plots": "false"}
    runs = {"reference": spec["reference"]}
    runs.update({k: v for k, v in spec["backends"].items()})
    jobs = {}
    for label, over in runs.items():
        where = os.path.join(folder, label)
        args = ["run", scene] + settings({**base, **over})
        jobs[label] = runner.job(args, where)
    runner.progress = f"{name}: {len(jobs)} runs"
    runner.parallel(jobs)
    rows = []
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for label in runs:
        summary = read_json(os.path.join(folder, label, "summary.json"))
        balance = summary["energy"]["balance_error"]
        result.add(f"{label}_balance_error", Figure(balance, spec["balance_tolerance"], "", "max",
                                                    "the run's energy balance_error"))
        curve = read_curve(os.path.join(folder, label, "accelerance.csv"), spec.get("sensor", "center"))
        # From ten bins up: below, a log axis draws the few bins as straight segments.
        lowest = max(20.0, 10 * (curve[0][1] - curve[0][0])) if len(curve[0]) > 1 else 0
        drawn = [(f, db) for f, db in zip(*curve) if f >= lowest]
        ax.semilogx([d[0] for d in drawn], [d[1] for d in drawn], lw=0.8,
                    ls="-" if label == "reference" else "--", label=f"{label} ({summary['backend']})")
        if label == "reference":
            continue
        out = os.path.join(folder, label, "comparison")
        runner.graindamp_command(["compare", os.path.join(folder, "reference"),
                                  os.path.join(folder, label), "--no-plots"], out)
        c = read_json(os.path.join(out, "comparison.json"))
        t = spec["tolerance"]
        t = {k: v[label] if isinstance(v, dict) else v for k, v in t.items()}
        uniform = shifted_db_rms(runner, os.path.join(folder, "reference"), t["peak_frequency"],
                                 os.path.join(folder, label))
        result.add(f"{label}_db_rms", Figure(c["db_rms"], t["db_rms"], "dB"))
        result.add(f"{label}_worst_peak_frequency_error",
                   Figure(c["worst_peak_frequency_error"], t["peak_frequency"]))
        result.add(f"{label}_worst_peak_level_dB",
                   Figure(c["worst_peak_level_difference_dB"], t["peak_level_dB"], "dB"))
        result.add(f"{label}_unmatched_peaks", Figure(c["unmatched_peaks"], 0, "peaks"))
        rows.append([label, summary["backend"], f"{c['db_rms']:.3f}", c["bins"],
                     f"{100 * c['worst_peak_frequency_error']:.3f} %",
                     f"{c['worst_peak_level_difference_dB']:.3f}", c["unmatched_peaks"],
                     f"{uniform:.3f}",
                     f"{summary['wall_time_s']:.1f}", f"{balance:.1e}"])
        peaks = [[f"{p['reference_frequency_Hz']:.2f}", f"{p['reference_level_dB']:.2f}",
                  "-" if p["other_frequency_Hz"] is None else f"{p['other_frequency_Hz']:.2f}",
                  "-" if p["other_level_dB"] is None else f"{p['other_level_dB']:.2f}"]
                 for p in c["peaks"]]
        result.table(f"{label}: peaks against the reference", ["reference Hz", "dB", f"{label} Hz", "dB"], peaks)
    result.sections.insert(0, "")
    result.table(f"Against the reference ({spec['reference_label']}), over "
                 f"[20 Hz, band], bins where |F| > 0.1 max |F|",
                 ["run", "backend", "dB RMS", "bins", "worst peak frequency", "worst peak level dB",
                  "unmatched peaks", "dB RMS of a uniform shift by the peak tolerance",
                  "wall s", "balance error"], rows)
    result.sections.insert(0, result.sections.pop())
    ax.set_xlim(20, 1.05 * read_json(os.path.join(folder, "reference", "summary.json"))["frequency_band_Hz"])
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel("accelerance (dB re 1 (m/s²)/N)")
    ax.set_title(result.title, fontsize=9)
    ax.grid(True, which="both", lw=0.3)
    ax.legend(fontsize=7)
    save_plot(runner, result, fig, name)


def shifted_db_rms(runner, reference, error, folder):
    """The dB RMS between the reference's accelerance and itself with every frequency
    scaled by 1 + error: what a backend whose frequencies all err by the peak tolerance
    would score. Antiresonances make this far larger than the error suggests."""
    with open(os.path.join(reference, "accelerance.csv")) as f:
        rows = [line.strip().split(",") for line in f]
    shifted = os.path.join(folder, "reference_shifted.csv")
    with open(shifted, "w") as f:
        f.write(",".join(rows[0]) + "\n")
        for r in rows[1:]:
            f.write(",".join([repr(float(r[0]) * (1 + error))] + r[1:]) + "\n")
    out = os.path.join(folder, "shifted_comparison")
    runner.graindamp_command(["compare", reference, shifted, "--no-plots"], out)
    return read_json(os.path.join(out, "comparison.json"))["db_rms"]


COUPLED_FIGURES = {"peak_frequency_Hz": ("(1,1) peak", "Hz"), "peak_level_dB": ("(1,1) level", "dB"),
                   "dissipated_particles_J": ("particles' dissipation", "J"),
                   "peak_acceleration_m_s2": ("peak |a| (band-limited)", "m/s²"),
                   "rms_acceleration_m_s2": ("RMS a, first 50 ms (band-limited)", "m/s²")}


def deviation_name(figure):
    """A coupled figure's name as a deviation from the ensemble's mean: peak_frequency_Hz ->
    peak_frequency_deviation_Hz (the unit stays last)."""
    for unit in ("_Hz", "_dB", "_J", "_m_s2"):
        if figure.endswith(unit):
            return figure[: -len(unit)] + "_deviation" + unit
    return figure + "_deviation"


def student_t_quantile(p, dof):
    """The p-quantile of Student's t with `dof` degrees of freedom (p > 0.5): the density
    integrated by Simpson's rule from 0, the bound found by bisection (no SciPy here)."""
    c = math.exp(math.lgamma((dof + 1) / 2) - math.lgamma(dof / 2)) / math.sqrt(dof * math.pi)
    density = lambda t: c * (1 + t * t / dof) ** (-(dof + 1) / 2)  # noqa: E731

    def cdf(x, n=2000):
        h = x / n
        s = density(0) + density(x) + sum((4 if i % 2 else 2) * density(i * h) for i in range(1, n))
        return 0.5 + s * h / 3

    low, high = 0.0, 1.0
    while cdf(high) < p:
        high *= 2
    for _ in range(60):
        mid = 0.5 * (low + high)
        low, high = (mid, high) if cdf(mid) < p else (low, mid)
    return 0.5 * (low + high)


def prediction_factor(members, coverage):
    """How many of an ensemble's standard deviations from its mean one more arrangement may
    lie at the given two-sided coverage: Student's prediction interval, t_{n-1} sqrt(1 + 1/n).
    With a handful of members their standard deviation is itself uncertain (3 members: its
    estimate is below half the true one 1 time in 9), which 3 sd alone would not allow for."""
    return student_t_quantile(0.5 + coverage / 2, members - 1) * math.sqrt(1 + 1 / members)


def coupled_case(runner, name, spec, mode, folder, result):
    """The scene with its particles on each backend at several hammer forces. Trajectories
    diverge between methods, so the figures compared are those of `graindamp ensemble`: the
    (1,1) peak's frequency and level, the particles' dissipation, the peak and RMS
    acceleration. Each backend's run (seed 1) against an ensemble of random arrangements on
    one backend: it holds if it lies within k standard deviations of the ensemble's mean plus
    the plate models' own difference: a floor (the bare-plate tolerances of the peak) and the
    difference of the same figure between the backend and the ensemble's on the bare plate."""
    m = spec[mode]
    scene = scene_of(spec)
    base = {**spec.get("set", {}), **m.get("set", {}), "Output/Plots": "false",
            "Output/Particle interval": "0"}
    # The reference: the ensemble backend with its own settings (a converged resolution),
    # keyed None; each backend under test at its defaults.
    ensemble_backend, members = spec["ensemble_backend"], m["members"]
    reference = {**spec.get("ensemble_set", {}), "Backend/Type": ensemble_backend}
    described = ensemble_backend + "".join(f", {key.split('/')[-1]} {value}"
                                           for key, value in spec.get("ensemble_set", {}).items())
    jobs = {}
    for backend in [None] + m["backends"]:
        # The bare plate on each: the plate models' own difference in each figure.
        own = reference if backend is None else {"Backend/Type": backend}
        args = ["ensemble", scene, "--members", "1", "--peak-band", spec["peak_band"]] + settings(
            {**base, "Particles/Count": "0", **own})
        jobs[("bare", backend)] = runner.job(args, os.path.join(folder, f"bare_{backend or 'reference'}"))
    for force in m["forces"]:
        over = {**base, "Excitation/Peak force": force}
        for backend in [None] + m["backends"]:
            label = f"ensemble_{force}N" if backend is None else f"{backend}_{force}N"
            own = reference if backend is None else {"Backend/Type": backend}
            args = ["ensemble", scene, "--members", str(members if backend is None else 1),
                    "--peak-band", spec["peak_band"], "--no-bare-plate"] + settings({**over, **own})
            jobs[(backend, force)] = runner.job(args, os.path.join(folder, label))
    runner.progress = f"{name}: {len(jobs)} ensembles"
    done = runner.parallel(jobs)
    k, floors = prediction_factor(members, spec["coverage"]), spec["floor"]
    bare = {b: read_json(os.path.join(done[("bare", b)], "ensemble.json"))["figures"]
            for b in [None] + m["backends"]}
    result.table("The bare plate on each backend (the floor's second part: the difference from "
                 f"the reference, {described})", ["backend"] + [t for t, _ in COUPLED_FIGURES.values()],
                 [[b or described] + [f"{bare[b][f]['mean']:.4g}" for f in COUPLED_FIGURES] for b in bare])
    for force in m["forces"]:
        ens = read_json(os.path.join(done[(None, force)], "ensemble.json"))["figures"]
        rows = [[f"{described}, {members} arrangements"] +
                [f"{ens[f]['mean']:.4g} ± {ens[f]['standard_deviation']:.2g}" for f in COUPLED_FIGURES]]
        worst_balance = max(ens["balance_error"]["members"])
        for backend in m["backends"]:
            one = read_json(os.path.join(done[(backend, force)], "ensemble.json"))["figures"]
            rows.append([backend] + [f"{one[f]['mean']:.4g}" for f in COUPLED_FIGURES])
            worst_balance = max(worst_balance, one["balance_error"]["mean"])
            for f, (title, unit) in COUPLED_FIGURES.items():
                mean, sigma = ens[f]["mean"], ens[f]["standard_deviation"]
                floor = floors[f][backend] if isinstance(floors[f], dict) else floors[f]
                floor = (floor if unit == "dB" else floor * abs(mean))
                plate = abs(bare[backend][f]["mean"] - bare[None][f]["mean"])
                tolerance = k * sigma + floor + plate
                result.add(f"{backend}_{force}N_{deviation_name(f)}",
                           Figure(abs(one[f]["mean"] - mean), tolerance, unit, "max",
                                  f"|{title} - ensemble mean|; tolerance {k:.2f} sd ({sigma:.3g}) + "
                                  f"floor ({floor:.3g}) + bare-plate difference ({plate:.3g})"))
        result.add(f"{force}N_balance_error", Figure(worst_balance, spec["balance_tolerance"], "", "max",
                                                     "the largest balance_error of the force's runs"))
        result.table(f"{force} N: seed 1 on each backend against the ensemble (mean ± sd)",
                     ["run"] + [t for t, _ in COUPLED_FIGURES.values()], rows)
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.8))
    for ax, f in zip(axes, ["peak_frequency_Hz", "peak_level_dB"]):
        ens = [read_json(os.path.join(done[(None, F)], "ensemble.json"))["figures"][f] for F in m["forces"]]
        ax.errorbar(m["forces"], [e["mean"] for e in ens], yerr=[k * e["standard_deviation"] for e in ens],
                    fmt="o", capsize=4, label=f"{described}: mean ± {k:.2f} sd")
        for backend in m["backends"]:
            ax.plot(m["forces"], [read_json(os.path.join(done[(backend, F)], "ensemble.json"))
                                  ["figures"][f]["mean"] for F in m["forces"]], "x", ms=8, label=backend)
        # The error bars inside the axes, with a margin.
        low = min(e["mean"] - k * e["standard_deviation"] for e in ens)
        high = max(e["mean"] + k * e["standard_deviation"] for e in ens)
        for backend in m["backends"]:
            for F in m["forces"]:
                v = read_json(os.path.join(done[(backend, F)], "ensemble.json"))["figures"][f]["mean"]
                low, high = min(low, v), max(high, v)
        pad = 0.08 * (high - low) if high > low else 0.05 * abs(high) + 1e-12
        ax.set_ylim(low - pad, high + pad)
        ax.margins(x=0.12)
        ax.set_xlabel("hammer peak force (N)")
        ax.set_ylabel(COUPLED_FIGURES[f][0] + f" ({COUPLED_FIGURES[f][1]})")
        ax.grid(True, lw=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(result.title, fontsize=9)
    save_plot(runner, result, fig, name)


def trade_case(runner, name, spec, mode, folder, result):
    """The speed/accuracy trade: each backend's resolution knobs swept; for each point the
    wall time of the bare plate's run and its errors against converged references: (a) the
    worst of the first modes against the Rayleigh-Ritz solver, (b) the bare accelerance's dB
    RMS against the finest fem, (c) with particles (at most 3 points per backend) the (1,1)
    peak's frequency and level against the finest fem with particles."""
    scene = scene_of(spec)
    m = spec[mode]
    base = {**spec.get("set", {}), **m.get("set", {}), "Output/Plots": "false", "Output/Particle interval": "0"}
    bare = {**base, **spec["bare_set"], "Particles/Count": "0"}
    loaded = {**base, **spec["coupled_set"]}
    plate = plate_of(runner, scene, base, os.path.join(folder, "parameters"))
    skip, count = 3, spec["compare_modes"]
    ritz, _, _ = ritz_frequencies(runner, plate, skip + count, 20)
    reference_modes = ritz[skip:skip + count]
    jobs = {}

    def add(key, args, where):
        jobs[key] = runner.job(args, os.path.join(folder, where))

    add(("reference", "bare"), ["run", scene] + settings({**bare, **spec["reference"]}), "reference_bare")
    coupled = m.get("coupled", False)
    if coupled:
        add(("reference", "coupled"), ["ensemble", scene, "--members", "1", "--peak-band", spec["peak_band"]]
            + settings({**loaded, **spec["reference"]}), "reference_coupled")
    points = []
    for backend, b in spec["backends"].items():
        for p in b["points"][mode]:
            label = f"{backend} {p['label']}"
            tag = label.replace(" ", "_").replace("/", "-").replace("×", "x")
            over = {"Backend/Type": backend, **p.get("set", {})}
            points.append((backend, p["label"], label == f"{backend} {b['default']}", p.get("coupled", False) and coupled,
                           over == spec["reference"]))
            add((label, "bare"), ["run", scene] + settings({**bare, **over}), tag + "_bare")
            add((label, "modes"), mode_solve_args(scene, backend, skip + count + 2, {**bare, **p.get("set", {})}),
                tag + "_modes")
            if points[-1][3]:
                add((label, "coupled"), ["ensemble", scene, "--members", "1", "--peak-band", spec["peak_band"]]
                    + settings({**loaded, **over}), tag + "_coupled")
    runner.progress = f"{name}: {len(jobs)} runs"
    done = runner.parallel(jobs)
    ref_bare = done[("reference", "bare")]
    ref_coupled = read_json(os.path.join(done[("reference", "coupled")], "ensemble.json"))["figures"] if coupled else None
    rows, table = [], []
    for backend, label, default, with_particles, is_reference in points:
        key = f"{backend} {label}"
        where = done[(key, "bare")]
        s = read_json(os.path.join(where, "summary.json"))
        wall = s["wall_time_s"]
        w_modes = done[(key, "modes")]
        elastic = mode_frequencies(backend, w_modes)[skip:skip + count]
        mode_error = max(abs(e / r - 1) for e, r in zip(elastic, reference_modes)) if len(elastic) == count else float("nan")
        out = os.path.join(where, "comparison")
        runner.graindamp_command(["compare", ref_bare, where, "--no-plots"], out)
        db_rms = read_json(os.path.join(out, "comparison.json"))["db_rms"]
        row = {"backend": backend, "label": label, "default": default, "reference": is_reference, "wall_s": wall,
               "mode_error": mode_error, "db_rms": db_rms, "coupled_wall_s": None,
               "peak_frequency_error": None, "peak_level_dB": None}
        if with_particles:
            c = read_json(os.path.join(done[(key, "coupled")], "ensemble.json"))["figures"]
            row["coupled_wall_s"] = c["wall_time_s"]["mean"]
            row["peak_frequency_error"] = abs(c["peak_frequency_Hz"]["mean"] / ref_coupled["peak_frequency_Hz"]["mean"] - 1)
            row["peak_level_dB"] = abs(c["peak_level_dB"]["mean"] - ref_coupled["peak_level_dB"]["mean"])
        rows.append(row)
        fmt = lambda v, f: "-" if v is None else f.format(v)  # noqa: E731
        table.append([backend, label + (" (default)" if default else "") + (" (the reference)" if is_reference else ""),
                      f"{wall:.2f}",
                      f"{100 * mode_error:.3f} %", f"{db_rms:.3f}", fmt(row["coupled_wall_s"], "{:.1f}"),
                      fmt(row["peak_frequency_error"] and 100 * row["peak_frequency_error"], "{:.3f} %"),
                      fmt(row["peak_level_dB"], "{:.2f}")])
        if default:
            result.add(f"{backend}_default_mode_error", Figure(mode_error, spec["tolerance"]["mode_error"][backend]))
            result.add(f"{backend}_default_db_rms", Figure(db_rms, spec["tolerance"]["db_rms"][backend], "dB"))
    result.table(f"Each point: the bare plate's run ({bare.get('Simulation/End time', '')} s recorded, wall time of "
                 "its steps) and its errors; with particles (80 at 100 N, seed 1) the (1,1) peak against "
                 f"{spec['reference_label']} with particles",
                 ["backend", "point", "bare wall s", f"worst of modes 1-{count} vs Ritz", "dB RMS vs reference",
                  "coupled wall s", "(1,1) frequency error", "(1,1) level dB"], table)
    result.sections.append(recommendation(rows, spec))
    with open(os.path.join(runner.output, f"{name}.json"), "w") as f:
        json.dump(rows, f, indent=1)
    pareto_plot(runner, name, result, rows, coupled)


def pareto_plot(runner, name, result, rows, coupled):
    """Error against wall time, log axes: every point of a backend as a marker, its Pareto
    front (no faster point is as accurate) as a line, the defaults as stars. The reference
    run is left out of the panels it is the reference of."""
    panels = [("wall_s", "mode_error", "worst relative error, first 20 modes (vs Ritz)", False),
              ("wall_s", "db_rms", "bare accelerance, dB RMS (vs fem Q4)", True)]
    if coupled:
        panels.append(("coupled_wall_s", "peak_frequency_error",
                       "(1,1) peak frequency error, 80 particles at 100 N (vs fem Q4)", True))
    fig, axes = plt.subplots(1, len(panels), figsize=(5.2 * len(panels), 4.2))
    colours = {"fdtd": "C0", "fem": "C1", "modal": "C2"}
    for ax, (x, y, title, skip_reference) in zip(axes, panels):
        labels = []
        for backend, colour in colours.items():
            pts = sorted([(r[x], r[y], r["default"], r["label"]) for r in rows
                          if r["backend"] == backend and r[x] is not None and r[y] is not None
                          and not (skip_reference and r["reference"])], key=lambda p: p[0])
            if not pts:
                continue
            ax.loglog([p[0] for p in pts], [max(p[1], 1e-6) for p in pts], "o", color=colour, ms=4,
                      label=backend)
            front, best = [], float("inf")
            for p in pts:
                if p[1] < best:
                    front.append(p)
                    best = p[1]
            ax.loglog([p[0] for p in front], [max(p[1], 1e-6) for p in front], "-", color=colour, lw=1)
            for p in pts:
                labels.append((p[0], max(p[1], 1e-6), p[3]))
                if p[2]:
                    ax.plot(p[0], max(p[1], 1e-6), "*", color=colour, ms=13, mec="k")
        ax.plot([], [], "*", color="0.6", ms=11, mec="k", label="defaults")
        place_labels(ax, labels)
        ax.set_xlabel("wall time of the run's steps (s)" + (", with particles" if x == "coupled_wall_s" else ", bare plate"))
        ax.set_title(title, fontsize=8)
        ax.grid(True, which="both", lw=0.3)
        ax.legend(fontsize=7)
    fig.suptitle("Speed against accuracy: lines join each backend's Pareto front, ★ the defaults", fontsize=10)
    save_plot(runner, result, fig, name)


def place_labels(ax, labels):
    """Annotates each (x, y, text) of ax without overlap: the first free place among offsets
    next to the point (right, left, above, below), then further up or down with a leader
    line, as a cluster of points of nearly one cost and error needs (modal's cut-offs). A
    place is free when its box, in display coordinates, meets no label placed before, no
    marker and stays inside the axes."""
    fig = ax.figure
    ax.autoscale_view()
    fig.tight_layout()  # the axes where save_plot leaves them: offsets are in points
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    inside = ax.get_window_extent(renderer)
    markers = [ax.transData.transform((x, y)) for x, y, _ in labels]
    taken = [matplotlib.transforms.Bbox.from_extents(m[0] - 4, m[1] - 4, m[0] + 4, m[1] + 4)
             for m in markers]
    near = [(4, 3, "left"), (-4, 3, "right"), (4, -9, "left"), (-4, -9, "right")]
    far = [(side * 10, dy, "left" if side > 0 else "right") for k in range(2, 12)
           for dy in (9 * k, -9 * k) for side in (1, -1)]
    for x, y, text in sorted(labels, key=lambda l: (l[0], l[1])):
        for i, (dx, dy, ha) in enumerate(near + far):
            leader = {"arrowstyle": "-", "lw": 0.5, "color": "0.35"} if i >= len(near) else None
            note = ax.annotate(text, (x, y), xytext=(dx, dy), textcoords="offset points",
                               fontsize=6, ha=ha, arrowprops=leader)
            note.update_positions(renderer)
            box = matplotlib.text.Text.get_window_extent(note, renderer)  # the text alone
            fits = (box.x0 >= inside.x0 and box.x1 <= inside.x1 and box.y0 >= inside.y0
                    and box.y1 <= inside.y1 and not any(box.overlaps(t) for t in taken))
            if fits or i == len(near) + len(far) - 1:
                taken.append(box)
                break
            note.remove()


def recommendation(rows, spec):
    """Which backend and resolution to use: for each accuracy level, the fastest point that
    reaches it, from the measured rows."""
    lines = ["**Recommendation (from the points above)**", ""]
    for target in spec["recommendation_targets_dB"]:
        ok = [r for r in rows if r["db_rms"] <= target and not r.get("reference")]
        if ok:
            best = min(ok, key=lambda r: r["wall_s"])
            lines.append(f"- bare-plate accelerance within {target} dB RMS: `{best['backend']}` "
                         f"{best['label']} ({best['wall_s']:.2f} s, {best['db_rms']:.3f} dB)")
        else:
            lines.append(f"- within {target} dB RMS: no point reached it")
    with_particles = [r for r in rows if r["peak_frequency_error"] is not None and not r.get("reference")]
    if with_particles:
        best = min(with_particles, key=lambda r: r["peak_frequency_error"] + 1e-3 * r["coupled_wall_s"])
        fastest = min(with_particles, key=lambda r: r["coupled_wall_s"])
        lines.append(f"- with particles, the fastest point: `{fastest['backend']}` {fastest['label']} "
                     f"({fastest['coupled_wall_s']:.1f} s, (1,1) within {100 * fastest['peak_frequency_error']:.2f} %); "
                     f"the most accurate for its time: `{best['backend']}` {best['label']}")
    lines += ["", spec.get("advice", "")]
    return "\n".join(lines)


def claims_case(runner, name, spec, mode, folder, result):
    """The paper's five claims (validation/paper_claims.py) on each backend: each claim a
    figure that holds (1) or not (0), and the largest energy balance error of its runs."""
    jobs = {}
    for backend in spec["backends"]:
        where = os.path.join(folder, backend)
        args = [sys.executable, os.path.join(HERE, "paper_claims.py"), "--graindamp", runner.graindamp,
                "--backend", backend, "--output", where, "--jobs", "1"]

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
            result.add(f"{backend}_claim_{k + 1}", Figure(1.0 if c["holds"] else 0.0, 1.0, "(1 = holds)", "min", c["claim"]))
            rows.append([backend, k + 1, c["claim"], "yes" if c["holds"] else "**no**", c["measured"]])
        worst = max(report["energy_balance_errors"].values())
        result.add(f"{backend}_worst_balance_error", Figure(worst, spec["balance_tolerance"], "", "max",
                                                            "the largest balance_error of the claims' 9 runs"))
        png = f"{name}_{backend}.png"
        shutil.copy(os.path.join(done[backend], "accelerance_by_force.png"), os.path.join(runner.output, png))
        result.plots.append(png)
    result.table("The paper's claims (0.5 s records, 80 particles at 20-200 N, none at 10-100 N)",
                 ["backend", "claim", "", "holds", "measured"], rows)


def resting_sphere_case(runner, name, spec, mode, folder, result):
    """A heavy sphere resting on the plate, gently excited: linear about its rest, so the
    plate with a mass on the Hertz spring linearised at the sphere's weight,
    k = 3/2 W / delta_0 with delta_0 = (3 W / (4 E* sqrt(R)))^(2/3), and the sphere as a
    rigid body on its tangential spring, rocking under its weight, is its model; the
    Rayleigh-Ritz solver gives that model's accelerance (validation/ritz/ritz_response.h),
    and each backend's run is compared with it by `graindamp compare`. Each run's coupling
    defect is held against the energy it dissipated."""
    scene = scene_of(spec)
    os.makedirs(folder, exist_ok=True)
    csv = os.path.join(folder, "sphere.csv")
    x, y, r = spec["sphere"]["x_m"], spec["sphere"]["y_m"], spec["sphere"]["radius_m"]
    plate = plate_of(runner, scene, spec.get("set", {}), os.path.join(folder, "parameters"))
    p = read_json(os.path.join(folder, "parameters", "parameters.json"))
    value = lambda section, key: float(p[section][key]["value"])  # noqa: E731
    with open(csv, "w") as f:
        f.write(f"x_m,y_m,z_m\n{x},{y},{plate['h'] / 2 + r * 1.005}\n")
    base = {**spec.get("set", {}), "Particles/Count": "1", "Particles/Radius": str(r),
            "Particles/Arrangement": csv, "Output/Plots": "false", "Output/Particle interval": "0"}
    rho, E, nu = value("Particles", "Density"), value("Particles", "Young's modulus"), value("Particles", "Poisson's ratio")
    g = value("Simulation", "Gravity")
    m = rho * 4 / 3 * math.pi * r ** 3
    e_star = 1 / ((1 - nu ** 2) / E + (1 - plate["nu"] ** 2) / plate["E"])
    delta0 = (3 * m * g / (4 * e_star * math.sqrt(r))) ** (2 / 3)
    k = 1.5 * m * g / delta0
    # Its tangential spring (Mindlin, 8 G* sqrt(R delta_0)), rotary inertia, weight and lever
    # about its contact point: the rocking and sliding modes the DEM's contact moves.
    g_sphere, g_plate = value("Particles", "Shear modulus"), plate["E"] / (2 * (1 + plate["nu"]))
    g_star = 1 / ((2 - nu) / g_sphere + (2 - plate["nu"]) / g_plate)
    k_t = 8 * g_star * math.sqrt(r * delta0)
    rocking = f"{0.4 * m * r ** 2},{k_t},{m * g},{r - delta0}"
    sensor = [float(v) for v in spec["sensor"].split(",")]
    hammer = [float(spec["set"]["Excitation/Position x"]), float(spec["set"]["Excitation/Position y"])]
    band = value("Simulation", "Frequency band")
    record = float(spec["set"]["Simulation/End time"])
    ritz_folder = os.path.join(folder, "ritz")
    os.makedirs(ritz_folder, exist_ok=True)
    ritz_accelerance = os.path.join(os.path.dirname(runner.ritz), "ritz_accelerance")
    with open(os.path.join(ritz_folder, "accelerance.csv"), "w") as out, \
            open(os.path.join(ritz_folder, "log.txt"), "w") as log:
        subprocess.run([ritz_accelerance, "--lx", str(plate["a"]), "--ly", str(plate["b"]), "--h", str(plate["h"]),
                        "--E", str(plate["E"]), "--rho", str(plate["rho"]), "--nu", str(plate["nu"]),
                        "--k", str(plate["k"]), "--mu", str(value("Plate", "Mass damping")),
                        "--xi", str(value("Plate", "Stiffness damping")),
                        "--cd", str(value("Plate", "Corner spring damping")),
                        "--oscillator", f"{x},{y},{m},{k},{rocking}", "--sensor", f"{sensor[0]},{sensor[1]}",
                        "--hammer", f"{hammer[0]},{hammer[1]}", "--df", str(1 / record), "--fmax", str(band)],
                       stdout=out, stderr=log, check=True)
    jobs = {}
    for backend in spec["backends"]:
        args = ["run", scene] + settings({**base, "Backend/Type": backend, "Sensors/Points": f"s:{spec['sensor']}"})
        jobs[backend] = runner.job(args, os.path.join(folder, backend))
    runner.progress = f"{name}: {len(jobs)} runs"
    done = runner.parallel(jobs)
    rows = []
    for backend in spec["backends"]:
        where = done[backend]
        summary = read_json(os.path.join(where, "summary.json"))
        out = os.path.join(where, "comparison")
        runner.graindamp_command(["compare", ritz_folder, where, "--curve", "s", "--no-plots",
                                  "--band", f"20:{band}"], out)
        c = read_json(os.path.join(out, "comparison.json"))
        result.add(f"{backend}_worst_peak_frequency_error",
                   Figure(c["worst_peak_frequency_error"], spec["tolerance"][backend], "", "max",
                          "every prominent peak against the Ritz model's"))
        result.add(f"{backend}_unmatched_peaks", Figure(c["unmatched_peaks"], 0, "peaks"))
        result.add(f"{backend}_balance_error", Figure(summary["energy"]["balance_error"], spec["balance_tolerance"]))
        energy = summary["energy"]
        defect = abs(energy["coupling_defect_J"]) / max(energy["dissipated_J"], 1e-300)
        result.add(f"{backend}_defect_over_dissipated",
                   Figure(defect, spec.get("defect_over_dissipated_tolerance", 1e-3), "", "max",
                          "|coupling defect| against the energy the run dissipated"))
        overlap = summary["contacts"]["max_overlap_m"] / delta0
        result.add(f"{backend}_overlap_over_static", Figure(abs(overlap - 1), 0.01, "", "max",
                                                           "the largest overlap against delta_0: linear"))
        rows.append([backend, f"{100 * c['worst_peak_frequency_error']:.3f} %", c["unmatched_peaks"],
                     " ".join(f"{q['reference_frequency_Hz']:.2f}/{q['other_frequency_Hz']:.2f}" for q in c["peaks"]
                              if q["other_frequency_Hz"] is not None), f"{overlap:.4f}",
                     f"{energy['coupling_defect_J']:.2e}", f"{energy['dissipated_J']:.2e}", f"{defect:.1e}",
                     f"{summary['wall_time_s']:.1f}"])
    result.table(f"Against the Ritz model (m = {1000 * m:.1f} g on k = {k:.4g} N/m, k_t = {k_t:.4g} N/m, "
                 f"delta_0 = {1e6 * delta0:.3f} µm; "
                 "bases of 24 and 28 Legendre terms, extrapolated as N^-2)",
                 ["backend", "worst peak frequency", "unmatched", "peaks Hz (Ritz / backend)",
                  "largest overlap / delta_0", "coupling defect J", "dissipated J", "defect / dissipated",
                  "wall s"], rows)


def peak_in(summary, sensor, band):
    """The strongest peak of a run's summary.json at `sensor` within band (low, high) Hz."""
    peaks = [q for q in summary["peaks"][sensor] if band[0] <= q["frequency_Hz"] <= band[1]]
    return max(peaks, key=lambda q: q["level_dB"]) if peaks else None


def run_slug(run_name):
    """A run's name as a folder name: "auto at 0.5 %" -> "auto_at_0.5_pc"."""
    return run_name.replace(" ", "_").replace("%", "pc")


def mean_and_scatter(values):
    """The mean of a run's members, and their relative standard deviation (0 for one)."""
    mean = sum(values) / len(values)
    if len(values) < 2:
        return mean, 0.0
    variance = sum((v - mean) ** 2 for v in values) / (len(values) - 1)
    return mean, math.sqrt(variance) / abs(mean)


def promise_figures(folders, sensor, band):
    """A run's members (one folder each): the means of the (1,1) peak's frequency, the
    hammer's input energy and the particles' dissipation, each with its relative scatter
    over the members, and the mean wall time."""
    summaries = [read_json(os.path.join(f, "summary.json")) for f in folders]
    peaks = [peak_in(one, sensor, band) for one in summaries]
    columns = {"peak_Hz": [q["frequency_Hz"] if q else float("nan") for q in peaks],
               "input_J": [one["energy"]["input_J"] for one in summaries],
               "dissipated_particles_J": [one["energy"]["dissipated_particles_J"] for one in summaries]}
    figures = {key: mean_and_scatter(values) for key, values in columns.items()}
    figures["wall_s"] = mean_and_scatter([one["wall_time_s"] for one in summaries])
    figures["backend"] = summaries[0]["backend"]
    return figures


def promise_case(runner, name, spec, mode, folder, result):
    """What Simulation/Accuracy (and Backend/Type = auto) promise on a coupled scene: the
    (1,1) peak's frequency within the target, the input energy and the particles'
    dissipation within energy_multiple times it, against a converged reference of the same
    scene. Each scene is run on the reference, on auto at each target and on each backend at
    its defaults (held against auto's default target), each as the mean over the scene's
    `members` arrangements (Particles/Seed 1, 2, ...): a bed that the blows rearrange
    scatters from arrangement to arrangement, and the promise is on the plate's share. The
    scatter is measured on the scene itself, by the `scatter_run` over `scatter_members`
    arrangements, and a deviation of two means of M members holds within the promise plus
    two of its standard errors, 2 s sqrt(2 / M), s that scatter."""
    base = {**spec.get("set", {}), "Output/Plots": "false", "Output/Particle interval": "0"}
    scene, sensor, band = scene_of(spec), spec["sensor"], spec["peak_band"]
    runs = [("reference", spec["reference"])] + list(spec["runs"].items())
    members = {scene_name: spec["members"].get(scene_name, 1) for scene_name in spec["scenes"]}

    def count(scene_name, run_name):
        extra = spec["scatter_members"] if run_name == spec["scatter_run"] else 0
        return max(members[scene_name], extra)

    jobs = {}
    for scene_name, scene_set in spec["scenes"].items():
        for run_name, run_set in runs:
            for seed in range(1, count(scene_name, run_name) + 1):
                args = ["run", scene] + settings({**base, **scene_set, **run_set, "Particles/Seed": seed})
                jobs[(scene_name, run_name, seed)] = runner.job(
                    args, os.path.join(folder, scene_name, run_slug(run_name), f"seed-{seed}"))
    runner.progress = f"{name}: {len(jobs)} runs"
    done = runner.parallel(jobs)
    multiple = spec["energy_multiple"]
    quantities = [("peak_Hz", "peak_frequency", "the (1,1) peak's frequency", 1),
                  ("input_J", "input_energy", "the hammer's input energy", multiple),
                  ("dissipated_particles_J", "particle_dissipation", "the particles' dissipation", multiple)]
    for scene_name in spec["scenes"]:
        m = members[scene_name]

        def figures_of(run_name, how_many):
            return promise_figures([done[(scene_name, run_name, seed)] for seed in range(1, how_many + 1)],
                                   sensor, band)

        ref = figures_of("reference", m)
        scatter = figures_of(spec["scatter_run"], spec["scatter_members"])
        allowance = {key: 2 * scatter[key][1] * math.sqrt(2 / m) for key, *_ in quantities}

        def row(run_name, one, deviations):
            return [run_name, one["backend"], f"{one['peak_Hz'][0]:.3f}", f"{1e3 * one['input_J'][0]:.4f}",
                    f"{1e3 * one['dissipated_particles_J'][0]:.4f}"] + deviations + [f"{one['wall_s'][0]:.0f}"]

        rows = [row("reference", ref, ["", "", ""])]
        for run_name, target in spec["targets"].items():
            one = figures_of(run_name, m)
            key = f"{scene_name}_{run_slug(run_name).replace('.', '_')}"
            deviations = []
            for quantity, label, words, factor in quantities:
                deviation = abs(one[quantity][0] / ref[quantity][0] - 1)
                result.add(f"{key}_{label}_deviation_fraction",
                           Figure(deviation, factor * target + allowance[quantity], "", "max",
                                  f"{words}, the mean of {m}, against the reference's: "
                                  f"{factor:g} x the target {100 * target:g} % plus two standard errors "
                                  f"of the arrangement's scatter ({100 * allowance[quantity]:.2f} %)"))
                deviations.append(f"{100 * deviation:.2f} %")
            rows.append(row(run_name, one, deviations))
        result.table(f"{scene_name}: {spec['scene_notes'][scene_name]}; means of {m} arrangement"
                     f"{'s' if m > 1 else ''}; over {spec['scatter_members']} arrangements ({spec['scatter_run']}) "
                     f"the (1,1) peak scatters by {100 * scatter['peak_Hz'][1]:.2f} %, the input by "
                     f"{100 * scatter['input_J'][1]:.2f} %, the particles' dissipation by "
                     f"{100 * scatter['dissipated_particles_J'][1]:.2f} % (relative standard deviations)",
                     ["run", "backend", "(1,1) Hz", "input mJ", "particles' dissipation mJ",
                      "(1,1) deviation", "input deviation", "dissipation deviation", "wall s"], rows)


def coupling_defects(spec, folder, result):
    """Every coupled run of a case: its coupling defect as a fraction of the energy that moved
    (summary.json's coupling_defect_fraction; a run above its limit, 1 %, ends 'coupling
    unstable'), the worst a figure of the case and all in a table."""
    rows = []
    for root, _, files in sorted(os.walk(folder)):
        if "summary.json" not in files:
            continue
        energy = read_json(os.path.join(root, "summary.json")).get("energy", {})
        if "coupling_defect_fraction" in energy:
            rows.append([os.path.relpath(root, folder), energy["coupling_defect_fraction"],
                         energy["coupling_defect_J"], energy["input_J"]])
    if not rows:
        return
    tolerance = spec.get("coupling_defect_fraction_tolerance", 0.01)
    result.add("worst_coupling_defect_fraction",
               Figure(max(r[1] for r in rows), tolerance, "", "max",
                      "the largest |coupling defect| / (input + largest stored change) of the case's runs"))
    result.table("Every run's coupling defect (fraction of the energy that moved)",
                 ["run", "defect fraction", "defect J", "input J"],
                 [[r[0], f"{r[1]:.2e}", f"{r[2]:.3e}", f"{r[3]:.3e}"] for r in rows])


def read_curve(path, sensor):
    with open(path) as f:
        rows = [line.strip().split(",") for line in f]
    k = rows[0].index(f"{sensor}_dB")
    pairs = [(float(r[0]), float(r[k])) for r in rows[1:] if float(r[0]) > 0]
    return [p[0] for p in pairs], [p[1] for p in pairs]


KINDS = {"modes": modes_case, "accelerance": accelerance_case, "coupled": coupled_case,
         "trade": trade_case, "claims": claims_case, "resting_sphere": resting_sphere_case,
         "promise": promise_case}


# ------------------------------------------------------------------------------- report

def describe(key):
    """What a figure without a note of its own is, from its name."""
    for ending, text in (("balance_error", "the energy balance's residual, relative to its largest term"),
                         ("db_rms", "the accelerance's dB RMS difference from the reference over the band"),
                         ("mode_error", "the worst relative error of the modes against the reference"),
                         ("frequency_error", "the worst relative frequency error against the reference"),
                         ("unmatched_peaks", "reference peaks without a peak within 2 % in the run")):
        if key.endswith(ending):
            return text
    return ""


def write_report(output, mode, results, wall_s, skipped=()):
    holds = all(f.holds for r in results for f in r.figures.values())
    data = {"mode": mode, "holds": holds, "wall_time_s": wall_s, "not_run_in_this_mode": list(skipped),
            "cases": {r.name: {"title": r.title, "wall_time_s": r.wall_s,
                               "holds": all(f.holds for f in r.figures.values()),
                               "figures": {k: f.json() for k, f in r.figures.items()}}
                      for r in results}}
    with open(os.path.join(output, "validation.json"), "w") as f:
        json.dump(data, f, indent=1)
    lines = [f"# graindamp validate ({mode})", "",
             f"{sum(len(r.figures) for r in results)} figures in {len(results)} cases, "
             f"{'all hold' if holds else 'NOT ALL HOLD'}; {wall_s:.0f} s.", "",
             "Dimensionless figures (relative errors, fractions) are given in percent.", ""]
    if skipped:
        lines += [f"Left to `--{'full' if mode == 'quick' else 'quick'}` (not run in this mode): "
                  + ", ".join(f"`{n}`" for n in skipped) + ".", ""]
    lines += ["| case | figure | value | tolerance | holds | what it is |", "|---|---|---|---|---|---|"]
    for r in results:
        for key, f in r.figures.items():
            bound = "≤" if f.sense == "max" else "≥"
            lines.append(f"| {r.name} | {key} | {f.shown(f.value)} | {bound} {f.shown(f.tolerance)} "
                         f"| {'yes' if f.holds else '**no**'} | {f.note or describe(key)} |")
    for r in results:
        lines += ["", f"## {r.name}: {r.title}", "", r.description, "",
                  f"Wall time {r.wall_s:.0f} s.", ""]
        lines += [s + "\n" for s in r.sections if s]
        lines += [f"![{p}]({p})\n" for p in r.plots]
    with open(os.path.join(output, "report.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    return holds


def estimate(spec, mode):
    """A case's expected wall time (s) on 2 cores, from its file."""
    if mode not in spec.get("modes", ["quick", "full"]):
        return 0
    return spec.get("estimate_s", {}).get(mode, 30)


def load_cases(folder, only):
    if not os.path.isdir(folder):
        raise InputProblem(f"--cases = '{folder}' is not accepted: expected a folder of case files")
    names = sorted(f[:-5] for f in os.listdir(folder) if f.endswith(".json"))
    for o in only:
        if o not in names:
            raise InputProblem(f"--only = '{o}' is not accepted: expected one of {', '.join(names)}")
    cases = []
    for n in (only or names):
        try:
            spec = read_json(os.path.join(folder, n + ".json"))
        except json.JSONDecodeError as e:
            raise InputProblem(f"case file {n}.json is not accepted: expected JSON ({e})")
        spec["_folder"] = os.path.abspath(folder)  # the scene's path is relative to it
        if spec.get("kind") not in KINDS:
            raise InputProblem(f"case {n}: kind = '{spec.get('kind')}' is not accepted: "
                               f"expected one of {', '.join(KINDS)}")
        cases.append((n, spec))
    return cases


def main():
    p = argparse.ArgumentParser(prog="graindamp validate", description=__doc__.split("\n")[0])
    p.add_argument("--graindamp", required=True)
    p.add_argument("--ritz", required=True)
    speed = p.add_mutually_exclusive_group()
    speed.add_argument("--quick", action="store_true", help="the default: within 5 minutes")
    speed.add_argument("--full", action="store_true", help="every case, the long ones too (about 2 hours on 2 cores)")
    speed.add_argument("--extremes", action="store_true",
                       help="the extremes matrix at full size (validation/extremes/)")
    p.add_argument("--only", nargs="+", default=[], metavar="CASE")
    p.add_argument("--output", default="results/validation")
    p.add_argument("--cases", default=os.path.join(HERE, "cases"))
    p.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    a = p.parse_args()
    if a.extremes:
        return subprocess.call([sys.executable, os.path.join(HERE, "extremes", "extremes.py"),
                                "--graindamp", a.graindamp, "--size", "full", "--jobs", str(a.jobs),
                                "--output", os.path.join(a.output, "extremes")]
                               + (["--only"] + a.only if a.only else []))
    mode = "full" if a.full else "quick"
    try:
        cases = load_cases(a.cases, a.only)
        os.makedirs(a.output, exist_ok=True)
    except (InputProblem, OSError) as e:
        print(f"graindamp: error: {e}", file=sys.stderr)
        return 2
    runner = Runner(a.graindamp, a.ritz, a.output, a.jobs)
    runner.case_count = len(cases)
    total = sum(estimate(s, mode) for _, s in cases)
    runner.predicted_total_s = total
    results = []
    # The cases of the other mode only: named on screen and in the report.
    skipped = [name for name, spec in cases if mode not in spec.get("modes", ["quick", "full"])]
    if skipped:
        print(f"graindamp: validation ({mode}): {len(cases) - len(skipped)} cases; left to "
              f"--{'full' if mode == 'quick' else 'quick'}: {', '.join(skipped)}", file=sys.stderr)
    for i, (name, spec) in enumerate(cases):
        runner.case_index = i + 1
        if mode not in spec.get("modes", ["quick", "full"]):
            continue
        result = CaseResult(name, spec)
        folder = os.path.join(a.output, "runs", name)
        shutil.rmtree(folder, ignore_errors=True)
        start = time.monotonic()
        runner.say(f"{name}: starting")
        try:
            KINDS[spec["kind"]](runner, name, spec, mode, folder, result)
        except InputProblem as e:
            print(f"\ngraindamp: error: {e}", file=sys.stderr)
            return 2
        except (RuntimeError, KeyError, ValueError, OSError) as e:
            result.add("ran", Figure(float("nan"), 0, "", "max", f"the case did not run: {e}"))
        coupling_defects(spec, folder, result)
        result.wall_s = time.monotonic() - start
        # The predicted total scales the estimates by how fast the cases have run so far.
        done = sum(estimate(s, mode) for _, s in cases[:i + 1])
        runner.predicted_total_s = (time.monotonic() - runner.started) * total / done
        results.append(result)
    wall = time.monotonic() - runner.started
    holds = write_report(a.output, mode, results, wall, skipped)
    if sys.stderr.isatty():
        sys.stderr.write("\n")
    for r in results:
        for key, f in r.figures.items():
            if not f.holds:
                print(f"graindamp: validation: case {r.name}: {key} = {f.value:.4g} {f.unit} does not "
                      f"hold ({'≤' if f.sense == 'max' else '≥'} {f.tolerance:g}): {f.margin()}"
                      + (f"; {f.note}" if f.note else ""), file=sys.stderr)
    count = sum(len(r.figures) for r in results)
    failed = sum(not f.holds for r in results for f in r.figures.values())
    print(f"graindamp: validation ({mode}): {count - failed} of {count} figures hold in "
          f"{len(results)} cases, {wall:.0f} s; report in {os.path.join(a.output, 'report.md')}",
          file=sys.stderr)
    return 0 if holds else 1


if __name__ == "__main__":
    sys.exit(main())
