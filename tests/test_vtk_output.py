"""Output/VTK interval read back with VTK's own readers (Debian's python3-vtk9), on every
backend: the paper's scene for 10 ms, a frame every 2 ms.

Checks, per backend:
  - plate.pvd, particles.pvd and container.pvd list the frames at t = k * interval (to a
    plate step), and every file they name exists and reads;
  - the plate's surface spans the plate (z = 0) with the point arrays w_m and v_m_s, on the
    backend's grid (fdtd: its 101 x 101 nodes) or mesh (fem: deal.II's .vtu); at the centre
    w_m is the centre sensor's w in timeseries.csv at the frame's time (every step
    recorded) to 1e-6 of the largest |w|, and v_m_s its v to 1e-6 of the largest |v| plus
    dt times the largest |a|: the picture shows the velocity the contacts see at the
    frame's time, which fdtd estimates from its last two levels (a first-order difference,
    off by about a dt / 2), where the sensor's is the central difference of the step after;
  - the particles: radius_m = Particles/Radius, and their positions, velocity_m_s and
    angular_velocity_rad_s those of particles.csv at the same time (10 digits);
  - the container: 8 corners and 12 edges, from the plate's top (h/2) to its lid;
  - on a 0.45 m plate with 100 intervals (fdtd) and the default 61 points (rigid), the
    picture is finite up to its edges (its last nodes are on them, not an ulp beyond).

usage: test_vtk_output.py GRAINDAMP SOURCE_DIR SCRATCH_DIR
Exit status 0 if every check holds; the failures are printed.
"""
import csv
import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "validation"))
from vtk_reading import array, collection, points_of, read  # noqa: E402

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
    return condition


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def check_plate(name, folder, frames, timeseries, nodes):
    w_all = [abs(float(r["center_w_m"])) for r in timeseries]
    v_all = [abs(float(r["center_v_m_s"])) for r in timeseries]
    a_all = [abs(float(r["center_a_m_s2"])) for r in timeseries]
    times = [float(r["time_s"]) for r in timeseries]
    dt = times[1] - times[0]
    for t, file in frames:
        data = read(os.path.join(folder, "vtk", file))
        w, v = array(data, "w_m"), array(data, "v_m_s")
        if not check(w is not None and v is not None, f"{name} {file}: no w_m or v_m_s array"):
            continue
        bounds = data.GetBounds()
        check(all(abs(b - e) < 1e-12 for b, e in zip(bounds, (0, 0.5, 0, 0.5, 0, 0))),
              f"{name} {file}: bounds {bounds}, not the plate's (0..0.5, 0..0.5, z = 0)")
        if nodes:
            check(data.GetNumberOfPoints() == nodes,
                  f"{name} {file}: {data.GetNumberOfPoints()} points, the grid has {nodes}")
        points = points_of(data)
        k = min(range(len(points)), key=lambda j: (points[j][0] - 0.25) ** 2 +
                (points[j][1] - 0.25) ** 2)
        row = min(range(len(times)), key=lambda j: abs(times[j] - t))
        for label, value, recorded, tolerance in (
                ("w", w[k], "center_w_m", 1e-6 * max(w_all)),
                ("v", v[k], "center_v_m_s", 1e-6 * max(v_all) + dt * max(a_all))):
            expected = float(timeseries[row][recorded])
            check(abs(value - expected) <= tolerance,
                  f"{name} {file}: {label} at the centre {value:.9g}, the sensor's "
                  f"{expected:.9g} at t = {times[row]:.9g} s")


def check_particles(name, folder, frames, snapshots):
    for t, file in frames:
        data = read(os.path.join(folder, "vtk", file))
        mine = [r for r in snapshots if abs(float(r["time_s"]) - t) < 1e-9]
        if not check(data.GetNumberOfPoints() == len(mine) > 0,
                     f"{name} {file}: {data.GetNumberOfPoints()} particles, particles.csv "
                     f"has {len(mine)} at t = {t}"):
            continue
        check(data.GetNumberOfVerts() == len(mine), f"{name} {file}: not one vertex each")
        radius = array(data, "radius_m")
        check(radius is not None and all(abs(r - 0.004) < 1e-15 for r in radius),
              f"{name} {file}: radius_m is not Particles/Radius = 0.004 m")
        points = points_of(data)
        velocity, spin = array(data, "velocity_m_s"), array(data, "angular_velocity_rad_s")
        ids = array(data, "id")
        if not check(velocity is not None and spin is not None and ids is not None,
                     f"{name} {file}: no velocity_m_s, angular_velocity_rad_s or id"):
            continue
        by_id = {int(r["id"]): r for r in mine}
        worst = 0.0
        for j in range(len(points)):
            r = by_id[int(ids[j])]
            for got, key in ((points[j][0], "x_m"), (points[j][1], "y_m"), (points[j][2], "z_m"),
                             (velocity[j][0], "vx_m_s"), (velocity[j][2], "vz_m_s"),
                             (spin[j][1], "wy_rad_s")):
                expected = float(r[key])
                worst = max(worst, abs(got - expected) / max(abs(expected), 1e-12))
        check(worst < 1e-8, f"{name} {file}: particles differ from particles.csv by {worst:.3g}")


