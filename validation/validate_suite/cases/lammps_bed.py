"""The `lammps_bed` kind: a shaken bed in graindamp and in LAMMPS GRANULAR, a peer code,
from the same state: the mean kinetic energy over a window, and each code's speed."""
import math
import os
import shutil
import subprocess
import sys
import time

import matplotlib.pyplot as plt

from ..common import read_json, scene_of, settings
from ..figures import Figure
from ..plots import save_plot

# LAMMPS's Tsuji damping reads a restitution e and damps with alpha = this polynomial of e
# (pair_granular.cpp, fix_wall_gran.cpp); it is inverted to give graindamp's alpha.
LAMMPS_TSUJI = (1.2728, -4.2783, 11.087, -22.348, 27.467, -18.022, 4.8218)


def lammps_bed_case(runner, name, spec, mode, folder, result):
    """The scene's bed settled once by graindamp; from its particles.csv at t = 0 (the
    start of the shaking), the same bed shaken in graindamp and in LAMMPS (pair granular
    hertz/material, damping tsuji, tangential mindlin, rolling sds; fix wall/gran granular
    for the floor, the lid and the walls, wiggling as the rigid floor moves), with the same
    step, one core each, side by side. The mean kinetic energy (translation and rotation)
    over the window of both, within the tolerance; particle-steps per second of both.
    Before that, a head-on impact of each pair type and of each species on a wall in LAMMPS
    checks that its damping is graindamp's: its restitution against e(alpha)."""
    lmp = shutil.which(spec.get("lammps", "lmp"))
    if lmp is None:
        raise RuntimeError(f"LAMMPS ({spec.get('lammps', 'lmp')}) is not installed: scripts/setup "
                           "installs Debian's lammps package")
    scene = scene_of(spec)
    os.makedirs(folder, exist_ok=True)
    runner.graindamp_command(["parameters", scene, "--json"] + settings(spec.get("set", {})),
                             os.path.join(folder, "parameters"))
    runner.graindamp_command(["parameters", "--json"], os.path.join(folder, "defaults"))
    bed = bed_of(read_json(os.path.join(folder, "parameters", "parameters.json")),
                 read_json(os.path.join(folder, "defaults", "parameters.json")))
    sample = spec["sample_interval_s"]
    base = {**spec.get("set", {}), "Output/Plots": "false"}
    settled = os.path.join(folder, "settled")
    runner.say(f"{name}: settling the bed")
    runner.graindamp_command(["run", scene] + settings({**base, "Simulation/End time": sample,
                                                         "Output/Particle interval": sample}), settled)
    start = [row for row in read_particles(os.path.join(settled, "particles.csv")) if row["time_s"] == 0]
    start_csv = write_start(start, os.path.join(folder, "start.csv"))
    laws = contact_laws(bed, start)
    runner.say(f"{name}: LAMMPS's impacts")
    impact_figures(lmp, bed, laws, os.path.join(folder, "impacts"), spec, result)

    shaken = os.path.join(folder, "graindamp")
    args = ["run", scene] + settings({**base, "Particles/Arrangement": start_csv,
                                      "Particles/Arrangement time": "0", "Simulation/Settling time": "0",
                                      "Simulation/End time": spec["end_s"],
                                      "Output/Particle interval": sample})
    lammps_folder = os.path.join(folder, "lammps")
    write_lammps_bed(lammps_folder, bed, laws, start, spec)
    jobs = {"graindamp": lambda: timed(lambda: run_graindamp(runner, args, shaken)),
            "lammps": lambda: timed(lambda: run_lammps(lmp, lammps_folder, "in.bed"))}
    runner.progress = f"{name}: graindamp and LAMMPS"
    load = os.getloadavg()[0]
    done = runner.parallel(jobs)
    done["load"] = (load, os.getloadavg()[0])
    bed_figures(runner, name, spec, bed, shaken, lammps_folder, done, len(start), result)


# -- The scene ---------------------------------------------------------------------------

def bed_of(p, defaults):
    """What the comparison needs of the scene, from graindamp's parameters.json p (and
    `defaults`, the same without a scene: a coefficient that may be left unset counts as
    set where it differs from its default): the species (1 the Particles section itself,
    2.. its Species N subsections with a Count), the pair coefficients of unlike species,
    the floor's and walls' material, the container, the floor's motion, gravity and the
    step."""
    value = lambda section, key: float(section[key]["value"])  # noqa: E731
    particles, unset = p["Particles"], defaults["Particles"]
    species = [species_of(particles, unset, 1)]
    for n in range(2, 10):
        own = particles.get(f"Species {n}")
        if own is None:
            break
        if int(value(own, "Count")) > 0:
            species.append(species_of(own, unset[f"Species {n}"], n))
    plate, container, rigid = p["Plate"], p["Container"], p["Backend"]["Rigid"]
    half_x, half_y = 0.5 * value(container, "Size x"), 0.5 * value(container, "Size y")
    cx = value(plate, "Length x") / 2 if container["Position x"]["value"] == "center" else value(container, "Position x")
    cy = value(plate, "Length y") / 2 if container["Position y"]["value"] == "center" else value(container, "Position y")
    E_w, nu_w = value(plate, "Young's modulus"), value(plate, "Poisson's ratio")
    pairs = {key: (particles[key], unset[key]) for key in particles if key.startswith("Pair ")}
    return {"species": species, "pairs": pairs,
            "wall": {"E": E_w, "nu": nu_w, "G": E_w / (2 * (1 + nu_w))},
            "floor_z": value(plate, "Thickness") / 2, "height": value(container, "Height"),
            "x": (cx - half_x, cx + half_x), "y": (cy - half_y, cy + half_y),
            "amplitude": value(rigid, "Motion amplitude"), "frequency": value(rigid, "Motion frequency"),
            "g": value(p["Simulation"], "Gravity"), "dt": value(p["Simulation"], "Time step")}


