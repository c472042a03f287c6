"""Draws modes.png from a `graindamp modes` folder: the first 12 mode shapes as colour maps
(red up, blue down, each scaled to a largest |w| of 1) with their nodal lines (w = 0) in
black, each titled with its number, kind and frequency.

usage: plot_modes.py FOLDER TITLE
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main(folder, title):
    with open(f"{folder}/modes.csv", newline="") as f:
        modes = list(csv.DictReader(f))
    with open(f"{folder}/mode_shapes.csv", newline="") as f:
        rows = list(csv.reader(f))
    data = np.array(rows[1:], dtype=float)
    x, y = np.unique(data[:, 0]), np.unique(data[:, 1])
    shown = min(12, data.shape[1] - 2)
    columns = 4
    lines = (shown + columns - 1) // columns
    aspect = (y[-1] - y[0]) / (x[-1] - x[0])
    fig, axes = plt.subplots(lines, columns, figsize=(3.2 * columns, 3.2 * lines * aspect + 0.6),
                             squeeze=False)
    for k, ax in enumerate(axes.flat):
        ax.set_axis_off()
        if k >= shown:
            continue
        w = data[:, 2 + k].reshape(len(y), len(x))
        ax.pcolormesh(x, y, w, cmap="RdBu_r", vmin=-1, vmax=1, shading="auto")
        if w.min() < 0 < w.max():
            ax.contour(x, y, w, levels=[0.0], colors="black", linewidths=1.2)
        ax.set_aspect("equal")
        mode = modes[k]
        ax.set_title(f"{mode['mode']}: {float(mode['frequency_Hz']):.2f} Hz ({mode['kind']})",
                     fontsize=10)
    fig.suptitle(f"{title}: mode shapes, nodal lines in black", fontsize=11)
    fig.tight_layout()
    fig.savefig(f"{folder}/modes.png", dpi=110)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2] if len(sys.argv) > 2 else "")
