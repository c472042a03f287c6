"""The `trade` kind: each backend's resolution knobs swept, the wall time of each point
against its errors, and the recommendation drawn from them."""
import json
import os

from ..common import read_json, scene_of, settings
from ..figures import Figure
from ..plate import mode_frequencies, mode_solve_args, plate_of, ritz_frequencies
from ..plots import pareto_plot

RIGID_MODES = 3  # the free plate on its corner springs: the rigid modes come first


def trade_case(runner, name, spec, mode, folder, result):
    """The speed/accuracy trade: each backend's resolution knobs swept; for each point the
    wall time of the bare plate's run and its errors against converged references: (a) the
    worst of the first modes against the Rayleigh-Ritz solver, (b) the bare accelerance's dB
    RMS against the finest fem, (c) with particles (at most 3 points per backend) the (1,1)
    peak's frequency and level against the finest fem with particles."""
    scene = scene_of(spec)
    m = spec[mode]
    base = {**spec.get("set", {}), **m.get("set", {}), "Output/Plots": "false", "Output/Particle interval": "0"}
    bare = {**base, **spec["bare_set"], "Particles/Count": "0"}
    plate = plate_of(runner, scene, base, os.path.join(folder, "parameters"))
    skip, count = RIGID_MODES, spec["compare_modes"]
    ritz, _, _ = ritz_frequencies(runner, plate, skip + count, 20)
    reference_modes = ritz[skip:skip + count]
    coupled = m.get("coupled", False)
    jobs, points = trade_jobs(runner, spec, mode, scene, base, folder, coupled)
    runner.progress = f"{name}: {len(jobs)} runs"
    done = runner.parallel(jobs)
    ref_coupled = (read_json(os.path.join(done[("reference", "coupled")], "ensemble.json"))["figures"]
                   if coupled else None)
    rows, table = [], []
    for point in points:
        row = trade_point(runner, point, done, reference_modes, ref_coupled)
        rows.append(row)
        table.append(trade_table_row(row))
        if row["default"]:
            backend = row["backend"]
            result.add(f"{backend}_default_mode_error",
                       Figure(row["mode_error"], spec["tolerance"]["mode_error"][backend]))
            result.add(f"{backend}_default_db_rms", Figure(row["db_rms"], spec["tolerance"]["db_rms"][backend], "dB"))
    result.table(f"Each point: the bare plate's run ({bare.get('Simulation/End time', '')} s recorded, wall time of "
                 "its steps) and its errors; with particles (80 at 100 N, seed 1) the (1,1) peak against "
                 f"{spec['reference_label']} with particles",
                 ["backend", "point", "bare wall s", f"worst of modes 1-{count} vs Ritz", "dB RMS vs reference",
                  "coupled wall s", "(1,1) frequency error", "(1,1) level dB"], table)
    result.sections.append(recommendation(rows, spec))
    with open(os.path.join(runner.output, f"{name}.json"), "w") as f:
        json.dump(rows, f, indent=1)
    pareto_plot(runner, name, result, rows, coupled)


def trade_jobs(runner, spec, mode, scene, base, folder, coupled):
    """The runs of the trade: the references (bare, and with particles when coupled), and at
    each point the bare plate's run, its mode solve and, for the points marked coupled, its
    run with particles. Returns the jobs and the points, each (backend, label, is the
    default, runs with particles, is the reference)."""
    bare = {**base, **spec["bare_set"], "Particles/Count": "0"}
    loaded = {**base, **spec["coupled_set"]}
    jobs = {}

    def add(key, args, where):
        jobs[key] = runner.job(args, os.path.join(folder, where))

    def ensemble(over):
        return ["ensemble", scene, "--members", "1", "--peak-band", spec["peak_band"]] + settings({**loaded, **over})

    add(("reference", "bare"), ["run", scene] + settings({**bare, **spec["reference"]}), "reference_bare")
    if coupled:
        add(("reference", "coupled"), ensemble(spec["reference"]), "reference_coupled")
    points = []
    for backend, b in spec["backends"].items():
        for p in b["points"][mode]:
            label = f"{backend} {p['label']}"
            tag = label.replace(" ", "_").replace("/", "-").replace("×", "x")
            over = {"Backend/Type": backend, **p.get("set", {})}
            points.append((backend, p["label"], label == f"{backend} {b['default']}",
                           p.get("coupled", False) and coupled, over == spec["reference"]))
            add((label, "bare"), ["run", scene] + settings({**bare, **over}), tag + "_bare")
            add((label, "modes"), mode_solve_args(scene, backend, RIGID_MODES + spec["compare_modes"] + 2,
                                                  {**bare, **p.get("set", {})}), tag + "_modes")
            if points[-1][3]:
                add((label, "coupled"), ensemble(over), tag + "_coupled")
    return jobs, points