def species_of(section, unset, number):
    """One species: its count, material, mean radius and mass, and its own coefficients
    (against itself and against the boundaries); `unset` its section's defaults."""
    value = lambda s, key: float(s[key]["value"])  # noqa: E731
    size = section.get("Size")
    distribution = size["Distribution"]["value"] if size else "single"
    if distribution == "uniform":
        r0, r1 = value(size, "Minimum radius"), value(size, "Maximum radius")
        radius, cube = (r0 + r1) / 2, (r1 ** 4 - r0 ** 4) / (4 * (r1 - r0)) if r1 > r0 else r0 ** 3
    elif distribution == "single":
        radius = value(section, "Radius")
        cube = radius ** 3
    else:
        raise ValueError(f"Particles size distribution '{distribution}': the case reads single and uniform")
    tsuji, rolling = section["Tsuji"], section["Rolling"]
    plate_rolling = rolling["Plate friction coefficient"]["value"]
    rho = value(section, "Density")
    return {"number": number, "count": int(value(section, "Count")), "rho": rho,
            "E": value(section, "Young's modulus"), "G": value(section, "Shear modulus"),
            "nu": value(section, "Poisson's ratio"), "radius": radius,
            "mass": rho * 4 / 3 * math.pi * cube,
            "alpha": tsuji_alpha(value(tsuji, "Damping coefficient"), value(tsuji, "Restitution")),
            "alpha_wall": tsuji_alpha(value(tsuji, "Plate damping coefficient"), value(tsuji, "Plate restitution")),
            "mu": value(section["Mindlin"], "Friction coefficient"),
            "mu_r": value(rolling, "Friction coefficient"),
            # The plate's coefficient is the particles' unless set.
            "mu_r_wall": (float(plate_rolling) if plate_rolling != unset["Rolling"]["Plate friction coefficient"]["value"]
                          else value(rolling, "Friction coefficient")),
            "rolling_stiffness_ratio": value(rolling, "Stiffness ratio"),
            "rolling_damping_ratio": value(rolling, "Damping ratio")}


def tsuji_alpha(alpha, restitution):
    """graindamp's alpha: the damping coefficient, or the one whose impact has the
    restitution when that is set."""
    return alpha_of_restitution(restitution) if restitution > 0 else alpha


# -- The contact laws of both codes ------------------------------------------------------

def contact_laws(bed, start):
    """Each pair type's (i, j with i <= j, species numbers) and each species' wall law as
    graindamp has it and as LAMMPS is given it. graindamp (theory.md): F = 4/3 E* sqrt(R*)
    delta^3/2, E* = 1/((1-nu1^2)/E1 + (1-nu2^2)/E2); dashpot alpha sqrt(m* k_n) delta^1/4;
    Mindlin k_t = 8 G* sqrt(R* delta), G* = 1/((2-nu1)/G1 + (2-nu2)/G2), the same dashpot;
    rolling k_r = ratio k_t(delta), gamma_r = ratio c(delta). LAMMPS's hertz/material takes
    E and nu and uses E* = E/(2(1-nu^2)) for a pair (E/(2(1-nu)) for a wall, fix_wall_gran's
    formula): both are E/2 at nu = 0, so it is given E = 2 E*, nu = 0. Mindlin's k_t is
    given as 8 G* (LAMMPS's NULL would take G from E and nu, not graindamp's G), its dashpot
    as 1 times the normal one. Tsuji: the restitution whose polynomial is graindamp's alpha.
    Rolling sds: a constant spring and dashpot, graindamp's k_r and gamma_r averaged over
    the contacts of that type in the settled bed `start` (graindamp's rows at t = 0), or at
    the overlap under the lighter particle's weight where the bed has none."""
    species, wall = bed["species"], bed["wall"]
    contacts = settled_contacts(bed, start)
    laws = {}
    for a in species:
        for b in species:
            if a["number"] > b["number"]:
                continue
            c = pair_coefficients(bed, a, b)
            E = 1 / ((1 - a["nu"] ** 2) / a["E"] + (1 - b["nu"] ** 2) / b["E"])
            G = 1 / ((2 - a["nu"]) / a["G"] + (2 - b["nu"]) / b["G"])
            R = a["radius"] * b["radius"] / (a["radius"] + b["radius"])
            m = a["mass"] * b["mass"] / (a["mass"] + b["mass"])
            key = (a["number"], b["number"])
            weight = min(a["mass"], b["mass"]) * bed["g"]
            laws[key] = law(E, G, R, m, c, contacts.get(key, []), weight)
    for a in species:
        E = 1 / ((1 - a["nu"] ** 2) / a["E"] + (1 - wall["nu"] ** 2) / wall["E"])
        G = 1 / ((2 - a["nu"]) / a["G"] + (2 - wall["nu"]) / wall["G"])
        key = ("wall", a["number"])
        c = {"alpha": a["alpha_wall"], "mu": a["mu"], "mu_r": a["mu_r_wall"],
             "stiffness_ratio": a["rolling_stiffness_ratio"], "damping_ratio": a["rolling_damping_ratio"]}
        laws[key] = law(E, G, a["radius"], a["mass"], c, contacts.get(key, []), a["mass"] * bed["g"])
    return laws


