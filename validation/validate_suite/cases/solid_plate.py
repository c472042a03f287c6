"""The `solid_plate` kind: graindamp fem's bending modes, on each plate theory, against the
three-dimensional elasticity of the same plate (CalculiX, validation/solid_plate.py, which
shares no code with graindamp)."""
import csv
import os
import shutil

import matplotlib.pyplot as plt
import numpy as np

import solid_plate as solid  # validation/solid_plate.py: validate.py's folder is on sys.path

from ..common import read_json, scene_of
from ..figures import Figure, InputProblem
from ..plate import mode_solve_args, plate_of
from ..plots import save_plot

THIN_LABELS = ("h", "h/2", "h/4")  # the thin limit's runs, at solid.THIN_FACTORS
RIGID_MODES = 3                # the bounce and the two rockings on the springs
EXTRA_MODES = 8                # graindamp's modes beyond the 3D count, for the pairing


def solid_plate_case(runner, name, spec, mode, folder, result):
    """The scene's plate in 3D (C3D20R) at h, h/2 and h/4 on the reference mesh and at h on
    each check's mesh, and graindamp's fem modes on each theory of the case file; each theory's
    bending modes up to the band paired by MAC with the 3D ones and compared with its
    reference: the 3D plate itself ("solid") or its thin-limit extrapolation, the Kirchhoff
    plate ("thin_limit")."""
    if shutil.which(solid.CCX) is None:
        raise RuntimeError(f"CalculiX ({solid.CCX}) is not installed: Debian's calculix-ccx package has it")
    scene, base = scene_of(spec), spec.get("set", {})
    plate, band_Hz = scene_plate(runner, scene, base, os.path.join(folder, "parameters"))
    theories = chosen_theories(name, spec)
    solid_runs = solve_solid(runner, name, spec["solid"], plate, band_Hz, folder)
    if any(len(solid_runs[label].bending(band_Hz)[0]) == 0 for label in THIN_LABELS):
        raise RuntimeError("CalculiX gave no bending mode below the band")
    reference_Hz, reference_shapes = solid_runs["h"].bending(band_Hz)
    rows = solid.extrapolate([solid_runs[label] for label in THIN_LABELS], band_Hz)
    thin_limit_Hz = rows[:, 3]
    count = RIGID_MODES + len(reference_Hz) + EXTRA_MODES
    fem = solve_fem(runner, name, scene, base, theories, count, folder)
    changes = solid_tables(spec, band_Hz, solid_runs, rows, result)
    best_Hz = reference_Hz * (1 + changes[spec["solid"]["best"]])
    curves = {}
    for theory, setting in theories.items():
        target_Hz = thin_limit_Hz if setting["reference"] == "thin_limit" else reference_Hz
        curves[theory] = compare_theory(theory, setting, plate, fem[theory], reference_Hz,
                                        reference_shapes, target_Hz, spec, result)
        model_error_figure(theory, spec["solid"]["best"], curves[theory], best_Hz, result)
    comparison_table(reference_Hz, thin_limit_Hz, curves, result)
    differences_plot(runner, name, result, reference_Hz, thin_limit_Hz, curves, theories)


def chosen_theories(name, spec):
    """The case file's theories, less those its skip_theories lists (a theory graindamp does
    not have yet), each with a known reference."""
    theories = {t: s for t, s in spec["theories"].items() if t not in spec.get("skip_theories", [])}
    for theory, setting in theories.items():
        if setting.get("reference") not in ("solid", "thin_limit"):
            raise InputProblem(f"case {name}: theories/{theory}/reference = '{setting.get('reference')}' "
                               "is not accepted: expected solid or thin_limit")
    return theories


def scene_plate(runner, scene, overrides, folder):
    """The scene's plate as solid_plate's Plate, and its band (Hz)."""
    p = plate_of(runner, scene, overrides, folder)
    band_Hz = float(read_json(os.path.join(folder, "parameters.json"))["Simulation"]["Frequency band"]["value"])
    return solid.Plate(p["a"], p["b"], p["h"], p["E"], p["rho"], p["nu"], p["k"]), band_Hz


