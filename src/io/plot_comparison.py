"""Draws comparison.png from a `graindamp compare` folder: the two accelerances in dB over
the band, their difference below, and the paired peaks.

usage: plot_comparison.py FOLDER TITLE
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def name(path):
    return os.path.basename(os.path.normpath(path))


def main(folder, title):
    with open(os.path.join(folder, "comparison.csv"), newline="") as f:
        rows = [[float(x) for x in r] for r in list(csv.reader(f))[1:]]
    with open(os.path.join(folder, "comparison.json")) as f:
        c = json.load(f)
    low, high = c["band_low_Hz"], c["band_high_Hz"]
    rows = [r for r in rows if low / 1.2 <= r[0] <= high * 1.2]
    f = [r[0] for r in rows]
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 6), sharex=True,
                                      gridspec_kw={"height_ratios": [3, 1]})
    top.semilogx(f, [r[1] for r in rows], lw=0.9,
                 label=f"{c['reference_curve']} ({name(c['reference'])}, reference)")
    top.semilogx(f, [r[2] for r in rows], lw=0.9, ls="--",
                 label=f"{c['other_curve']} ({name(c['other'])})")
    for p in c["peaks"]:
        top.plot(p["reference_frequency_Hz"], p["reference_level_dB"], "k+", ms=7)
        if p["other_frequency_Hz"] is not None:
            top.plot(p["other_frequency_Hz"], p["other_level_dB"], "rx", ms=5)
    top.axvspan(low, high, color="0.93", zorder=0)
    top.set_ylabel("accelerance (dB re 1 (m/s²)/N)")
    top.set_title(f"{title}\n{c['db_rms']:.2f} dB RMS over {c['bins']} bins in "
                  f"[{low:g}, {high:g}] Hz", fontsize=9)
    top.grid(True, which="both", lw=0.3)
    top.legend(fontsize=8)
    bottom.semilogx(f, [r[3] for r in rows], lw=0.8, color="C2")
    bottom.axhline(0, color="k", lw=0.5)
    bottom.axvspan(low, high, color="0.93", zorder=0)
    bottom.set_xlabel("frequency (Hz)")
    bottom.set_ylabel("difference (dB)")
    bottom.grid(True, which="both", lw=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "comparison.png"), dpi=120)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