def settled_contacts(bed, start):
    """The settled bed's contacts, (R*, m*, overlap) each, by law: pairs found through cells
    of the largest diameter, and the floor, lid and walls (the floor at rest at t = 0)."""
    rho = {s["number"]: s["rho"] for s in bed["species"]}
    mass = [rho[p["species"]] * 4 / 3 * math.pi * p["radius_m"] ** 3 for p in start]
    size = 2 * max(p["radius_m"] for p in start)
    cells = {}
    for k, p in enumerate(start):
        cells.setdefault((int(p["x_m"] // size), int(p["y_m"] // size), int(p["z_m"] // size)), []).append(k)
    found = {}
    for (cx, cy, cz), members in cells.items():
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for dz in (-1, 0, 1):
                    for j in cells.get((cx + dx, cy + dy, cz + dz), []):
                        for i in members:
                            if i >= j:
                                continue
                            a, b = start[i], start[j]
                            gap = math.dist((a["x_m"], a["y_m"], a["z_m"]), (b["x_m"], b["y_m"], b["z_m"]))
                            overlap = a["radius_m"] + b["radius_m"] - gap
                            if overlap > 0:
                                key = tuple(sorted((a["species"], b["species"])))
                                found.setdefault(key, []).append(
                                    (a["radius_m"] * b["radius_m"] / (a["radius_m"] + b["radius_m"]),
                                     mass[i] * mass[j] / (mass[i] + mass[j]), overlap))
    (x0, x1), (y0, y1) = bed["x"], bed["y"]
    floor, lid = bed["floor_z"], bed["floor_z"] + bed["height"]
    for k, p in enumerate(start):
        r = p["radius_m"]
        for overlap in (r - (p["z_m"] - floor), r - (lid - p["z_m"]), r - (p["x_m"] - x0), r - (x1 - p["x_m"]),
                        r - (p["y_m"] - y0), r - (y1 - p["y_m"])):
            if overlap > 0:
                found.setdefault(("wall", p["species"]), []).append((r, mass[k], overlap))
    return found


def pair_coefficients(bed, a, b):
    """The coefficients of a pair of species (alpha, mu, mu_r, the rolling spring's and
    dashpot's ratios): a species' own against itself; an unlike pair's from its Pair i-j
    section where set, the rest mixed as graindamp mixes them: the harmonic mean of the
    alphas, the geometric mean of the frictions, the mean of the ratios. A Pair value is
    taken as set when it differs from its default (parameters.json says no more)."""
    if a["number"] == b["number"]:
        return {"alpha": a["alpha"], "mu": a["mu"], "mu_r": a["mu_r"],
                "stiffness_ratio": a["rolling_stiffness_ratio"], "damping_ratio": a["rolling_damping_ratio"]}
    c = {"alpha": 2 * a["alpha"] * b["alpha"] / (a["alpha"] + b["alpha"]) if a["alpha"] > 0 and b["alpha"] > 0 else 0.0,
         "mu": math.sqrt(a["mu"] * b["mu"]), "mu_r": math.sqrt(a["mu_r"] * b["mu_r"]),
         "stiffness_ratio": (a["rolling_stiffness_ratio"] + b["rolling_stiffness_ratio"]) / 2,
         "damping_ratio": (a["rolling_damping_ratio"] + b["rolling_damping_ratio"]) / 2}
    own, unset = bed["pairs"].get(f"Pair {a['number']}-{b['number']}", (None, None))
    if own:
        def given(section, key):
            entry = own[section][key]["value"]
            return float(entry) if entry != unset[section][key]["value"] else None
        for key, (section, name) in {"alpha": ("Tsuji", "Damping coefficient"),
                                     "mu": ("Mindlin", "Friction coefficient"),
                                     "mu_r": ("Rolling", "Friction coefficient"),
                                     "stiffness_ratio": ("Rolling", "Stiffness ratio"),
                                     "damping_ratio": ("Rolling", "Damping ratio")}.items():
            if given(section, name) is not None:
                c[key] = given(section, name)
        if given("Tsuji", "Restitution"):
            c["alpha"] = alpha_of_restitution(given("Tsuji", "Restitution"))
    return c


def law(E, G, R, m, c, contacts, weight):
    """One pair type's law in both codes' terms (see contact_laws): R and m at the species'
    mean radii, c its coefficients (pair_coefficients); the rolling spring and dashpot
    graindamp's averaged over `contacts` (R*, m*, overlap), or at the overlap under
    `weight` without any."""
    k_n = 4 / 3 * E * math.sqrt(R)
    found = len(contacts)
    if not contacts:
        contacts = [(R, m, (weight / k_n) ** (2 / 3))]
    spring = sum(math.sqrt(r * d) for r, _, d in contacts) / len(contacts)
    dashpot = sum(c["alpha"] * math.sqrt(mass * 4 / 3 * E * math.sqrt(r)) * d ** 0.25
                  for r, mass, d in contacts) / len(contacts)
    return {"E_star": E, "G_star": G, "R": R, "m": m, "alpha": c["alpha"], "mu": c["mu"], "mu_r": c["mu_r"],
            "contacts": found, "overlap": sum(d for _, _, d in contacts) / len(contacts),
            "k_roll": c["stiffness_ratio"] * 8 * G * spring, "gamma_roll": c["damping_ratio"] * dashpot,
            "lammps_restitution": lammps_restitution_for(c["alpha"])}


def lammps_coefficients(law):
    """A law as LAMMPS's granular keywords (pair_coeff and fix wall/gran granular alike)."""
    words = (f"hertz/material {2 * law['E_star']:.10g} {law['lammps_restitution']:.12g} 0 damping tsuji "
             f"tangential mindlin {8 * law['G_star']:.10g} 1.0 {law['mu']:.10g}")
    if law["mu_r"] > 0:
        words += f" rolling sds {law['k_roll']:.10g} {law['gamma_roll']:.10g} {law['mu_r']:.10g}"
    return words + " limit_damping"


def lammps_polynomial(e):
    return sum(c * e ** k for k, c in enumerate(LAMMPS_TSUJI))


def lammps_restitution_for(alpha):
    """The restitution LAMMPS must be given for its damping to be alpha: the polynomial falls
    from 1.2728 at e = 0 to 0.0003 at e = 1, inverted by bisection."""
    if not lammps_polynomial(1.0) <= alpha <= lammps_polynomial(0.0):
        raise ValueError(f"a Tsuji alpha of {alpha} is outside LAMMPS's polynomial's range "
                         f"[{lammps_polynomial(1.0):.4g}, {lammps_polynomial(0.0):.4g}]")
    low, high = 0.0, 1.0
    for _ in range(80):
        mid = (low + high) / 2
        low, high = (mid, high) if lammps_polynomial(mid) > alpha else (low, mid)
    return (low + high) / 2


def hertz_tsuji_restitution(alpha, h=2e-4):
    """The restitution of an impact under Hertz and Tsuji's dashpot, which depends on alpha
    alone (theory.md): s'' = -max(0, s^3/2 + alpha s^1/4 s'), s(0) = 0, s'(0) = 1, integrated
    by RK4; e = -s' when s is back at 0 (interpolated)."""
    def accel(s, v):
        return -max(0.0, s ** 1.5 + alpha * s ** 0.25 * v) if s > 0 else 0.0
    s, v = 0.0, 1.0
    while True:
        k1s, k1v = v, accel(s, v)
        k2s, k2v = v + h / 2 * k1v, accel(s + h / 2 * k1s, v + h / 2 * k1v)
        k3s, k3v = v + h / 2 * k2v, accel(s + h / 2 * k2s, v + h / 2 * k2v)
        k4s, k4v = v + h * k3v, accel(s + h * k3s, v + h * k3v)
        s_new = s + h / 6 * (k1s + 2 * k2s + 2 * k3s + k4s)
        v_new = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v)
        if s_new <= 0:
            return -(v + (v_new - v) * s / (s - s_new))
        s, v = s_new, v_new


def alpha_of_restitution(e):
    """The alpha whose impact has restitution e (the restitution falls with alpha)."""
    low, high = 0.0, 100.0
    for _ in range(50):
        mid = (low + high) / 2
        low, high = (mid, high) if hertz_tsuji_restitution(mid, 1e-3) > e else (low, mid)
    return (low + high) / 2


# -- LAMMPS --------------------------------------------------------------------------------

def run_lammps(lmp, folder, script):
    """lmp -in SCRIPT in FOLDER, on one core; its log in log.lammps."""
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    with open(os.path.join(folder, "screen.txt"), "w") as screen:
        status = subprocess.run([lmp, "-in", script, "-log", "log.lammps", "-nocite"], cwd=folder,
                                stdout=screen, stderr=subprocess.STDOUT, env=env).returncode
    if status != 0:
        with open(os.path.join(folder, "screen.txt")) as f:
            tail = f.read()[-1500:]
        raise RuntimeError(f"LAMMPS exited with {status} (in {folder}):\n{tail}")
    return folder


def run_graindamp(runner, args, folder):
    """graindamp ARGS --output FOLDER on one thread (the peer runs on one core too)."""
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "log.txt"), "w") as log:
        status = subprocess.run([runner.graindamp] + args + ["--output", folder, "--threads", "1"],
                                stdout=log, stderr=subprocess.STDOUT).returncode
    if status != 0:
        with open(os.path.join(folder, "log.txt")) as log:
            tail = log.read()[-1500:]
        raise RuntimeError(f"graindamp {' '.join(args[:2])} exited with {status} (in {folder}):\n{tail}")
    return folder