def mesh_of(plate, setting):
    """The 3D mesh a case file's solid setting gives the plate (its edge grading scales
    with the plate's thickness)."""
    return solid.Mesh.of_size(plate, setting["cell_size_m"], setting.get("layers", 2),
                              setting.get("edge_to_thickness"))


def solve_solid(runner, name, setting, plate, band_Hz, folder):
    """The 3D runs, side by side, the largest first: the reference mesh at h, h/2 and h/4
    (fixed D and rho h), each check's mesh at h. Returns label -> ModeSet ("h", "h/2",
    "h/4", then each check's label)."""
    variants = {label: (plate.thinner(f), mesh_of(plate.thinner(f), setting))
                for label, f in zip(THIN_LABELS, solid.THIN_FACTORS)}
    for label, check in setting.get("checks", {}).items():
        variants[label] = (plate, mesh_of(plate, {**setting, **check}))
    size = lambda m: m.cells_x * m.cells_y * m.cells_z  # noqa: E731
    variants = dict(sorted(variants.items(), key=lambda v: -size(v[1][1])))
    jobs = {}
    for label, (p, m) in variants.items():
        where = os.path.join(folder, "solid_" + label.replace("/", "_").replace(" ", "_"))
        jobs[label] = (lambda p=p, m=m, w=where:
                       solid.solve_band(p, m, 1.05 * band_Hz, runner.threads, w, say=lambda _: None))
    runner.progress = f"{name}: {len(jobs)} CalculiX runs"
    return runner.parallel(jobs)


def solve_fem(runner, name, scene, base, theories, count, folder):
    """graindamp's fem modes on each theory: theory -> read_fem_modes()."""
    jobs = {}
    for theory, setting in theories.items():
        args = mode_solve_args(scene, "fem", count, {**base, **setting.get("set", {})})
        jobs[theory] = runner.job(args, os.path.join(folder, "fem_" + theory))
    runner.progress = f"{name}: {len(jobs)} fem mode solves"
    return {theory: read_fem_modes(where) for theory, where in runner.parallel(jobs).items()}


def read_fem_modes(where):
    """A modes run's frequencies (Hz), kinds, shapes [mode, point] and their points (x, y)
    on the 81 x 81 grid (its modes.csv, mode_shapes.csv), its dofs, and the model error
    graindamp states for each mode (modes.csv's model_error)."""
    with open(os.path.join(where, "modes.csv")) as f:
        rows = list(csv.DictReader(f))
    shapes = np.loadtxt(os.path.join(where, "mode_shapes.csv"), delimiter=",", skiprows=1)
    dofs = read_json(os.path.join(where, "summary.json"))["dofs"]
    return (np.array([float(r["frequency_Hz"]) for r in rows]), [r["kind"] for r in rows],
            shapes[:, 2:].T, shapes[:, :2], dofs, np.array([float(r["model_error"]) for r in rows]))


def compare_theory(theory, setting, plate, fem, reference_Hz, reference_shapes, target_Hz,
                   spec, result):
    """One theory's elastic modes paired by MAC with the 3D bending modes (at h): its
    frequency of each, its relative difference to the 3D plate and to its target, the MAC.
    Adds the figures: the worst difference to the target, the smallest MAC."""
    freq_Hz, kinds, shapes, points, dofs, model_error = fem
    check_grid(plate, points)
    elastic = [m for m, k in enumerate(kinds) if k == "elastic"]
    shapes = solid.orient_square_pairs(plate, freq_Hz[elastic], shapes[elastic])
    pairs = solid.pair_by_mac(reference_shapes, shapes)
    if any(j is None for j, _ in pairs):
        raise RuntimeError(f"{theory}: {len(elastic)} elastic modes for {len(reference_Hz)} 3D ones")
    paired_Hz = np.array([freq_Hz[elastic][j] for j, _ in pairs])
    macs = np.array([mac for _, mac in pairs])
    to_target = paired_Hz / target_Hz - 1
    against = ("the 3D thin-limit extrapolation f_K" if setting["reference"] == "thin_limit"
               else "the 3D plate")
    result.add(f"{theory}_worst_difference", Figure(
        float(np.max(np.abs(to_target))), setting["tolerance"], "", "max",
        f"fem {theory} ({dofs} dofs) against {against}, every bending mode up to the band"))
    result.add(f"{theory}_smallest_mac", Figure(
        float(np.min(macs)), spec.get("mac_tolerance", 0.99), "", "min",
        f"the MAC of the pairing of fem {theory}'s modes with the 3D ones"))
    return {"freq_Hz": paired_Hz, "to_solid": paired_Hz / reference_Hz - 1, "to_target": to_target,
            "mac": macs, "against": against,
            "model_error": np.array([model_error[elastic][j] for j, _ in pairs])}


