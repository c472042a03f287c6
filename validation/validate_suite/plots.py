"""Writing a case's plots: save_plot, the speed/accuracy trade's Pareto plot and the labels
placed on it without overlap."""
import os

import matplotlib.pyplot as plt
import matplotlib.text
import matplotlib.transforms


def save_plot(runner, result, fig, name, layout=True):
    """Writes fig as NAME.png into the output folder and lists it under the case (laid out
    tightly first, unless the caller has laid it out)."""
    if layout:
        fig.tight_layout()
    png = f"{name}.png"
    fig.savefig(os.path.join(runner.output, png), dpi=110)
    plt.close(fig)
    result.plots.append(png)


def pareto_front(points):
    """The points (x, y, ...), sorted by x, that no point of smaller x beats in y."""
    front, best = [], float("inf")
    for p in points:
        if p[1] < best:
            front.append(p)
            best = p[1]
    return front


def pareto_panel(ax, rows, x, y, skip_reference):
    """One panel of pareto_plot: each backend's points of rows (x against y), its front, its
    default as a star. Returns the points' labels, (x, y, text) each."""
    labels = []
    for backend, colour in {"fdtd": "C0", "fem": "C1", "modal": "C2"}.items():
        pts = sorted([(r[x], r[y], r["default"], r["label"]) for r in rows
                      if r["backend"] == backend and r[x] is not None and r[y] is not None
                      and not (skip_reference and r["reference"])], key=lambda p: p[0])
        if not pts:
            continue
        ax.loglog([p[0] for p in pts], [max(p[1], 1e-6) for p in pts], "o", color=colour, ms=4,
                  label=backend)
        front = pareto_front(pts)
        ax.loglog([p[0] for p in front], [max(p[1], 1e-6) for p in front], "-", color=colour, lw=1)
        for p in pts:
            labels.append((p[0], max(p[1], 1e-6), p[3]))
            if p[2]:
                ax.plot(p[0], max(p[1], 1e-6), "*", color=colour, ms=13, mec="k")
    return labels


def pareto_plot(runner, name, result, rows, coupled):
    """Error against wall time, log axes: every point of a backend as a marker, its Pareto
    front (no faster point is as accurate) as a line, the defaults as stars. The reference
    run is left out of the panels it is the reference of."""
    panels = [("wall_s", "mode_error", "worst relative error, first 20 modes (vs Ritz)", False),
              ("wall_s", "db_rms", "bare accelerance, dB RMS (vs fem Q4)", True)]
    if coupled:
        panels.append(("coupled_wall_s", "peak_frequency_error",
                       "(1,1) peak frequency error, 80 particles at 100 N (vs fem Q4)", True))
    fig, axes = plt.subplots(1, len(panels), figsize=(5.2 * len(panels), 4.2))
    for ax, (x, y, title, skip_reference) in zip(axes, panels):
        labels = pareto_panel(ax, rows, x, y, skip_reference)
        ax.plot([], [], "*", color="0.6", ms=11, mec="k", label="defaults")
        place_labels(ax, labels)
        ax.set_xlabel("wall time of the run's steps (s)"
                      + (", with particles" if x == "coupled_wall_s" else ", bare plate"))
        ax.set_title(title, fontsize=8)
        ax.grid(True, which="both", lw=0.3)
        ax.legend(fontsize=7)
    fig.suptitle("Speed against accuracy: lines join each backend's Pareto front, ★ the defaults", fontsize=10)
    save_plot(runner, result, fig, name)


def place_labels(ax, labels):
    """Annotates each (x, y, text) of ax without overlap: the first free place among offsets
    next to the point (right, left, above, below), then further up or down with a leader
    line, as a cluster of points of nearly one cost and error needs (modal's cut-offs). A
    place is free when its box, in display coordinates, meets no label placed before, no
    marker and stays inside the axes."""
    fig = ax.figure
    ax.autoscale_view()
    fig.tight_layout()  # the axes where save_plot leaves them: offsets are in points
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    inside = ax.get_window_extent(renderer)
    markers = [ax.transData.transform((x, y)) for x, y, _ in labels]
    taken = [matplotlib.transforms.Bbox.from_extents(m[0] - 4, m[1] - 4, m[0] + 4, m[1] + 4)
             for m in markers]
    near = [(4, 3, "left"), (-4, 3, "right"), (4, -9, "left"), (-4, -9, "right")]
    far = [(side * 10, dy, "left" if side > 0 else "right") for k in range(2, 12)
           for dy in (9 * k, -9 * k) for side in (1, -1)]
    for x, y, text in sorted(labels, key=lambda l: (l[0], l[1])):
        for i, (dx, dy, ha) in enumerate(near + far):
            leader = {"arrowstyle": "-", "lw": 0.5, "color": "0.35"} if i >= len(near) else None
            note = ax.annotate(text, (x, y), xytext=(dx, dy), textcoords="offset points",
                               fontsize=6, ha=ha, arrowprops=leader)
            note.update_positions(renderer)
            box = matplotlib.text.Text.get_window_extent(note, renderer)  # the text alone
            fits = (box.x0 >= inside.x0 and box.x1 <= inside.x1 and box.y0 >= inside.y0
                    and box.y1 <= inside.y1 and not any(box.overlaps(t) for t in taken))
            if fits or i == len(near) + len(far) - 1:
                taken.append(box)
                break
            note.remove()