def timed(call):
    """call() and its wall time (s)."""
    start = time.monotonic()
    folder = call()
    return folder, time.monotonic() - start


LAMMPS_HEAD = """# Written by validation/validate_suite/cases/lammps_bed.py (graindamp validate).
units si
atom_style sphere
atom_modify map array
boundary f f f
newton on
comm_modify vel yes
"""


def write_lammps_bed(folder, bed, laws, start, spec):
    """The bed's data file (atom_style sphere: id type diameter density x y z, and the
    velocities and spins) from graindamp's rows at t = 0, and the input script: the pair
    laws, a wall/gran fix per species for the floor and lid, the x walls and the y walls,
    all wiggling in z as the rigid floor moves, z = floor + A sin(2 pi f t) from t = 0 (the
    wiggle is lo + A - A cos(2 pi f t'): started a quarter period before t = 0, by
    reset_timestep, with lo = floor - A); gravity; nve/sphere; the kinetic energy at the
    sample interval."""
    os.makedirs(folder, exist_ok=True)
    species = {s["number"]: s for s in bed["species"]}
    A, f, dt = bed["amplitude"], bed["frequency"], bed["dt"]
    (x0, x1), (y0, y1) = bed["x"], bed["y"]
    floor, lid = bed["floor_z"], bed["floor_z"] + bed["height"]
    margin = 2 * max(s["radius"] for s in bed["species"]) + 2 * A
    with open(os.path.join(folder, "bed.data"), "w") as d:
        d.write(f"graindamp's settled bed at t = 0 (lammps_bed)\n\n{len(start)} atoms\n{len(species)} atom types\n\n"
                f"{x0 - margin:.10g} {x1 + margin:.10g} xlo xhi\n{y0 - margin:.10g} {y1 + margin:.10g} ylo yhi\n"
                f"{floor - margin:.10g} {lid + margin:.10g} zlo zhi\n\nAtoms # sphere\n\n")
        for row in start:
            s = species[row["species"]]
            d.write(f"{row['id'] + 1} {row['species']} {2 * row['radius_m']:.10g} {s['rho']:.10g} "
                    f"{row['x_m']:.10g} {row['y_m']:.10g} {row['z_m']:.10g}\n")
        d.write("\nVelocities\n\n")
        for row in start:
            d.write(f"{row['id'] + 1} " + " ".join(f"{row[k]:.10g}" for k in
                    ("vx_m_s", "vy_m_s", "vz_m_s", "wx_rad_s", "wy_rad_s", "wz_rad_s")) + "\n")
    sample = round(spec["sample_interval_s"] / dt)
    quarter = round(1 / (4 * f * dt)) if f > 0 else 0
    if f > 0 and (abs(quarter * dt * 4 * f - 1) > 1e-9 or quarter % sample):
        raise ValueError(f"the floor's quarter period is {1 / (4 * f)} s: LAMMPS starts its wiggle a quarter "
                         f"period early, a whole number of steps ({dt} s) and of samples")
    steps = round(spec["end_s"] / dt)
    wiggle = f" wiggle z {A:.10g} {1 / f:.10g}" if A > 0 and f > 0 else ""
    lines = [LAMMPS_HEAD, "read_data bed.data", "pair_style granular"]
    for (i, j), one in laws.items():
        if i != "wall":
            lines.append(f"pair_coeff {i} {j} {lammps_coefficients(one)}")
    lines += [f"neighbor {spec.get('lammps_skin_m', 0.0004)} bin", "neigh_modify delay 0 every 1 check yes"]
    for n in species:
        words = lammps_coefficients(laws[("wall", n)])
        lines += [f"group species_{n} type {n}",
                  f"fix floor_{n} species_{n} wall/gran granular {words} zplane {floor - A:.10g} {lid - A:.10g}{wiggle}",
                  f"fix walls_x_{n} species_{n} wall/gran granular {words} xplane {x0:.10g} {x1:.10g}{wiggle}",
                  f"fix walls_y_{n} species_{n} wall/gran granular {words} yplane {y0:.10g} {y1:.10g}{wiggle}"]
    lines += [f"fix gravity all gravity {bed['g']:.10g} vector 0 0 -1", "fix move all nve/sphere",
              "compute translation all ke", "compute rotation all erotate/sphere",
              f"timestep {dt:.10g}", "thermo_style custom step time c_translation c_rotation",
              "thermo_modify norm no lost error flush yes format float %.10g", f"thermo {sample}",
              f"reset_timestep {quarter}", f"run {steps}", ""]
    with open(os.path.join(folder, "in.bed"), "w") as script:
        script.write("\n".join(lines))