def model_error_figure(theory, best_label, curve, best_Hz, result):
    """The model error graindamp states (modes.csv's model_error, which Simulation/Accuracy,
    auto and check use) against the theory's gap to the best 3D estimate (the reference mesh
    corrected by its change on the `best` check's mesh, the most elements through the
    thickness): the largest gap over the stated error, at most 1 (100 %) if the statement bounds
    every mode."""
    gap = np.abs(curve["freq_Hz"] / best_Hz - 1)
    result.add(f"{theory}_model_error_bound", Figure(
        float(np.max(gap / curve["model_error"])), 1.0, "", "max",
        f"fem {theory}'s largest |f / f_3D - 1| (f_3D on the {best_label} mesh) over the model "
        "error graindamp states for the mode (accuracy_models.h): at most 100 % if it bounds "
        "every bending mode up to the band"))


def check_grid(plate, points):
    """mode_shapes.csv's points must be solid_plate's grid (both 81 x 81, row by row in y)."""
    x, y = solid.grid_points(plate)
    if points.shape != (len(x), 2) or np.max(np.abs(points - np.column_stack([x, y]))) > 1e-6:
        raise RuntimeError("mode_shapes.csv's grid is not solid_plate's 81 x 81 grid")


def solid_tables(spec, band_Hz, solid_runs, rows, result):
    """The 3D runs (mesh, wall time), each check's change and the thin limit: tables and
    figures."""
    result.table("The CalculiX runs (C3D20R; the thinner plates at the same D and rho h)",
                 ["run", "mesh", "h", "E Pa", "rho kg/m3", "bending modes below the band", "ccx wall time"],
                 [[label, run.mesh.label(), f"{1e3 * run.plate.thickness_m:.4g} mm",
                   f"{run.plate.youngs_modulus_Pa:.4g}", f"{run.plate.density_kg_m3:.4g}",
                   len(run.bending(band_Hz)[0]), f"{run.wall_s:.1f} s"] for label, run in solid_runs.items()])
    changes = mesh_changes(spec["solid"], band_Hz, solid_runs, result)
    result.add("thin_limit_smallest_mac", Figure(
        float(np.min(rows[:, 4])), spec.get("mac_tolerance", 0.99), "", "min",
        "the MAC of the pairing of the h/2 and h/4 modes with those at h"))
    result.table("The 3D bending modes up to the band (Hz): the reference mesh at h, h/2, h/4, "
                 "the thin-limit extrapolation f_K = (8 f(h/4) - 6 f(h/2) + f(h)) / 3, and the "
                 "change of f(h) on each check's mesh",
                 ["mode", "f(h)", "f(h/2)", "f(h/4)", "f_K", "f(h) / f_K - 1", "MAC across h"]
                 + [f"change on {label}" for label in changes],
                 [[k + 1, f"{r[0]:.4f}", f"{r[1]:.4f}", f"{r[2]:.4f}", f"{r[3]:.4f}",
                   f"{100 * (r[0] / r[3] - 1):+.3f} %", f"{r[4]:.5f}"]
                  + [f"{100 * c[k]:+.4f} %" for c in changes.values()] for k, r in enumerate(rows)])
    return changes


