"""Draws accelerance.png and acceleration.png from a graindamp results folder.

usage: plot_results.py FOLDER TITLE
"""
import math
import os
import sys

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# A curve is drawn through at most this many points: a longer record is drawn through each
# bin's lowest and highest value (its envelope at the picture's resolution, 8 inches at
# 120 dpi), so that the plot takes the same memory and time at any run length.
DRAWN_POINTS = 4000


def read_columns(path, wanted=None):
    """The columns of a CSV whose names `wanted` accepts (default: all), as arrays; only those
    are read."""
    with open(path) as f:
        header = f.readline().strip().split(",")
    names = [n for n in header if wanted is None or wanted(n)]
    if not names:
        return {}
    data = np.loadtxt(path, delimiter=",", skiprows=1, usecols=[header.index(n) for n in names],
                      ndmin=2)
    return {name: data[:, k] for k, name in enumerate(names)}


def envelope(t, y):
    """(t, y) drawn through at most DRAWN_POINTS points: each bin's lowest and highest."""
    bins = DRAWN_POINTS // 2
    if len(t) <= DRAWN_POINTS:
        return t, y
    size = len(t) // bins
    n = bins * size
    yb, tb = y[:n].reshape(bins, size), t[:n].reshape(bins, size)
    low, high = yb.argmin(axis=1), yb.argmax(axis=1)
    rows = np.arange(bins)
    first = np.minimum(low, high)
    second = np.maximum(low, high)
    times = np.column_stack([tb[rows, first], tb[rows, second]]).ravel()
    values = np.column_stack([yb[rows, first], yb[rows, second]]).ravel()
    return times, values


def sensor_names(columns, suffix):
    return [c[: -len(suffix)] for c in columns if c.endswith(suffix)]


def first_peak(f, level, low_Hz=20):
    """The lowest local maximum of `level` above low_Hz standing 3 dB above its neighbourhood
    (a coarse twin of the run's peaks.csv), or None."""
    for k in range(1, len(f) - 1):
        if f[k] < low_Hz or not (level[k] > level[k - 1] and level[k] >= level[k + 1]):
            continue
        left = level[max(0, k - 20):k].min(initial=level[k])
        right = level[k + 1:k + 21].min(initial=level[k])
        if level[k] - max(left, right) >= 3:
            return f[k], level[k]
    return None


def plot_accelerance(folder, title):
    a = read_columns(f"{folder}/accelerance.csv",
                     lambda n: n == "frequency_Hz" or n.endswith("_dB"))
    f = a["frequency_Hz"]
    bare_path = f"{folder}/bare_accelerance.csv"
    bare = read_columns(bare_path) if os.path.exists(bare_path) else {}
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for k, name in enumerate(sensor_names(a, "_dB")):
        y = a[name + "_dB"]
        keep = (f > 0) & np.isfinite(y)
        colour = f"C{k}"
        ax.semilogx(f[keep], y[keep], lw=0.8, color=colour, label=name)
        if name + "_dB" not in bare:
            continue
        # The bare plate from its own modes (bare_accelerance.csv), and the first peak's shift.
        fb, yb = bare["frequency_Hz"], bare[name + "_dB"]
        kb = (fb > 0) & np.isfinite(yb)
        modes = int(bare["modes"][0])
        ax.semilogx(fb[kb], yb[kb], lw=0.8, ls="--", color=colour, alpha=0.7,
                    label=f"{name}, bare plate ({modes} modes superposed)")
        loaded, empty = first_peak(f[keep], y[keep]), first_peak(fb[kb], yb[kb])
        if loaded and empty:
            ax.annotate(f"first peak {empty[0]:.1f} → {loaded[0]:.1f} Hz, "
                        f"{loaded[1] - empty[1]:+.1f} dB", xy=loaded, xytext=(8, -14),
                        textcoords="offset points", fontsize=7, color=colour,
                        arrowprops={"arrowstyle": "-", "color": colour, "lw": 0.5})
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
        peak = np.max(np.abs(values), initial=0.0)
        above = np.nonzero(np.abs(values) > fraction * peak)[0]
        if above.size:
            last = max(last, times[above[-1]])
    return min(end, 1.2 * last) if last > 0 else end


def plot_acceleration(folder, title):
    t = read_columns(f"{folder}/timeseries.csv",
                     lambda n: n in ("time_s", "force_N") or n.endswith("_a_m_s2"))
    fig, (ax, axf) = plt.subplots(2, 1, figsize=(8, 5.5), sharex=True,
                                  gridspec_kw={"height_ratios": [3, 1]})
    names = sensor_names(t, "_a_m_s2")
    time = t["time_s"]
    # Show the part of the record where something happens.
    span = active_span(time, [t[n + "_a_m_s2"] for n in names] + [t["force_N"]])
    shown = time <= span
    for name in names:
        ax.plot(*envelope(time[shown], t[name + "_a_m_s2"][shown]), lw=0.6, label=name)
    ax.set_xlim(0, span)
    ax.set_ylabel("acceleration (m/s²)")
    ax.set_title(title)
    ax.grid(True, lw=0.3)
    ax.legend()
    axf.plot(*envelope(time[shown], t["force_N"][shown]), lw=0.8, color="k")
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