def read_lammps_log(folder):
    """The thermo rows (time, translational and rotational kinetic energy) of the run and
    its loop: (seconds, steps, atoms)."""
    rows, loop, reading = [], None, False
    with open(os.path.join(folder, "log.lammps")) as log:
        for line in log:
            words = line.split()
            if words[:2] == ["Step", "Time"]:
                reading = True
            elif line.startswith("Loop time of"):
                reading = False
                loop = (float(words[3]), int(words[8]), int(words[11]))
            elif reading and len(words) == 4:
                try:
                    rows.append((float(words[1]), float(words[2]), float(words[3])))
                except ValueError:  # a warning among the rows
                    pass
    if loop is None:
        raise RuntimeError(f"no 'Loop time' line in {folder}/log.lammps")
    return rows, loop


def impact_figures(lmp, bed, laws, folder, spec, result):
    """Each law's head-on impact at impact_speed_m_s in LAMMPS (spheres of their species'
    mean radius, no gravity, a tenth of the bed's step): its restitution against
    graindamp's e(alpha), the check that LAMMPS's dashpot is graindamp's."""
    v = spec.get("impact_speed_m_s", 0.2)
    rows = []
    for key, one in laws.items():
        label = f"wall_{key[1]}" if key[0] == "wall" else f"pair_{key[0]}_{key[1]}"
        where = os.path.join(folder, label)
        write_impact(where, bed, laws, key, v)
        run_lammps(lmp, where, "in.impact")
        with open(os.path.join(where, "screen.txt")) as screen:
            after = [float(line.split()[1]) for line in screen if line.startswith("RESTITUTION")][0]
        e_lammps, e_graindamp = after / v, hertz_tsuji_restitution(one["alpha"])
        result.add(f"{label}_restitution_difference",
                   Figure(abs(e_lammps / e_graindamp - 1), spec["tolerance"]["restitution"], "", "max",
                          f"LAMMPS's restitution of a head-on impact at {v} m/s ({label.replace('_', ' ')}) "
                          "against graindamp's e(alpha)"))
        rows.append([label.replace("_", " "), f"{one['alpha']:.4g}", f"{one['lammps_restitution']:.4f}",
                     f"{e_graindamp:.4f}", f"{e_lammps:.4f}", f"{one['E_star']:.4g}", f"{one['G_star']:.4g}",
                     f"{1e3 * one['R']:.3g}", one["contacts"], f"{1e6 * one['overlap']:.3g}", f"{one['k_roll']:.4g}",
                     f"{one['gamma_roll']:.4g}"])
    result.table("The contact laws: graindamp's alpha, the restitution LAMMPS is given for it (its polynomial's "
                 "inverse) and the restitution of an impact at "
                 f"{v} m/s (graindamp's e(alpha), LAMMPS's measured); E*, G* (Pa) and R* (mm, at the species' "
                 "mean radii); the rolling spring and dashpot given to LAMMPS: graindamp's averaged over the "
                 "settled bed's contacts of the type (their number and mean overlap)",
                 ["pair", "alpha", "LAMMPS e input", "e graindamp", "e LAMMPS", "E*", "G*", "R* mm",
                  "contacts", "overlap µm", "k_roll N/m", "gamma_roll N s/m"], rows)