def trade_point(runner, point, done, reference_modes, ref_coupled):
    """One point's row: its bare run's wall time, its worst mode error against the Ritz
    reference, its bare accelerance's dB RMS against the reference run, and with particles
    its run's wall time and (1,1) peak against the reference's."""
    backend, label, default, with_particles, is_reference = point
    key = f"{backend} {label}"
    where = done[(key, "bare")]
    wall = read_json(os.path.join(where, "summary.json"))["wall_time_s"]
    count = len(reference_modes)
    elastic = mode_frequencies(backend, done[(key, "modes")])[RIGID_MODES:RIGID_MODES + count]
    mode_error = (max(abs(e / r - 1) for e, r in zip(elastic, reference_modes)) if len(elastic) == count
                  else float("nan"))
    out = os.path.join(where, "comparison")
    runner.graindamp_command(["compare", done[("reference", "bare")], where, "--no-plots"], out)
    db_rms = read_json(os.path.join(out, "comparison.json"))["db_rms"]
    row = {"backend": backend, "label": label, "default": default, "reference": is_reference, "wall_s": wall,
           "mode_error": mode_error, "db_rms": db_rms, "coupled_wall_s": None,
           "peak_frequency_error": None, "peak_level_dB": None}
    if with_particles:
        c = read_json(os.path.join(done[(key, "coupled")], "ensemble.json"))["figures"]
        row["coupled_wall_s"] = c["wall_time_s"]["mean"]
        row["peak_frequency_error"] = abs(c["peak_frequency_Hz"]["mean"] / ref_coupled["peak_frequency_Hz"]["mean"] - 1)
        row["peak_level_dB"] = abs(c["peak_level_dB"]["mean"] - ref_coupled["peak_level_dB"]["mean"])
    return row


def trade_table_row(row):
    """A point's row of the report's table ("-" where it ran without particles)."""
    fmt = lambda v, f: "-" if v is None else f.format(v)  # noqa: E731
    return [row["backend"], row["label"] + (" (default)" if row["default"] else "")
            + (" (the reference)" if row["reference"] else ""),
            f"{row['wall_s']:.2f}", f"{100 * row['mode_error']:.3f} %", f"{row['db_rms']:.3f}",
            fmt(row["coupled_wall_s"], "{:.1f}"),
            fmt(row["peak_frequency_error"] and 100 * row["peak_frequency_error"], "{:.3f} %"),
            fmt(row["peak_level_dB"], "{:.2f}")]


def recommendation(rows, spec):
    """Which backend and resolution to use: for each accuracy level, the fastest point that
    reaches it, from the measured rows."""
    lines = ["**Recommendation (from the points above)**", ""]
    for target in spec["recommendation_targets_dB"]:
        ok = [r for r in rows if r["db_rms"] <= target and not r.get("reference")]
        if ok:
            best = min(ok, key=lambda r: r["wall_s"])
            lines.append(f"- bare-plate accelerance within {target} dB RMS: `{best['backend']}` "
                         f"{best['label']} ({best['wall_s']:.2f} s, {best['db_rms']:.3f} dB)")
        else:
            lines.append(f"- within {target} dB RMS: no point reached it")
    with_particles = [r for r in rows if r["peak_frequency_error"] is not None and not r.get("reference")]
    if with_particles:
        best = min(with_particles, key=lambda r: r["peak_frequency_error"] + 1e-3 * r["coupled_wall_s"])
        fastest = min(with_particles, key=lambda r: r["coupled_wall_s"])
        lines.append(f"- with particles, the fastest point: `{fastest['backend']}` {fastest['label']} "
                     f"({fastest['coupled_wall_s']:.1f} s, "
                     f"(1,1) within {100 * fastest['peak_frequency_error']:.2f} %); "
                     f"the most accurate for its time: `{best['backend']}` {best['label']}")
    lines += ["", spec.get("advice", "")]
    return "\n".join(lines)
