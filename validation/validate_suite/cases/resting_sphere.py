"""The `resting_sphere` kind: a heavy sphere resting on the plate, gently excited, against
the Rayleigh-Ritz solver's accelerance of its linearised model."""
import math
import os
import subprocess

from ..common import read_json, scene_of, settings
from ..figures import Figure
from ..plate import plate_of, ritz_plate_args


def resting_sphere_case(runner, name, spec, mode, folder, result):
    """A heavy sphere resting on the plate, gently excited: linear about its rest, so the
    plate with a mass on the Hertz spring linearised at the sphere's weight,
    k = 3/2 W / delta_0 with delta_0 = (3 W / (4 E* sqrt(R)))^(2/3), and the sphere as a
    rigid body on its tangential spring, rocking under its weight, is its model; the
    Rayleigh-Ritz solver gives that model's accelerance (validation/ritz/ritz_response.h),
    and each backend's run is compared with it by `graindamp compare`. Each run's coupling
    defect is held against the energy it dissipated."""
    scene = scene_of(spec)
    os.makedirs(folder, exist_ok=True)
    csv = os.path.join(folder, "sphere.csv")
    x, y, r = spec["sphere"]["x_m"], spec["sphere"]["y_m"], spec["sphere"]["radius_m"]
    plate = plate_of(runner, scene, spec.get("set", {}), os.path.join(folder, "parameters"))
    p = read_json(os.path.join(folder, "parameters", "parameters.json"))
    value = lambda section, key: float(p[section][key]["value"])  # noqa: E731
    with open(csv, "w") as f:
        f.write(f"x_m,y_m,z_m\n{x},{y},{plate['h'] / 2 + r * 1.005}\n")
    base = {**spec.get("set", {}), "Particles/Count": "1", "Particles/Radius": str(r),
            "Particles/Arrangement": csv, "Output/Plots": "false", "Output/Particle interval": "0"}
    sphere = sphere_model(value, plate, r)
    ritz_folder = os.path.join(folder, "ritz")
    ritz_model_accelerance(runner, spec, value, plate, sphere, ritz_folder)
    jobs = {}
    for backend in spec["backends"]:
        args = ["run", scene] + settings({**base, "Backend/Type": backend, "Sensors/Points": f"s:{spec['sensor']}"})
        jobs[backend] = runner.job(args, os.path.join(folder, backend))
    runner.progress = f"{name}: {len(jobs)} runs"
    done = runner.parallel(jobs)
    band = value("Simulation", "Frequency band")
    rows = [backend_figures(runner, spec, backend, done[backend], ritz_folder, band, sphere, result)
            for backend in spec["backends"]]
    result.table(f"Against the Ritz model (m = {1000 * sphere['m']:.1f} g on k = {sphere['k']:.4g} N/m, "
                 f"k_t = {sphere['k_t']:.4g} N/m, delta_0 = {1e6 * sphere['delta0']:.3f} µm; "
                 "bases of 24 and 28 Legendre terms, extrapolated as N^-2)",
                 ["backend", "worst peak frequency", "unmatched", "peaks Hz (Ritz / backend)",
                  "largest overlap / delta_0", "coupling defect J", "dissipated J", "defect / dissipated",
                  "wall s"], rows)


def sphere_model(value, plate, r):
    """The resting sphere's linear model: its mass m, the Hertz spring k linearised at its
    weight and the static overlap delta0 there; its tangential spring (Mindlin,
    8 G* sqrt(R delta_0)) k_t, and `rocking`, the Ritz oscillator's rotary inertia, k_t,
    weight and lever about the contact point: the rocking and sliding modes the DEM's
    contact moves."""
    rho, E = value("Particles", "Density"), value("Particles", "Young's modulus")
    nu = value("Particles", "Poisson's ratio")
    g = value("Simulation", "Gravity")
    m = rho * 4 / 3 * math.pi * r ** 3
    e_star = 1 / ((1 - nu ** 2) / E + (1 - plate["nu"] ** 2) / plate["E"])
    delta0 = (3 * m * g / (4 * e_star * math.sqrt(r))) ** (2 / 3)
    k = 1.5 * m * g / delta0
    g_sphere, g_plate = value("Particles", "Shear modulus"), plate["E"] / (2 * (1 + plate["nu"]))
    g_star = 1 / ((2 - nu) / g_sphere + (2 - plate["nu"]) / g_plate)
    k_t = 8 * g_star * math.sqrt(r * delta0)
    rocking = f"{0.4 * m * r ** 2},{k_t},{m * g},{r - delta0}"
    return {"m": m, "k": k, "delta0": delta0, "k_t": k_t, "rocking": rocking}


