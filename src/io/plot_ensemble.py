"""Draws accelerance.png of a graindamp ensemble folder: the members' H1 accelerance at the
first sensor inside the band of their 10th to 90th percentiles, the bare plate's accelerance
(bare-plate/accelerance.csv) for comparison, and the ensemble's coherence below.

usage: plot_ensemble.py FOLDER TITLE
"""
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


from plot_results import read_columns  # noqa: E402


def first_sensor(columns):
    return next(c[: -len("_mag_m_s2_N")] for c in columns if c.endswith("_mag_m_s2_N"))


def positive(f, *series):
    """The bins above 0 Hz where every series is finite."""
    keep = [k for k, x in enumerate(f) if x > 0 and all(math.isfinite(s[k]) for s in series)]
    return [f[k] for k in keep], [[s[k] for k in keep] for s in series]


def draw(folder, title):
    e = read_columns(os.path.join(folder, "accelerance.csv"))
    name = first_sensor(e)
    f, (mean, low, middle, high, coherence) = positive(
        e["frequency_Hz"], e[name + "_dB"], e[name + "_p10_dB"], e[name + "_p50_dB"],
        e[name + "_p90_dB"], e[name + "_coherence"])
    fig, (ax, axc) = plt.subplots(2, 1, figsize=(8, 6), sharex=True,
                                  gridspec_kw={"height_ratios": [3, 1]})
    bare = os.path.join(folder, "bare-plate", "accelerance.csv")
    if os.path.exists(bare):
        b = read_columns(bare)
        fb, (level,) = positive(b["frequency_Hz"], b[name + "_dB"])
        ax.semilogx(fb, level, color="0.45", lw=0.9, ls="--", label="bare plate")
    ax.fill_between(f, low, high, color="C0", alpha=0.25, lw=0,
                    label="members, 10th to 90th percentile")
    ax.semilogx(f, middle, color="C0", lw=0.5, ls=":", label="members' median")
    ax.semilogx(f, mean, color="C0", lw=1.1, label="ensemble (H1)")
    ax.set_ylabel("accelerance (dB re 1 (m/s²)/N)")
    ax.set_title(f"{title} ({name})")
    ax.grid(True, which="both", lw=0.3)
    ax.legend(loc="upper left", fontsize=8)
    axc.semilogx(f, coherence, color="C1", lw=0.8)
    axc.set_ylim(0, 1.05)
    axc.set_ylabel("coherence γ²")
    axc.set_xlabel("frequency (Hz)")
    axc.grid(True, which="both", lw=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "accelerance.png"), dpi=120)


if __name__ == "__main__":
    draw(sys.argv[1], sys.argv[2])
