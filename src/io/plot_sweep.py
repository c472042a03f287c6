"""Draws sweep.png of a graindamp sweep folder: the accelerance at the first sensor of each
value (the H1 accelerance of its members) overlaid on the first value's bare plate, and the
(1,1) peak's frequency and level against the value (sweep.csv, sweep.json).

usage: plot_sweep.py FOLDER TITLE
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from plot_ensemble import first_sensor, positive, read_columns  # noqa: E402


def number(text):
    try:
        return float(text)
    except ValueError:
        return None


def draw(folder, title):
    with open(os.path.join(folder, "sweep.json")) as f:
        sweep = json.load(f)
    with open(os.path.join(folder, "sweep.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    fig, (ax, axp) = plt.subplots(1, 2, figsize=(12, 5), gridspec_kw={"width_ratios": [2.2, 1]})
    parameter = sweep["parameter"]
    unit = sweep.get("unit", "")
    label = parameter.split("/")[-1]
    with_unit = (lambda v: f"{v} {unit}") if unit else str
    bare_drawn = False
    for k, row in enumerate(rows):
        path = os.path.join(folder, row["folder"], "accelerance.csv")
        bare = os.path.join(folder, row["folder"], "bare-plate", "accelerance.csv")
        if not bare_drawn and os.path.exists(bare):
            b = read_columns(bare)
            fb, (level,) = positive(b["frequency_Hz"], b[first_sensor(b) + "_dB"])
            ax.semilogx(fb, level, color="0.3", lw=1.0, ls="--", label="bare plate", zorder=5)
            bare_drawn = True
        if not os.path.exists(path):
            continue
        a = read_columns(path)
        f, (level,) = positive(a["frequency_Hz"], a[first_sensor(a) + "_dB"])
        members = int(row["members_averaged"])
        ax.semilogx(f, level, lw=0.9, color=plt.cm.viridis(0.85 * k / max(1, len(rows) - 1)),
                    label=f"{label} = {with_unit(row['value'])}" + (f" ({members} members)" if members > 1
                                                          else ""))
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel("accelerance (dB re 1 (m/s²)/N)")
    ax.set_title(f"{title}: {parameter}")
    ax.grid(True, which="both", lw=0.3)
    ax.legend(fontsize=8, loc="lower right")
    # The (1,1) peak against the value, where the values are numbers.
    values = [number(r["value"]) for r in rows]
    axq = axp.twinx()
    if all(v is not None for v in values):
        x = values
        axp.set_xlabel(f"{parameter} ({unit})" if unit else parameter)
    else:
        x = list(range(len(rows)))
        axp.set_xticks(x, [r["value"] for r in rows], rotation=30)
    frequency = [float(r["mode_11_frequency_Hz"]) for r in rows]
    level = [float(r["mode_11_level_dB"]) for r in rows]
    bare_f = [float(r["bare_mode_11_frequency_Hz"]) for r in rows]
    bare_level = [float(r["bare_mode_11_level_dB"]) for r in rows]
    axp.plot(x, frequency, "o-", color="C0", label="(1,1) frequency")
    axq.plot(x, level, "s-", color="C3", label="(1,1) level")
    # The bare plate's, as thin lines labelled at their right end (on twin axes the two
    # would otherwise be read as one).
    for axis, values, colour, unit in ((axp, bare_f, "C0", "Hz"), (axq, bare_level, "C3", "dB")):
        if any(math.isfinite(v) for v in values):
            axis.plot(x, values, "--", color=colour, alpha=0.6, lw=1)
            axis.annotate(f"bare plate {values[-1]:.4g} {unit}", (x[-1], values[-1]),
                          textcoords="offset points", xytext=(-4, 4 if colour == "C0" else -11),
                          ha="right", fontsize=7, color=colour)
    # Room for the labels: each axis spans its own and the bare plate's values.
    for axis, values in ((axp, frequency + bare_f), (axq, level + bare_level)):
        finite = [v for v in values if math.isfinite(v)]
        if finite:
            low, high = min(finite), max(finite)
            pad = 0.08 * (high - low or 1)
            axis.set_ylim(low - pad, high + 2 * pad)
    axp.set_ylabel("(1,1) peak frequency (Hz)", color="C0")
    axq.set_ylabel("(1,1) peak level (dB)", color="C3")
    axp.grid(True, lw=0.3)
    lines = axp.get_legend_handles_labels()
    more = axq.get_legend_handles_labels()
    axp.legend(lines[0] + more[0], lines[1] + more[1], fontsize=7, loc="upper center",
               bbox_to_anchor=(0.5, -0.14), ncol=2)
    axp.set_title("(1,1) peak")
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "sweep.png"), dpi=120)


if __name__ == "__main__":
    draw(sys.argv[1], sys.argv[2])