def mesh_changes(setting, band_Hz, solid_runs, result):
    """Each check's mesh against the reference at h: the bending frequencies' relative
    changes (paired by MAC), label -> array; the largest of each a figure."""
    reference = solid_runs["h"]
    fine_Hz, fine_shapes = reference.bending(band_Hz)
    changes = {}
    for label, check in setting.get("checks", {}).items():
        coarse_Hz, coarse_shapes = solid_runs[label].bending(1.05 * band_Hz)
        pairs = solid.pair_by_mac(fine_shapes, coarse_shapes)
        changes[label] = np.array([coarse_Hz[j] / f - 1 if j is not None else np.nan
                                   for (j, _), f in zip(pairs, fine_Hz)])
        result.add(f"solid_change_{label.replace(' ', '_')}", Figure(
            float(np.max(np.abs(changes[label]))), check["tolerance"], "", "max",
            f"the 3D frequencies' largest change from the reference mesh ({reference.mesh.label()}) "
            f"to {solid_runs[label].mesh.label()}, bending modes up to the band"))
    return changes


def comparison_table(reference_Hz, thin_limit_Hz, curves, result):
    """Each bending mode: the 3D frequency, each theory's, their differences, the MACs."""
    header = ["mode", "3D Hz", "3D f_K Hz"]
    for theory in curves:
        header += [f"{theory} Hz", f"{theory} / 3D - 1", f"{theory} / target - 1", f"{theory} MAC"]
    rows = []
    for k in range(len(reference_Hz)):
        row = [k + 1, f"{reference_Hz[k]:.4f}", f"{thin_limit_Hz[k]:.4f}"]
        for c in curves.values():
            row += [f"{c['freq_Hz'][k]:.4f}", f"{100 * c['to_solid'][k]:+.3f} %",
                    f"{100 * c['to_target'][k]:+.4f} %", f"{c['mac'][k]:.5f}"]
        rows.append(row)
    targets = "; ".join(f"{t}: {c['against']}" for t, c in curves.items())
    result.table(f"graindamp fem against the 3D plate, bending modes up to the band (targets: {targets})",
                 header, rows)


def differences_plot(runner, name, result, reference_Hz, thin_limit_Hz, curves, theories):
    """Left: each theory's relative difference to the 3D plate (the model error), the model
    error graindamp states for it, and the 3D plate's own to its thin limit; right: each theory's |difference| to its target, with its
    tolerance."""
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4))
    left.plot(reference_Hz, 100 * (reference_Hz / thin_limit_Hz - 1), "k^", ms=4,
              label="3D at h / its thin limit f_K - 1")
    for k, (theory, c) in enumerate(curves.items()):
        left.plot(reference_Hz, 100 * c["to_solid"], "o-", color=f"C{k}", ms=4, lw=0.8,
                  label=f"fem {theory} / 3D - 1")
        # Kirchhoff's plate is too stiff (its error one-signed); Mindlin's either way.
        signs = (1,) if theory == "kirchhoff" else (1, -1)
        for sign in signs:
            left.plot(reference_Hz, sign * 100 * c["model_error"], ":", color=f"C{k}", lw=1,
                      label=(f"{theory}: the model error stated" + (" (+-)" if len(signs) > 1 else ""))
                      if sign > 0 else None)
        right.semilogy(reference_Hz, np.maximum(np.abs(c["to_target"]), 1e-7), "o-", color=f"C{k}",
                       ms=4, lw=0.8, label=f"fem {theory} against {c['against']}")
        right.axhline(theories[theory]["tolerance"], color=f"C{k}", ls="--", lw=0.8)
    left.axhline(0, color="0.5", lw=0.5)
    left.set_ylabel("relative difference (%)")
    right.set_ylabel("|relative difference| (dashed: tolerance)")
    for ax in (left, right):
        ax.set_xlabel("3D bending mode frequency (Hz)")
        ax.grid(True, which="both", lw=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(result.title[:140], fontsize=8)
    save_plot(runner, result, fig, name)