def ritz_model_accelerance(runner, spec, value, plate, sphere, ritz_folder):
    """The model's accelerance by validation/ritz's ritz_accelerance, written as a run's
    accelerance.csv into ritz_folder (with its log), for `graindamp compare`."""
    x, y = spec["sphere"]["x_m"], spec["sphere"]["y_m"]
    sensor = [float(v) for v in spec["sensor"].split(",")]
    hammer = [float(spec["set"]["Excitation/Position x"]), float(spec["set"]["Excitation/Position y"])]
    record = float(spec["set"]["Simulation/End time"])
    os.makedirs(ritz_folder, exist_ok=True)
    ritz_accelerance = os.path.join(os.path.dirname(runner.ritz), "ritz_accelerance")
    with open(os.path.join(ritz_folder, "accelerance.csv"), "w") as out, \
            open(os.path.join(ritz_folder, "log.txt"), "w") as log:
        subprocess.run([ritz_accelerance] + ritz_plate_args(plate)
                       + ["--mu", str(value("Plate", "Mass damping")),
                          "--xi", str(value("Plate", "Stiffness damping")),
                          "--cd", str(value("Plate", "Corner spring damping")),
                          "--oscillator", f"{x},{y},{sphere['m']},{sphere['k']},{sphere['rocking']}",
                          "--sensor", f"{sensor[0]},{sensor[1]}", "--hammer", f"{hammer[0]},{hammer[1]}",
                          "--df", str(1 / record), "--fmax", str(value("Simulation", "Frequency band"))],
                       stdout=out, stderr=log, check=True)


def backend_figures(runner, spec, backend, where, ritz_folder, band, sphere, result):
    """One backend's run against the Ritz model: its peaks, energy balance, coupling defect
    and largest overlap as figures; returns its row of the table."""
    summary = read_json(os.path.join(where, "summary.json"))
    out = os.path.join(where, "comparison")
    runner.graindamp_command(["compare", ritz_folder, where, "--curve", "s", "--no-plots",
                              "--band", f"20:{band}"], out)
    c = read_json(os.path.join(out, "comparison.json"))
    result.add(f"{backend}_worst_peak_frequency_error",
               Figure(c["worst_peak_frequency_error"], spec["tolerance"][backend], "", "max",
                      "every prominent peak against the Ritz model's"))
    result.add(f"{backend}_unmatched_peaks", Figure(c["unmatched_peaks"], 0, "peaks"))
    result.add(f"{backend}_balance_error", Figure(summary["energy"]["balance_error"], spec["balance_tolerance"]))
    energy = summary["energy"]
    defect = abs(energy["coupling_defect_J"]) / max(energy["dissipated_J"], 1e-300)
    result.add(f"{backend}_defect_over_dissipated",
               Figure(defect, spec.get("defect_over_dissipated_tolerance", 1e-3), "", "max",
                      "|coupling defect| against the energy the run dissipated"))
    overlap = summary["contacts"]["max_overlap_m"] / sphere["delta0"]
    result.add(f"{backend}_overlap_over_static", Figure(abs(overlap - 1), 0.01, "", "max",
                                                       "the largest overlap against delta_0: linear"))
    return [backend, f"{100 * c['worst_peak_frequency_error']:.3f} %", c["unmatched_peaks"],
            " ".join(f"{q['reference_frequency_Hz']:.2f}/{q['other_frequency_Hz']:.2f}" for q in c["peaks"]
                     if q["other_frequency_Hz"] is not None), f"{overlap:.4f}",
            f"{energy['coupling_defect_J']:.2e}", f"{energy['dissipated_J']:.2e}", f"{defect:.1e}",
            f"{summary['wall_time_s']:.1f}"]