def check_container(name, folder):
    frames = collection(os.path.join(folder, "vtk", "container.pvd"))
    data = read(os.path.join(folder, "vtk", frames[0][1]))
    check(data.GetNumberOfPoints() == 8 and data.GetNumberOfLines() == 12,
          f"{name}: the container has {data.GetNumberOfPoints()} points, "
          f"{data.GetNumberOfLines()} lines, not 8 and 12")
    bounds = data.GetBounds()
    check(all(abs(b - e) < 1e-12 for b, e in zip(bounds, (0.2, 0.3, 0.2, 0.3, 0.005, 0.105))),
          f"{name}: container bounds {bounds}")


def main():
    graindamp, source, scratch = sys.argv[1:4]
    scene = os.path.join(source, "validation", "scenes", "paper.prm")
    for backend, nodes in (("fdtd", 101 * 101), ("fem", 0), ("modal", 61 * 61), ("rigid", 61 * 61)):
        folder = os.path.join(scratch, backend)
        settings = {"Backend/Type": backend, "Simulation/End time": "0.01",
                    "Simulation/Settling time": "0.02", "Output/VTK interval": "0.002",
                    "Output/Particle interval": "0.002", "Output/Sample interval": "0",
                    "Output/Plots": "false",
                    # A 12 x 12 mesh (a node at the centre), whose plate step, t_c / 20, the
                    # frames' interval holds closely: with a step it does not, the frames drift
                    # by a fraction of a step each (VtkSeries rounds the interval to whole
                    # steps), which this test would catch.
                    "Backend/FEM/Cell size": "0.0416666667"}
        command = [graindamp, "run", scene, "--output", folder]
        for key, value in settings.items():
            command += ["--set", f"{key}={value}"]
        env = {**os.environ, "XDG_CACHE_HOME": os.path.join(scratch, "cache")}
        result = subprocess.run(command, env=env, capture_output=True, text=True)
        if not check(result.returncode == 0, f"{backend}: graindamp run failed:\n{result.stderr}"):
            continue
        plates = collection(os.path.join(folder, "vtk", "plate.pvd"))
        particles = collection(os.path.join(folder, "vtk", "particles.pvd"))
        step = float(next(r for r in rows(os.path.join(folder, "timeseries.csv"))[1:2])["time_s"])
        check(len(plates) == 6 and len(particles) == 6,
              f"{backend}: {len(plates)} plate and {len(particles)} particle frames, not 6")
        for k, (t, _) in enumerate(plates):
            check(abs(t - 0.002 * k) <= step, f"{backend}: frame {k} at t = {t}, not {0.002 * k}")
        for _, file in plates + particles:
            check(os.path.exists(os.path.join(folder, "vtk", file)), f"{backend}: no {file}")
        timeseries = rows(os.path.join(folder, "timeseries.csv"))
        check_plate(backend, folder, plates, timeseries, nodes)
        check_particles(backend, folder, particles, rows(os.path.join(folder, "particles.csv")))
        check_container(backend, folder)
        print(f"{backend}: {len(plates)} frames read back", flush=True)
    # A plate of 0.45 m on 100 intervals: i * (0.45 / 100) is an ulp beyond the plate for
    # the last node, where the surface is -inf; the picture's last nodes are on the edge.
    for backend in ("fdtd", "rigid"):
        folder = os.path.join(scratch, backend + "-edge")
        command = [graindamp, "run", scene, "--output", folder]
        for key, value in {"Backend/Type": backend, "Plate/Length x": "0.45",
                           "Backend/FDTD/Grid spacing": "0.0045", "Particles/Count": "0",
                           "Simulation/End time": "0.001", "Output/VTK interval": "0.0005",
                           "Output/Plots": "false"}.items():
            command += ["--set", f"{key}={value}"]
        result = subprocess.run(command, capture_output=True, text=True)
        if not check(result.returncode == 0, f"{backend} edge: graindamp run failed:\n"
                     f"{result.stderr}"):
            continue
        edge_frames = collection(os.path.join(folder, "vtk", "plate.pvd"))
        check(edge_frames, f"{backend} edge: no plate frames")
        for _, file in edge_frames:
            w = array(read(os.path.join(folder, "vtk", file)), "w_m")
            check(w is not None and np.all(np.isfinite(w)),
                  f"{backend} edge {file}: w_m not finite everywhere")
        print(f"{backend}: the 0.45 m plate's picture is finite to its edges", flush=True)
    for f in failures:
        print("FAILED:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
