"""Draws accelerance.png and acceleration.png from a graindamp results folder.

usage: plot_results.py FOLDER TITLE
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_columns(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, data = rows[0], rows[1:]
    return {name: [float(r[k]) for r in data] for k, name in enumerate(header)}


def sensor_names(columns, suffix):
    return [c[: -len(suffix)] for c in columns if c.endswith(suffix)]


def plot_accelerance(folder, title):
    a = read_columns(f"{folder}/accelerance.csv")
    f = a["frequency_Hz"]
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for name in sensor_names(a, "_dB"):
        points = [(x, y) for x, y in zip(f, a[name + "_dB"]) if x > 0 and math.isfinite(y)]
        ax.semilogx([p[0] for p in points], [p[1] for p in points], lw=0.8, label=name)
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel("accelerance (dB re 1 (m/s²)/N)")
    ax.set_title(title)
    ax.grid(True, which="both", lw=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(f"{folder}/accelerance.png", dpi=120)


def active_span(times, series, fraction=0.01):
    """Time until which some series still exceeds `fraction` of its peak (with a margin)."""
    end = times[-1]
    last = 0.0
    for values in series:
        peak = max((abs(v) for v in values), default=0.0)
        for t, v in zip(times, values):
            if abs(v) > fraction * peak:
                last = max(last, t)
    return min(end, 1.2 * last) if last > 0 else end


def plot_acceleration(folder, title):
    t = read_columns(f"{folder}/timeseries.csv")
    fig, (ax, axf) = plt.subplots(2, 1, figsize=(8, 5.5), sharex=True,
                                  gridspec_kw={"height_ratios": [3, 1]})
    names = sensor_names(t, "_a_m_s2")
    for name in names:
        ax.plot(t["time_s"], t[name + "_a_m_s2"], lw=0.6, label=name)
    # Show the part of the record where something happens.
    ax.set_xlim(0, active_span(t["time_s"], [t[n + "_a_m_s2"] for n in names] + [t["force_N"]]))
    ax.set_ylabel("acceleration (m/s²)")
    ax.set_title(title)
    ax.grid(True, lw=0.3)
    ax.legend()
    axf.plot(t["time_s"], t["force_N"], lw=0.8, color="k")
    axf.set_ylabel("force (N)")
    axf.set_xlabel("time (s)")
    axf.grid(True, lw=0.3)
    fig.tight_layout()
    fig.savefig(f"{folder}/acceleration.png", dpi=120)


if __name__ == "__main__":
    folder, title = sys.argv[1], sys.argv[2]
    if os.path.exists(f"{folder}/accelerance.csv"):  # none without an applied excitation
        plot_accelerance(folder, title)
    plot_acceleration(folder, title)
