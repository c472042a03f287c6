"""The `coupled` kind: the scene with its particles on each backend at several hammer
forces, each backend's run against an ensemble of random arrangements."""
import os

import matplotlib.pyplot as plt

from ..common import read_json, scene_of, settings
from ..figures import Figure
from ..plots import save_plot
from ..statistics import prediction_factor

# The figures of `graindamp ensemble` compared: name -> (title, unit).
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


def coupled_case(runner, name, spec, mode, folder, result):
    """The scene with its particles on each backend at several hammer forces. Trajectories
    diverge between methods, so the figures compared are those of `graindamp ensemble`: the
    (1,1) peak's frequency and level, the particles' dissipation, the peak and RMS
    acceleration. Each backend's run (seed 1) against an ensemble of random arrangements on
    one backend: it holds if it lies within k standard deviations of the ensemble's mean plus
    the plate models' own difference: a floor (the bare-plate tolerances of the peak) and the
    difference of the same figure between the backend and the ensemble's on the bare plate."""
    m = spec[mode]
    ensemble_backend, members = spec["ensemble_backend"], m["members"]
    described = ensemble_backend + "".join(f", {key.split('/')[-1]} {value}"
                                           for key, value in spec.get("ensemble_set", {}).items())
    jobs = coupled_jobs(runner, spec, m, folder)
    runner.progress = f"{name}: {len(jobs)} ensembles"
    done = runner.parallel(jobs)
    k = prediction_factor(members, spec["coverage"])
    figures = {key: read_json(os.path.join(where, "ensemble.json"))["figures"] for key, where in done.items()}
    bare = {b: figures[("bare", b)] for b in [None] + m["backends"]}
    result.table("The bare plate on each backend (the floor's second part: the difference from "
                 f"the reference, {described})", ["backend"] + [t for t, _ in COUPLED_FIGURES.values()],
                 [[b or described] + [f"{bare[b][f]['mean']:.4g}" for f in COUPLED_FIGURES] for b in bare])
    for force in m["forces"]:
        force_figures(spec, m, force, figures, k, f"{described}, {members} arrangements", result)
    coupled_plot(runner, name, result, m, figures, k, described)


def coupled_jobs(runner, spec, m, folder):
    """The ensembles to run: the bare plate on the reference (keyed None) and on each backend
    (the plate models' own difference in each figure), and at each force the reference's
    ensemble (a converged resolution) and each backend's run at its defaults."""
    scene = scene_of(spec)
    base = {**spec.get("set", {}), **m.get("set", {}), "Output/Plots": "false",
            "Output/Particle interval": "0"}
    reference = {**spec.get("ensemble_set", {}), "Backend/Type": spec["ensemble_backend"]}
    jobs = {}
    for backend in [None] + m["backends"]:
        own = reference if backend is None else {"Backend/Type": backend}
        args = ["ensemble", scene, "--members", "1", "--peak-band", spec["peak_band"]] + settings(
            {**base, "Particles/Count": "0", **own})
        jobs[("bare", backend)] = runner.job(args, os.path.join(folder, f"bare_{backend or 'reference'}"))
    for force in m["forces"]:
        over = {**base, "Excitation/Peak force": force}
        for backend in [None] + m["backends"]:
            label = f"ensemble_{force}N" if backend is None else f"{backend}_{force}N"
            own = reference if backend is None else {"Backend/Type": backend}
            args = ["ensemble", scene, "--members", str(m["members"] if backend is None else 1),
                    "--peak-band", spec["peak_band"], "--no-bare-plate"] + settings({**over, **own})
            jobs[(backend, force)] = runner.job(args, os.path.join(folder, label))
    return jobs


def force_figures(spec, m, force, figures, k, ensemble_label, result):
    """At one force: each backend's figures against the ensemble's mean, within k of its
    standard deviations plus the floor and the bare-plate difference; the force's worst
    balance error; their table."""
    ens = figures[(None, force)]
    bare_reference = figures[("bare", None)]
    rows = [[ensemble_label] +
            [f"{ens[f]['mean']:.4g} ± {ens[f]['standard_deviation']:.2g}" for f in COUPLED_FIGURES]]
    worst_balance = max(ens["balance_error"]["members"])
    for backend in m["backends"]:
        one = figures[(backend, force)]
        rows.append([backend] + [f"{one[f]['mean']:.4g}" for f in COUPLED_FIGURES])
        worst_balance = max(worst_balance, one["balance_error"]["mean"])
        for f, (title, unit) in COUPLED_FIGURES.items():
            mean, sigma = ens[f]["mean"], ens[f]["standard_deviation"]
            floor = spec["floor"][f][backend] if isinstance(spec["floor"][f], dict) else spec["floor"][f]
            floor = (floor if unit == "dB" else floor * abs(mean))
            plate = abs(figures[("bare", backend)][f]["mean"] - bare_reference[f]["mean"])
            tolerance = k * sigma + floor + plate
            result.add(f"{backend}_{force}N_{deviation_name(f)}",
                       Figure(abs(one[f]["mean"] - mean), tolerance, unit, "max",
                              f"|{title} - ensemble mean|; tolerance {k:.2f} sd ({sigma:.3g}) + "
                              f"floor ({floor:.3g}) + bare-plate difference ({plate:.3g})"))
    result.add(f"{force}N_balance_error", Figure(worst_balance, spec["balance_tolerance"], "", "max",
                                                 "the largest balance_error of the force's runs"))
    result.table(f"{force} N: seed 1 on each backend against the ensemble (mean ± sd)",
                 ["run"] + [t for t, _ in COUPLED_FIGURES.values()], rows)


def coupled_plot(runner, name, result, m, figures, k, described):
    """The (1,1) peak's frequency and level against the force: the ensemble's mean with
    k standard deviations as error bars, each backend's run as a cross."""
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.8))
    for ax, f in zip(axes, ["peak_frequency_Hz", "peak_level_dB"]):
        ens = [figures[(None, F)][f] for F in m["forces"]]
        ax.errorbar(m["forces"], [e["mean"] for e in ens], yerr=[k * e["standard_deviation"] for e in ens],
                    fmt="o", capsize=4, label=f"{described}: mean ± {k:.2f} sd")
        for backend in m["backends"]:
            ax.plot(m["forces"], [figures[(backend, F)][f]["mean"] for F in m["forces"]], "x", ms=8,
                    label=backend)
        # The error bars inside the axes, with a margin.
        low = min(e["mean"] - k * e["standard_deviation"] for e in ens)
        high = max(e["mean"] + k * e["standard_deviation"] for e in ens)
        for backend in m["backends"]:
            for F in m["forces"]:
                v = figures[(backend, F)][f]["mean"]
                low, high = min(low, v), max(high, v)
        pad = 0.08 * (high - low) if high > low else 0.05 * abs(high) + 1e-12
        ax.set_ylim(low - pad, high + pad)
        ax.margins(x=0.12)
        ax.set_xlabel("hammer peak force (N)")
        ax.set_ylabel(COUPLED_FIGURES[f][0] + f" ({COUPLED_FIGURES[f][1]})")
        ax.grid(True, lw=0.3)
    # One legend below both axes, clear of the error bars.
    handles, labels = axes[0].get_legend_handles_labels()
    fig.suptitle(result.title, fontsize=9)
    fig.tight_layout(rect=(0, 0.08, 1, 1))
    fig.legend(handles, labels, loc="lower center", ncol=len(labels), fontsize=7, frameon=False)
    save_plot(runner, result, fig, name, layout=False)

