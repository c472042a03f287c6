"""The `accelerance` kind: one scene's accelerance on each backend against a reference run,
through `graindamp compare`."""
import os

import matplotlib.pyplot as plt

from ..common import read_curve, read_json, scene_of, settings
from ..figures import Figure
from ..plots import save_plot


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
        result.add(f"{label}_balance_error", Figure(summary["energy"]["balance_error"],
                                                    spec["balance_tolerance"], "", "max",
                                                    "the run's energy balance_error"))
        draw_curve(ax, spec, folder, label, summary)
        if label != "reference":
            rows.append(compare_run(runner, spec, folder, label, summary, result))
    result.table(f"Against the reference ({spec['reference_label']}), over "
                 f"[20 Hz, band], bins where |F| > 0.1 max |F|",
                 ["run", "backend", "dB RMS", "bins", "worst peak frequency", "worst peak level dB",
                  "unmatched peaks", "dB RMS of a uniform shift by the peak tolerance",
                  "wall s", "balance error"], rows)
    result.sections.insert(0, result.sections.pop())  # the summary before each run's peaks
    ax.set_xlim(20, 1.05 * read_json(os.path.join(folder, "reference", "summary.json"))["frequency_band_Hz"])
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel("accelerance (dB re 1 (m/s²)/N)")
    ax.set_title(result.title, fontsize=9)
    ax.grid(True, which="both", lw=0.3)
    ax.legend(fontsize=7)
    save_plot(runner, result, fig, name)


def draw_curve(ax, spec, folder, label, summary):
    """The run's accelerance at the case's sensor on ax, from ten bins up: below, a log axis
    draws the few bins as straight segments."""
    curve = read_curve(os.path.join(folder, label, "accelerance.csv"), spec.get("sensor", "center"))
    lowest = max(20.0, 10 * (curve[0][1] - curve[0][0])) if len(curve[0]) > 1 else 0
    drawn = [(f, db) for f, db in zip(*curve) if f >= lowest]
    ax.semilogx([d[0] for d in drawn], [d[1] for d in drawn], lw=0.8,
                ls="-" if label == "reference" else "--", label=f"{label} ({summary['backend']})")


def compare_run(runner, spec, folder, label, summary, result):
    """One backend's run against the reference: its figures, its peaks' table; returns its
    row of the summary table."""
    out = os.path.join(folder, label, "comparison")
    runner.graindamp_command(["compare", os.path.join(folder, "reference"),
                              os.path.join(folder, label), "--no-plots"], out)
    c = read_json(os.path.join(out, "comparison.json"))
    t = {k: v[label] if isinstance(v, dict) else v for k, v in spec["tolerance"].items()}
    uniform = shifted_db_rms(runner, os.path.join(folder, "reference"), t["peak_frequency"],
                             os.path.join(folder, label))
    result.add(f"{label}_db_rms", Figure(c["db_rms"], t["db_rms"], "dB"))
    result.add(f"{label}_worst_peak_frequency_error",
               Figure(c["worst_peak_frequency_error"], t["peak_frequency"]))
    result.add(f"{label}_worst_peak_level_dB",
               Figure(c["worst_peak_level_difference_dB"], t["peak_level_dB"], "dB"))
    result.add(f"{label}_unmatched_peaks", Figure(c["unmatched_peaks"], 0, "peaks"))
    peaks = [[f"{p['reference_frequency_Hz']:.2f}", f"{p['reference_level_dB']:.2f}",
              "-" if p["other_frequency_Hz"] is None else f"{p['other_frequency_Hz']:.2f}",
              "-" if p["other_level_dB"] is None else f"{p['other_level_dB']:.2f}"]
             for p in c["peaks"]]
    result.table(f"{label}: peaks against the reference", ["reference Hz", "dB", f"{label} Hz", "dB"], peaks)
    return [label, summary["backend"], f"{c['db_rms']:.3f}", c["bins"],
            f"{100 * c['worst_peak_frequency_error']:.3f} %",
            f"{c['worst_peak_level_difference_dB']:.3f}", c["unmatched_peaks"],
            f"{uniform:.3f}", f"{summary['wall_time_s']:.1f}", f"{summary['energy']['balance_error']:.1e}"]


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