def write_impact(folder, bed, laws, key, v):
    """The input of one impact: two spheres of the pair's species closing at v along x (the
    centre of mass at rest), or one sphere falling at v on a zplane wall; 1 % of the radii
    apart; run for the approach and three elastic contact times; the closing speed after it
    printed as RESTITUTION."""
    os.makedirs(folder, exist_ok=True)
    species = {s["number"]: s for s in bed["species"]}
    one, dt = laws[key], bed["dt"] / 10
    lines = [LAMMPS_HEAD, "region box block -0.05 0.05 -0.05 0.05 -0.05 0.05",
             f"create_box {len(species)} box"]
    if key[0] == "wall":
        s = species[key[1]]
        gap = 0.01 * s["radius"]
        lines += [f"create_atoms {s['number']} single 0 0 {s['radius'] + gap:.10g}",
                  f"set atom 1 diameter {2 * s['radius']:.10g} density {s['rho']:.10g}",
                  f"velocity all set 0 0 {-v}",
                  f"fix wall all wall/gran granular {lammps_coefficients(one)} zplane 0 NULL"]
        after = "vz[1]"
    else:
        a, b = species[key[0]], species[key[1]]
        gap = 0.01 * (a["radius"] + b["radius"])
        share = a["mass"] / (a["mass"] + b["mass"])
        lines += [f"create_atoms {a['number']} single {-a['radius'] - gap / 2:.10g} 0 0",
                  f"create_atoms {b['number']} single {b['radius'] + gap / 2:.10g} 0 0",
                  f"set atom 1 diameter {2 * a['radius']:.10g} density {a['rho']:.10g}",
                  f"set atom 2 diameter {2 * b['radius']:.10g} density {b['rho']:.10g}",
                  f"set atom 1 vx {v * (1 - share):.10g}", f"set atom 2 vx {-v * share:.10g}"]
        after = "vx[2]-vx[1]"
    lines.append("pair_style granular")
    lines += [f"pair_coeff {i} {j} {lammps_coefficients(law)}" for (i, j), law in laws.items() if i != "wall"]
    contact = 2.868 * (one["m"] ** 2 / (one["R"] * one["E_star"] ** 2 * v)) ** 0.2
    lines += ["neighbor 0.001 bin", "fix move all nve/sphere", f"timestep {dt:.10g}",
              f"variable after equal {after}", f"run {math.ceil((gap / v + 3 * contact) / dt)}",
              'print "RESTITUTION ${after}"', ""]
    with open(os.path.join(folder, "in.impact"), "w") as script:
        script.write("\n".join(lines))


