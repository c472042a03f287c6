"""The `promise` kind: what Simulation/Accuracy (and Backend/Type = auto) promise on a
coupled scene, against a converged reference of the same scene."""
import math
import os

from ..common import read_json, run_slug, scene_of, settings
from ..figures import Figure
from ..statistics import mean_and_scatter


def promise_case(runner, name, spec, mode, folder, result):
    """What Simulation/Accuracy (and Backend/Type = auto) promise on a coupled scene: the
    (1,1) peak's frequency within the target, the input energy and the particles'
    dissipation within energy_multiple times it, against a converged reference of the same
    scene. Each scene is run on the reference, on auto at each target and on each backend at
    its defaults (held against auto's default target), each as the mean over the scene's
    `members` arrangements (Particles/Seed 1, 2, ...): a bed that the blows rearrange
    scatters from arrangement to arrangement, and the promise is on the plate's share. The
    scatter is measured on the scene itself, by the `scatter_run` over `scatter_members`
    arrangements, and a deviation of two means of M members holds within the promise plus
    two of its standard errors, 2 s sqrt(2 / M), s that scatter."""
    jobs = promise_jobs(runner, spec, folder)
    runner.progress = f"{name}: {len(jobs)} runs"
    done = runner.parallel(jobs)
    for scene_name in spec["scenes"]:
        scene_figures(spec, scene_name, done, result)


def members_of(spec, scene_name):
    """How many arrangements a scene's runs are the mean of."""
    return spec["members"].get(scene_name, 1)


def promise_jobs(runner, spec, folder):
    """Every scene on the reference and on each run, each with its members' seeds (the
    scatter run with scatter_members of them)."""
    base = {**spec.get("set", {}), "Output/Plots": "false", "Output/Particle interval": "0"}
    scene = scene_of(spec)
    runs = [("reference", spec["reference"])] + list(spec["runs"].items())
    jobs = {}
    for scene_name, scene_set in spec["scenes"].items():
        for run_name, run_set in runs:
            extra = spec["scatter_members"] if run_name == spec["scatter_run"] else 0
            for seed in range(1, max(members_of(spec, scene_name), extra) + 1):
                args = ["run", scene] + settings({**base, **scene_set, **run_set, "Particles/Seed": seed})
                jobs[(scene_name, run_name, seed)] = runner.job(
                    args, os.path.join(folder, scene_name, run_slug(run_name), f"seed-{seed}"))
    return jobs


def scene_figures(spec, scene_name, done, result):
    """One scene: each target's run against the reference, its three deviations as figures,
    within the promise plus two standard errors of the scatter; the scene's table."""
    m = members_of(spec, scene_name)
    multiple = spec["energy_multiple"]
    quantities = [("peak_Hz", "peak_frequency", "the (1,1) peak's frequency", 1),
                  ("input_J", "input_energy", "the hammer's input energy", multiple),
                  ("dissipated_particles_J", "particle_dissipation", "the particles' dissipation", multiple)]

    def figures_of(run_name, how_many):
        return promise_figures([done[(scene_name, run_name, seed)] for seed in range(1, how_many + 1)],
                               spec["sensor"], spec["peak_band"])

    ref = figures_of("reference", m)
    scatter = figures_of(spec["scatter_run"], spec["scatter_members"])
    allowance = {key: 2 * scatter[key][1] * math.sqrt(2 / m) for key, *_ in quantities}
    rows = [promise_row("reference", ref, ["", "", ""])]
    for run_name, target in spec["targets"].items():
        one = figures_of(run_name, m)
        key = f"{scene_name}_{run_slug(run_name).replace('.', '_')}"
        deviations = []
        for quantity, label, words, factor in quantities:
            deviation = abs(one[quantity][0] / ref[quantity][0] - 1)
            result.add(f"{key}_{label}_deviation_fraction",
                       Figure(deviation, factor * target + allowance[quantity], "", "max",
                              f"{words}, the mean of {m}, against the reference's: "
                              f"{factor:g} x the target {100 * target:g} % plus two standard errors "
                              f"of the arrangement's scatter ({100 * allowance[quantity]:.2f} %)"))
            deviations.append(f"{100 * deviation:.2f} %")
        rows.append(promise_row(run_name, one, deviations))
    result.table(f"{scene_name}: {spec['scene_notes'][scene_name]}; means of {m} arrangement"
                 f"{'s' if m > 1 else ''}; over {spec['scatter_members']} arrangements ({spec['scatter_run']}) "
                 f"the (1,1) peak scatters by {100 * scatter['peak_Hz'][1]:.2f} %, the input by "
                 f"{100 * scatter['input_J'][1]:.2f} %, the particles' dissipation by "
                 f"{100 * scatter['dissipated_particles_J'][1]:.2f} % (relative standard deviations)",
                 ["run", "backend", "(1,1) Hz", "input mJ", "particles' dissipation mJ",
                  "(1,1) deviation", "input deviation", "dissipation deviation", "wall s"], rows)


def promise_row(run_name, one, deviations):
    """A run's row of the scene's table: its means and its deviations from the reference."""
    return [run_name, one["backend"], f"{one['peak_Hz'][0]:.3f}", f"{1e3 * one['input_J'][0]:.4f}",
            f"{1e3 * one['dissipated_particles_J'][0]:.4f}"] + deviations + [f"{one['wall_s'][0]:.0f}"]


def peak_in(summary, sensor, band):
    """The strongest peak of a run's summary.json at `sensor` within band (low, high) Hz."""
    peaks = [q for q in summary["peaks"][sensor] if band[0] <= q["frequency_Hz"] <= band[1]]
    return max(peaks, key=lambda q: q["level_dB"]) if peaks else None


def promise_figures(folders, sensor, band):
    """A run's members (one folder each): the means of the (1,1) peak's frequency, the
    hammer's input energy and the particles' dissipation, each with its relative scatter
    over the members, and the mean wall time."""
    summaries = [read_json(os.path.join(f, "summary.json")) for f in folders]
    peaks = [peak_in(one, sensor, band) for one in summaries]
    columns = {"peak_Hz": [q["frequency_Hz"] if q else float("nan") for q in peaks],
               "input_J": [one["energy"]["input_J"] for one in summaries],
               "dissipated_particles_J": [one["energy"]["dissipated_particles_J"] for one in summaries]}
    figures = {key: mean_and_scatter(values) for key, values in columns.items()}
    figures["wall_s"] = mean_and_scatter([one["wall_time_s"] for one in summaries])
    figures["backend"] = summaries[0]["backend"]
    return figures
