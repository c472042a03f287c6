"""The `modes` kind: mode frequencies on each backend and resolution against a published
list or the Rayleigh-Ritz reference."""
import os

import matplotlib.pyplot as plt

from ..common import scene_of, read_json
from ..figures import Figure, InputProblem
from ..plate import lambda_to_Hz, mode_frequencies, mode_solve_args, plate_of, ritz_frequencies
from ..plots import save_plot


def modes_case(runner, name, spec, mode, folder, result):
    """Mode frequencies on each backend and resolution against a published list or the
    Ritz reference; the figure per backend: the worst relative error over the compared
    modes at the backend's default resolution (the other resolutions show convergence)."""
    scene = scene_of(spec)
    base = spec.get("set", {})
    plate = plate_of(runner, scene, base, os.path.join(folder, "parameters"))
    skip, count = spec.get("rigid_modes", 3), spec["compare_modes"]
    reference, source = reference_frequencies(runner, spec, plate, skip, count, result)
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
    solved = [(key, done[key]) for key in jobs]  # in the case file's order
    curves = compare_with_reference(name, spec, solved, reference, source, skip, result)
    extra_figures(spec, plate, done, skip, result)
    errors_plot(runner, name, result, curves, source, skip, count)


def reference_frequencies(runner, spec, plate, skip, count, result):
    """The case's reference frequencies (Hz) of the compared elastic modes and where they
    come from: a published list of lambdas or frequencies, or the Ritz reference (whose
    convergence table goes into the report)."""
    ref = spec["reference"]
    if "lambda" in ref:
        return [lambda_to_Hz(plate, lam) for lam in ref["lambda"]][:count], ref["source"]
    if "frequencies_Hz" in ref:
        return ref["frequencies_Hz"][:count], ref["source"]
    terms = ref.get("ritz_terms", 20)
    ritz, change, (header, table) = ritz_frequencies(runner, plate, skip + count, terms)
    source = (f"Rayleigh-Ritz, {terms} Legendre terms per direction "
              f"(largest relative change from the terms before: "
              f"{max(abs(c) for c in change[skip:skip + count]):.1e})")
    result.table("The Rayleigh-Ritz reference's own convergence (Hz; N Legendre polynomials "
                 "per direction: the spaces are nested, so each row decreases to its limit)",
                 ["mode"] + header, [[k + 1] + [f"{v:.5f}" for v in row]
                                     for k, row in enumerate(table) if skip <= k < skip + count])
    return ritz[skip:skip + count], source


def compare_with_reference(name, spec, solved, reference, source, skip, result):
    """Each solve ((backend, label), folder) against the reference: the frequencies' table,
    the default resolution's worst error as the backend's figure. Returns each solve's
    relative errors, (backend, label) -> [error of each compared mode]."""
    count = len(reference)
    rows, curves = [], {}
    for (backend, label), where in solved:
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
    return curves


def extra_figures(spec, plate, done, skip, result):
    """The case's figures on one mode of one backend's default, against a lambda: e.g. the
    corner-supported limit of stiff springs."""
    for figure in spec.get("extra_figures", []):
        backend, k = figure["backend"], figure["mode"]
        label = spec["backends"][backend]["default"]
        freq = mode_frequencies(backend, done[(backend, label)])[skip + k - 1]
        target = lambda_to_Hz(plate, figure["lambda"])
        result.add(figure["key"], Figure(abs(freq / target - 1), figure["tolerance"], "", "max",
                                         figure["note"]))
        result.table(figure["note"], ["backend", "mode", "frequency Hz", "target Hz", "error"],
                     [[backend, k, f"{freq:.4f}", f"{target:.4f}",
                       f"{100 * (freq / target - 1):.3f} %"]])


def errors_plot(runner, name, result, curves, source, skip, count):
    """Each solve's |relative error| against the mode number, log scale."""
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