# -- The comparison ------------------------------------------------------------------------

def read_particles(path):
    """A particles.csv: its rows as dicts of numbers (id and species as integers; species 1
    when the file has none)."""
    with open(path) as f:
        header = f.readline().strip().split(",")
        rows = []
        for line in f:
            row = dict(zip(header, (float(w) for w in line.split(","))))
            row["id"], row["species"] = int(row["id"]), int(row.get("species", 1))
            rows.append(row)
    return rows


def write_start(rows, path):
    """The settled bed at t = 0 as an arrangement for graindamp, in particles.csv's columns,
    and returns its path. Subnormal numbers (velocities that the settling's drag took to
    1e-315) are written as 0: graindamp's CSV reader refuses them (strtod's ERANGE), and
    LAMMPS is given the same rows."""
    columns = ["time_s", "id", "x_m", "y_m", "z_m", "vx_m_s", "vy_m_s", "vz_m_s", "wx_rad_s", "wy_rad_s",
               "wz_rad_s", "radius_m", "species"]
    with open(path, "w") as f:
        f.write(",".join(columns) + "\n")
        for row in rows:
            for key in columns[2:-1]:
                if abs(row[key]) < sys.float_info.min:
                    row[key] = 0.0
            f.write(",".join(str(row[k]) if k in ("id", "species") else f"{row[k]:.10g}" for k in columns) + "\n")
    return path


def graindamp_energy(path, bed):
    """graindamp's kinetic energy, translation and rotation, at each time of particles.csv
    (its velocities are the leapfrog's half steps), read a line at a time."""
    rho = {s["number"]: s["rho"] for s in bed["species"]}
    energy = {}
    with open(path) as f:
        header = f.readline().strip().split(",")
        k = {name: header.index(name) for name in header}
        for line in f:
            w = line.split(",")
            r = float(w[k["radius_m"]])
            m = rho[int(w[k["species"]]) if "species" in k else 1] * 4 / 3 * math.pi * r ** 3
            v2 = sum(float(w[k[c]]) ** 2 for c in ("vx_m_s", "vy_m_s", "vz_m_s"))
            w2 = sum(float(w[k[c]]) ** 2 for c in ("wx_rad_s", "wy_rad_s", "wz_rad_s"))
            e = energy.setdefault(float(w[k["time_s"]]), [0.0, 0.0])
            e[0] += 0.5 * m * v2
            e[1] += 0.2 * m * r ** 2 * w2
    return [(t, e[0], e[1]) for t, e in sorted(energy.items())]


def write_energy(rows, path):
    with open(path, "w") as f:
        f.write("time_s,translation_J,rotation_J\n")
        f.writelines(f"{t:.10g},{a:.10g},{b:.10g}\n" for t, a, b in rows)


def window_mean(rows, window, batch):
    """The mean total kinetic energy of the rows inside the window, and its standard error
    from the means of its batches of `batch` seconds (whole periods of the bed's motion: a
    bed at 5 g flies over two periods of the floor)."""
    inside = [(t, a + b) for t, a, b in rows if window[0] <= t < window[1] - 1e-12]
    mean = sum(e for _, e in inside) / len(inside)
    batches = {}
    for t, e in inside:
        batches.setdefault(int((t - window[0]) / batch + 1e-9), []).append(e)
    means = [sum(b) / len(b) for b in batches.values()]
    n = len(means)
    spread = math.sqrt(sum((m - mean) ** 2 for m in means) / (n - 1)) if n > 1 else float("nan")
    return mean, spread / math.sqrt(n)


