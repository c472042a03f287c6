"""Renders one frame of a run's ParaView output (Output/VTK interval > 0) to a PNG, for a
report or a README, where no display is at hand: the files are read back with VTK's own
readers (python3-vtk9) and drawn with matplotlib. The plate's mid-surface coloured by w
(its picture on the backend's grid or mesh), the particles as spheres at their centres
(their size to scale with the plate), coloured by their speed, and the container's outline;
from above, and from the side with the plate's bending along its middle exaggerated. The
colour is w minus its mean: the bending, without the rigid motion on the corner springs.

usage: /usr/bin/python3 validation/render_vtk_frame.py RESULTS_DIR [--frame N | --time T]
                        [--output FILE.png]
The default frame is the one of the largest bending; the default file
RESULTS_DIR/frame-NNNNNN.png.
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402
from vtk_reading import array, collection, lines_of, points_of, read  # noqa: E402


def points_and(data, *names):
    return [points_of(data)] + [array(data, n) for n in names]


def bending(path):
    """The picture's points and w minus its mean (the rigid motion on the springs aside)."""
    points, w = points_and(read(path), "w_m")
    return points, w - w.mean()


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("results")
    p.add_argument("--frame", type=int)
    p.add_argument("--time", type=float)
    p.add_argument("--output")
    a = p.parse_args()
    folder = os.path.join(a.results, "vtk")
    plates = collection(os.path.join(folder, "plate.pvd"))
    if not plates:
        raise SystemExit(f"no {folder}/plate.pvd: run with Output/VTK interval > 0")
    if a.frame is not None:
        k = a.frame
    elif a.time is not None:
        k = min(range(len(plates)), key=lambda j: abs(plates[j][0] - a.time))
    else:
        k = max(range(len(plates)),
                key=lambda j: np.max(np.abs(bending(os.path.join(folder, plates[j][1]))[1])))
    t, plate_file = plates[k]
    points, w = bending(os.path.join(folder, plate_file))
    scale = np.max(np.abs(w)) * 1e6 or 1.0
    fig, (top, side) = plt.subplots(1, 2, figsize=(12, 5.6), gridspec_kw={"width_ratios": [1.15, 1]})
    surface = top.tripcolor(points[:, 0], points[:, 1], w * 1e6, cmap="coolwarm",
                            vmin=-scale, vmax=scale, shading="gouraud")
    fig.colorbar(surface, ax=top, shrink=0.85, label="plate: w - mean w (µm)")
    title = f"{os.path.basename(os.path.normpath(a.results))}, t = {t * 1e3:.2f} ms ({plate_file})"
    particles = collection(os.path.join(folder, "particles.pvd"))
    boxes = collection(os.path.join(folder, "container.pvd"))[:1]
    if boxes:
        box = read(os.path.join(folder, boxes[0][1]))
        corners = points_of(box)
        for i, j in lines_of(box):
            top.plot(*zip(corners[i][:2], corners[j][:2]), color="k", lw=0.8)
            side.plot([corners[i][0], corners[j][0]], [corners[i][2], corners[j][2]], color="k",
                      lw=0.8)
    if particles:
        frame = min(particles, key=lambda e: abs(e[0] - t))
        centres, radius, velocity = points_and(read(os.path.join(folder, frame[1])), "radius_m",
                                               "velocity_m_s")
        speed = np.linalg.norm(velocity, axis=1)
        norm = plt.Normalize(0, max(speed.max(), 1e-12))
        for view, (u, v) in ((top, (0, 1)), (side, (0, 2))):
            for c, r, s in sorted(zip(centres, radius, speed), key=lambda e: e[0][1 if v == 2 else 2]):
                view.add_patch(Circle((c[u], c[v]), r, facecolor=plt.cm.viridis(norm(s)),
                                      edgecolor="k", lw=0.3))
        fig.colorbar(plt.cm.ScalarMappable(norm=norm, cmap="viridis"), ax=side, shrink=0.85,
                     label="particle speed (m/s)")
        title += f", {len(centres)} particles"
    # The side view: the plate's top (the container's foot) along y = the middle, its bending
    # exaggerated to the particles' scale.
    middle = points[:, 1].mean()
    row = np.abs(points[:, 1] - middle) < 1e-9 + np.min(np.abs(points[:, 1] - middle))
    order = np.argsort(points[row, 0])
    h = 2 * (radius.min() if particles else 0.005)
    plate_top = corners[:, 2].min() if boxes else 0.0
    # Through the container's foot at the middle, where the particles rest on it.
    line = w[row][order] - np.interp(points[:, 0].mean(), points[row, 0][order], w[row][order])
    side.plot(points[row, 0][order], plate_top + line / (scale * 1e-6) * h, color="C3", lw=1,
              label=f"plate's top along y = {middle:.3g} m, its bending scaled ({scale:.3g} µm = {h:.3g} m)")
    side.legend(fontsize=7, loc="upper right")
    top.set_aspect("equal"), side.set_aspect("equal")
    top.set_xlabel("x (m)"), top.set_ylabel("y (m)"), top.set_title("from above", fontsize=9)
    side.set_xlabel("x (m)"), side.set_ylabel("z (m)"), side.set_title("from the side", fontsize=9)
    if boxes:
        lo, hi = corners.min(axis=0), corners.max(axis=0)
        margin = 0.25 * (hi[0] - lo[0])
        side.set_xlim(lo[0] - margin, hi[0] + margin)
        side.set_ylim(-2 * h, hi[2] + margin / 2)
    fig.suptitle(title, fontsize=10)
    output = a.output or os.path.join(a.results, f"frame-{k:06d}.png")
    fig.tight_layout()
    fig.savefig(output, dpi=120)
    print(output)


if __name__ == "__main__":
    main()