def bed_figures(runner, name, spec, bed, shaken, lammps_folder, done, particles, result):
    """The mean kinetic energies over the window, their difference, each code's
    particle-steps per second and wall time, their table and the plot."""
    window, batch = spec["window_s"], spec["batch_periods"] / bed["frequency"]
    # The shaken run's particles.csv (hundreds of MB) gives way to its kinetic energies.
    g_rows = graindamp_energy(os.path.join(shaken, "particles.csv"), bed)
    os.remove(os.path.join(shaken, "particles.csv"))
    l_rows, (loop_s, l_steps, l_atoms) = read_lammps_log(lammps_folder)
    write_energy(g_rows, os.path.join(shaken, "kinetic_energy.csv"))
    write_energy(l_rows, os.path.join(lammps_folder, "kinetic_energy.csv"))
    g_mean, g_error = window_mean(g_rows, window, batch)
    l_mean, l_error = window_mean(l_rows, window, batch)
    difference = abs(g_mean / l_mean - 1)
    result.add("mean_kinetic_energy_difference",
               Figure(difference, spec["tolerance"]["mean_kinetic_energy"], "", "max",
                      f"|graindamp / LAMMPS - 1| of the mean kinetic energy (translation and rotation) over "
                      f"{window[0]}-{window[1]} s"))
    summary = read_json(os.path.join(shaken, "summary.json"))
    g_steps = summary["steps"] * summary["substeps"]
    g_rate = particles * g_steps / summary["wall_time_s"]
    l_rate = l_atoms * l_steps / loop_s
    result.add("graindamp_particle_steps_per_s", Figure(g_rate, 0, "particle-steps/s", "min",
                                                        "graindamp's particles x steps / wall time of its steps, one thread"))
    result.add("lammps_particle_steps_per_s", Figure(l_rate, 0, "particle-steps/s", "min",
                                                     "LAMMPS's atoms x steps / its loop time, one process"))
    result.add("speed_ratio", Figure(g_rate / l_rate, spec["tolerance"].get("speed_ratio", 0), "", "min",
                                     "graindamp's particle-steps per second over LAMMPS's, side by side on one core each"))
    budget = spec["tolerance"].get("wall_s", float("inf"))
    result.add("graindamp_wall_s", Figure(done["graindamp"][1], budget, "s", "max",
                                          "graindamp's shaken run, start to end"))
    result.add("lammps_wall_s", Figure(done["lammps"][1], budget, "s", "max", "LAMMPS's run, start to end"))
    species = ", ".join(f"{s['count']} of species {s['number']} (density {s['rho']:.0f} kg/m³, mean radius "
                        f"{1e3 * s['radius']:.3g} mm)" for s in bed["species"])
    result.table(f"The bed ({species}) shaken at {bed['frequency']:g} Hz and {1e3 * bed['amplitude']:g} mm "
                 f"with a step of {bed['dt']:g} s for {spec['end_s']} s, from graindamp's settled state: "
                 f"the mean kinetic energy over {window[0]}-{window[1]} s ± its standard error (from the "
                 f"means of its batches of {spec['batch_periods']} periods of the floor); the machine's "
                 f"load average (1 min) was {done['load'][0]:.2f} as they started and {done['load'][1]:.2f} as "
                 "they ended (2 cores: above 2, other work shared them)",
                 ["code", "mean kinetic energy mJ", "± mJ", "particle-steps/s", "steps", "wall s (steps)",
                  "wall s (run)"],
                 [["graindamp", f"{1e3 * g_mean:.4f}", f"{1e3 * g_error:.4f}", f"{g_rate:.4g}", g_steps,
                   f"{summary['wall_time_s']:.1f}", f"{done['graindamp'][1]:.1f}"],
                  ["LAMMPS", f"{1e3 * l_mean:.4f}", f"{1e3 * l_error:.4f}", f"{l_rate:.4g}", l_steps,
                   f"{loop_s:.1f}", f"{done['lammps'][1]:.1f}"]])
    energy_plot(runner, name, result, g_rows, l_rows, window, g_mean, l_mean)


def energy_plot(runner, name, result, g_rows, l_rows, window, g_mean, l_mean):
    """The kinetic energy of both codes against time, the window shaded and its means
    dashed; beside it the window's last 0.1 s up close."""
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8), gridspec_kw={"width_ratios": [2.2, 1]})
    last = (window[1] - 0.1, window[1])
    for ax, span in zip(axes, (None, last)):
        for rows, mean, label, colour in ((g_rows, g_mean, "graindamp", "C0"), (l_rows, l_mean, "LAMMPS", "C1")):
            shown = [r for r in rows if span is None or span[0] <= r[0] <= span[1]]
            ax.plot([r[0] for r in shown], [1e3 * (r[1] + r[2]) for r in shown], color=colour,
                    lw=0.7 if span is None else 1.2, label=label)
            ax.plot(window if span is None else span, [1e3 * mean] * 2, "--", color=colour, lw=1.2,
                    label=f"{label}: mean over the window, {1e3 * mean:.3f} mJ")
        if span is None:
            ax.axvspan(window[0], window[1], color="0.9", zorder=0)
        ax.set_xlabel("time since the shaking began (s)")
        ax.set_ylabel("kinetic energy (mJ)")
        ax.grid(True, lw=0.3)
    axes[0].set_title("the run; the window shaded", fontsize=8)
    axes[1].set_title("the window's last 0.1 s", fontsize=8)
    fig.suptitle(result.title, fontsize=9)
    # One legend below both axes, clear of the curves.
    handles, labels = axes[0].get_legend_handles_labels()
    fig.tight_layout(rect=(0, 0.1, 1, 1))
    fig.legend(handles, labels, loc="lower center", ncol=2, fontsize=7, frameon=False)
    save_plot(runner, result, fig, name, layout=False)
