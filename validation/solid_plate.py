"""The plate's bending modes by three-dimensional elasticity, with CalculiX (ccx): the
reference for the plate theories' model error (REFERENCES.md, "The plate's model error").

The plate Lx x Ly x h on its four vertical corner springs is meshed as a structured block of
20-node bricks with reduced integration (C3D20R; full integration, C3D20, locks in bending),
nx x ny in plane and an even number nz through the thickness, so that the mid-surface is a
layer of nodes. The springs are SPRING1 elements (DOF 3) on the four mid-surface corner
nodes. The in-plane rigid motion is held at mid-surface points only, statically determinate
(one corner in x and y, the next corner along x in y): the mesh is symmetric about the
mid-surface, so these restraints do no work in a bending mode. ccx's *FREQUENCY gives the
lowest modes; *NODE PRINT the mid-surface displacements of each.

The in-plane elements are graded down towards the free edges (--edge, a fraction of h): the
3D plate's boundary layer there (its twisting moment vanishes at a free edge) is about h
wide, and a uniform mesh coarser than h converges slowly in it (the 4 mm plate's first mode
changed 0.021 % and then 0.010 % from 25 to 12.5 to 6.25 mm). Graded to h/4, a 12.5 mm mesh
with two elements through the thickness is within about 0.01 % of converged up to 1 kHz on
both plates of the validation cases (25 mm to 12.5 mm: up to 0.05 %, 12.5 to 6.25 mm:
0.003 %; two to four through the thickness: 0.011 % on the 10 mm plate, 0.004 % on the 4 mm).

Each mode is classified from its mid-surface motion: bending (w dominant over u, v),
rigid (the three motions the soft springs carry: w a plane) or in-plane (membrane and
thickness modes, and the three in-plane rigid motions, which the point restraints hold only
through the solid's local compliance: they show up at a few hundred Hz, lower on a finer
mesh). The bending shapes are sampled on the 81 x 81 grid of graindamp's mode_shapes.csv (by
the elements' own quadratic interpolation), so that two mode sets are paired by their shapes
(the modal assurance criterion, MAC), not by rank: a square plate's pairs are close.

Commands (each prints its ccx runs' wall times):
  modes        one mesh: the frequencies and the kind of each mode
  convergence  several meshes: each --cell-size at the first --layers, then the last
               --cell-size at each further --layers; the bending frequencies below the band
               and their change from the last mesh
  thin-limit   h, h/2, h/4 at fixed D and rho h (E x 8, rho x 2; E x 64, rho x 4), paired
               by MAC, extrapolated as f_K = (8 f(h/4) - 6 f(h/2) + f(h)) / 3: the
               Kirchhoff plate's frequencies

  /usr/bin/python3 validation/solid_plate.py modes
  /usr/bin/python3 validation/solid_plate.py convergence --cell-size 0.025 0.0125 --layers 2 4
  /usr/bin/python3 validation/solid_plate.py thin-limit --lx 0.4 --ly 0.3 --h 0.004 \\
      --E 70e9 --rho 2700 --nu 0.33 --band 1000
The plate defaults to the paper's (0.5 x 0.5 x 0.01 m acrylic on 500 N/m springs), the mesh
to 12.5 mm graded to h/4 at the edges, two elements through the thickness. ccx runs on one
core (see run_ccx): on that mesh the paper's plate took 45 s alone (37 modes), the 4 mm plate
19 s (26 modes); the thin limit's thinner plates, more finely graded, up to twice that.
"""
import argparse
import dataclasses
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np

CCX = "ccx"
GRID_POINTS_PER_SIDE = 81      # the sampling grid of the shapes, as graindamp's mode_shapes.csv
BENDING_FRACTION = 0.9         # a bending mode: w carries this share of the mid-surface motion
RIGID_RESIDUAL = 0.05          # a rigid mode: w departs from a plane by less than this share
PAIR_GAP = 1e-6                # two frequencies this close (relative) are one pair of a square


@dataclasses.dataclass(frozen=True)
class Plate:
    """A rectangular plate on four vertical corner springs (SI units)."""
    length_x_m: float = 0.5
    length_y_m: float = 0.5
    thickness_m: float = 0.01
    youngs_modulus_Pa: float = 4.97e9
    density_kg_m3: float = 1150.0
    poissons_ratio: float = 0.388
    corner_spring_N_m: float = 500.0

    def thinner(self, factor):
        """The plate of thickness h / factor with the same D and rho h: E x factor^3,
        rho x factor."""
        return dataclasses.replace(self, thickness_m=self.thickness_m / factor,
                                   youngs_modulus_Pa=self.youngs_modulus_Pa * factor ** 3,
                                   density_kg_m3=self.density_kg_m3 * factor)

    def is_square(self):
        return abs(self.length_x_m - self.length_y_m) <= 1e-12 * self.length_x_m


@dataclasses.dataclass(frozen=True)
class Mesh:
    """The element boundaries along x and y (m, in plane) and the elements through the
    thickness (even)."""
    x_edges_m: tuple
    y_edges_m: tuple
    cells_z: int = 2

    @property
    def cells_x(self):
        return len(self.x_edges_m) - 1

    @property
    def cells_y(self):
        return len(self.y_edges_m) - 1

    @staticmethod
    def of_size(plate, cell_size_m, cells_z=2, edge_to_thickness=None):
        """Elements of about cell_size_m in plane, graded down to edge_to_thickness times the
        plate's thickness at the free edges (None: uniform)."""
        if cells_z < 2 or cells_z % 2:
            raise ValueError(f"layers = {cells_z} is not accepted: expected an even number from 2 on "
                             "(the mid-surface must be a layer of nodes)")
        edge_m = edge_to_thickness * plate.thickness_m if edge_to_thickness else None
        return Mesh(graded_edges(plate.length_x_m, cell_size_m, edge_m),
                    graded_edges(plate.length_y_m, cell_size_m, edge_m), cells_z)

    def label(self):
        widths = np.diff(self.x_edges_m)
        graded = f" ({1e3 * widths[0]:.3g} mm at the edges)" if widths[0] < 0.99 * widths.max() else ""
        return (f"{1e3 * widths.max():.4g} mm{graded}, {self.cells_x} x {self.cells_y} x "
                f"{self.cells_z} C3D20R")


EDGE_GROWTH = 1.5  # the ratio of neighbouring element widths in a graded mesh


def graded_edges(length_m, cell_size_m, edge_cell_size_m=None):
    """Element boundaries over [0, length_m]: widths growing by EDGE_GROWTH from
    edge_cell_size_m at both ends up to cell_size_m, uniform between (None: uniform
    throughout). The free edges' boundary layer, where the twisting moment of the 3D plate
    drops to zero, is about h wide: resolving it takes elements below h there, while the
    bending wave needs only about 16 quadratic elements a wavelength inside."""
    ramp = []
    if edge_cell_size_m:
        width = edge_cell_size_m
        while width < cell_size_m / EDGE_GROWTH ** 0.5 and 2 * (sum(ramp) + width) < length_m / 2:
            ramp.append(width)
            width *= EDGE_GROWTH
    middle_m = length_m - 2 * sum(ramp)
    cells = max(1, round(middle_m / cell_size_m))
    widths = ramp + [middle_m / cells] * cells + ramp[::-1]
    edges = np.concatenate([[0.0], np.cumsum(widths)])
    edges[-1] = length_m
    return tuple(float(e) for e in edges)


@dataclasses.dataclass
class ModeSet:
    """Modes of one ccx run: frequencies (Hz), kinds ('bending', 'rigid', 'in-plane'), the
    mid-surface w of each on the sampling grid [mode, point] (unit largest |w|), the run's
    wall time and what was meshed."""
    freq_Hz: np.ndarray
    kinds: list
    shapes: np.ndarray
    wall_s: float
    mesh: Mesh
    plate: Plate

    def bending(self, band_Hz=math.inf):
        """The bending modes below band_Hz: (their frequencies, their shapes)."""
        keep = [m for m, k in enumerate(self.kinds) if k == "bending" and self.freq_Hz[m] <= band_Hz]
        return self.freq_Hz[keep], self.shapes[keep]


# ---------------------------------------------------------------- the mesh and the input

# The 20 nodes of a C3D20R (CalculiX's and Abaqus's order) as offsets on the node lattice of
# half-element steps: the bottom corners, the top corners, the bottom and top edge midpoints,
# then the vertical edge midpoints.
BRICK20_OFFSETS = [(0, 0, 0), (2, 0, 0), (2, 2, 0), (0, 2, 0), (0, 0, 2), (2, 0, 2), (2, 2, 2), (0, 2, 2),
                   (1, 0, 0), (2, 1, 0), (1, 2, 0), (0, 1, 0), (1, 0, 2), (2, 1, 2), (1, 2, 2), (0, 1, 2),
                   (0, 0, 1), (2, 0, 1), (2, 2, 1), (0, 2, 1)]


def node_numbers(mesh):
    """ccx node numbers on the lattice of half-element steps [i, j, k] (0 where a 20-node
    brick has no node: the face and body centres, two or more odd indices)."""
    shape = (2 * mesh.cells_x + 1, 2 * mesh.cells_y + 1, 2 * mesh.cells_z + 1)
    i, j, k = np.indices(shape)
    used = (i % 2 + j % 2 + k % 2) <= 1
    numbers = np.zeros(shape, dtype=np.int64)
    numbers[used] = np.arange(1, used.sum() + 1)
    return numbers


def lattice_coordinates(edges_m):
    """The coordinates of the node lattice along one side: the element boundaries and the
    midpoints between them."""
    edges_m = np.asarray(edges_m)
    points = np.empty(2 * len(edges_m) - 1)
    points[::2], points[1::2] = edges_m, 0.5 * (edges_m[1:] + edges_m[:-1])
    return points


def node_lines(plate, mesh, numbers):
    """The *NODE data lines: number, x, y, z with the mid-surface at z = 0."""
    i, j, k = np.nonzero(numbers)
    x, y = lattice_coordinates(mesh.x_edges_m)[i], lattice_coordinates(mesh.y_edges_m)[j]
    z = plate.thickness_m * (k / (2 * mesh.cells_z) - 0.5)
    return [f"{n},{a:.12e},{b:.12e},{c:.12e}" for n, a, b, c in zip(numbers[i, j, k], x, y, z)]


def element_lines(mesh, numbers):
    """The *ELEMENT data lines of the bricks, 15 nodes on the first line, 5 on the next."""
    lines, e = [], 0
    for a in range(mesh.cells_x):
        for b in range(mesh.cells_y):
            for c in range(mesh.cells_z):
                e += 1
                n = [str(numbers[2 * a + di, 2 * b + dj, 2 * c + dk]) for di, dj, dk in BRICK20_OFFSETS]
                lines.append(f"{e}," + ",".join(n[:15]) + ",")
                lines.append(",".join(n[15:]))
    return lines, e


def mid_surface(mesh, numbers):
    """The mid-surface layer of the lattice [i, j] -> node number (0 where none)."""
    return numbers[:, :, mesh.cells_z]


def corner_nodes(mid):
    """The mid-surface corners: (0, 0), (Lx, 0), (Lx, Ly), (0, Ly)."""
    return [mid[0, 0], mid[-1, 0], mid[-1, -1], mid[0, -1]]


def input_deck(plate, mesh, mode_count):
    """The ccx input (text) and the mid-surface node numbers [i, j]. Every real is written
    with an exponent: ccx misreads a real written like an integer (a spring of "500" is
    refused as a *SPRING without data)."""
    numbers = node_numbers(mesh)
    mid = mid_surface(mesh, numbers)
    corners = corner_nodes(mid)
    bricks, last = element_lines(mesh, numbers)
    deck = ["*HEADING", f"graindamp solid plate {plate} {mesh}",
            "*NODE, NSET=NALL"] + node_lines(plate, mesh, numbers)
    deck += ["*ELEMENT, TYPE=C3D20R, ELSET=EPLATE"] + bricks
    deck += ["*ELEMENT, TYPE=SPRING1, ELSET=ESPRING"]
    deck += [f"{last + s + 1},{n}" for s, n in enumerate(corners)]
    deck += ["*NSET, NSET=NMID"] + [str(n) for n in mid[mid > 0]]
    deck += ["*MATERIAL, NAME=PLATE", "*ELASTIC",
             f"{plate.youngs_modulus_Pa:.12e},{plate.poissons_ratio:.12e}",
             "*DENSITY", f"{plate.density_kg_m3:.12e}",
             "*SOLID SECTION, ELSET=EPLATE, MATERIAL=PLATE",
             "*SPRING, ELSET=ESPRING", "3", f"{plate.corner_spring_N_m:.12e}",
             # In-plane rigid motion, statically determinate, at mid-surface corners only.
             "*BOUNDARY", f"{corners[0]},1,2", f"{corners[1]},2,2",
             "*STEP", "*FREQUENCY", str(mode_count),
             "*NODE PRINT, NSET=NMID", "U", "*END STEP"]
    return "\n".join(deck) + "\n", mid


# ---------------------------------------------------------------- running ccx and reading it

def run_ccx(folder, job, threads, log_path=None):
    """ccx on folder/job.inp, its assembly on threads threads; its output into log_path (or
    folder/job.log). Returns the wall time (s). The equation solver keeps one thread:
    Debian's ccx (SPOOLES, ARPACK) took 324 s on two threads for the 30 s of one (the
    12.5 mm mesh of the paper's plate), so two plates solve side by side instead."""
    env = {**os.environ, "OMP_NUM_THREADS": "1", "CCX_NPROC_EQUATION_SOLVER": "1",
           "CCX_NPROC_STIFFNESS": str(threads), "CCX_NPROC_RESULTS": str(threads)}
    log_path = log_path or os.path.join(folder, job + ".log")
    start = time.monotonic()
    with open(log_path, "w") as log:
        status = subprocess.run([CCX, "-i", job], cwd=folder, env=env, stdout=log,
                                stderr=subprocess.STDOUT).returncode
    wall_s = time.monotonic() - start
    with open(log_path) as log:
        text = log.read()
    if status != 0 or "*ERROR" in text:
        raise RuntimeError(f"ccx exited with {status} in {folder}:\n{text[-1500:]}")
    return wall_s


def fortran_float(text):
    """A real as ccx prints it: Fortran drops the E of a three-digit exponent (1.2-143)."""
    return float(re.sub(r"(\d)([-+]\d{3})$", r"\1e\2", text))


def read_frequencies_Hz(dat_text):
    """The eigenfrequencies (cycles per time) of the .dat's eigenvalue table."""
    table = dat_text.split("E I G E N V A L U E   O U T P U T", 1)[1]
    table = re.split(r"P A R T I C I P A T I O N|displacements", table, maxsplit=1)[0]
    freqs = []
    for line in table.splitlines():
        fields = line.split()
        if len(fields) == 5 and fields[0].isdigit():
            freqs.append(fortran_float(fields[3]))
    return np.array(freqs)


def read_displacements(dat_text):
    """The mid-surface displacements of each mode: a list of {node: (u, v, w)}."""
    modes = []
    for block in dat_text.split(" displacements (vx,vy,vz) for set NMID")[1:]:
        values = {}
        for line in block.splitlines()[1:]:
            fields = line.split()
            if len(fields) == 4 and fields[0].isdigit():
                values[int(fields[0])] = tuple(fortran_float(f) for f in fields[1:])
            elif fields and values:
                break
        modes.append(values)
    return modes


# ---------------------------------------------------------------- the shapes on a grid

def serendipity_weights(xi, eta):
    """The 8-node quadratic quadrilateral's shape functions at (xi, eta) in [-1, 1]^2, as
    {(di, dj) lattice offset from the element's first corner: weights}."""
    w = {}
    for di, a in ((0, -1), (2, 1)):
        for dj, b in ((0, -1), (2, 1)):
            w[(di, dj)] = 0.25 * (1 + a * xi) * (1 + b * eta) * (a * xi + b * eta - 1)
    for dj, b in ((0, -1), (2, 1)):
        w[(1, dj)] = 0.5 * (1 - xi ** 2) * (1 + b * eta)
    for di, a in ((0, -1), (2, 1)):
        w[(di, 1)] = 0.5 * (1 + a * xi) * (1 - eta ** 2)
    return w


def grid_points(plate, per_side=GRID_POINTS_PER_SIDE):
    """The sampling grid, row by row in y (graindamp's mode_shapes.csv order): x, y (m)."""
    x = np.linspace(0, plate.length_x_m, per_side)
    y = np.linspace(0, plate.length_y_m, per_side)
    gx, gy = np.meshgrid(x, y)
    return gx.ravel(), gy.ravel()


def local_coordinate(edges_m, x):
    """The element holding each point x along one side and x's coordinate in it, in [-1, 1]."""
    edges_m = np.asarray(edges_m)
    a = np.clip(np.searchsorted(edges_m, x, side="right") - 1, 0, len(edges_m) - 2)
    return a, 2 * (x - edges_m[a]) / (edges_m[a + 1] - edges_m[a]) - 1


def sample_on_grid(mesh, w_lattice, x, y):
    """w at the points (x, y) from the mid-surface nodes' w on the lattice [i, j], by the
    elements' own quadratic interpolation."""
    a, xi = local_coordinate(mesh.x_edges_m, x)
    b, eta = local_coordinate(mesh.y_edges_m, y)
    value = np.zeros_like(x)
    for (di, dj), weight in serendipity_weights(xi, eta).items():
        value += weight * w_lattice[2 * a + di, 2 * b + dj]
    return value


def classify(u, v, w, x, y):
    """A mode's kind from its mid-surface motion (arrays over the nodes)."""
    total = np.sum(u ** 2 + v ** 2 + w ** 2)
    if np.sum(w ** 2) < BENDING_FRACTION * total:
        return "in-plane"
    plane = np.column_stack([np.ones_like(x), x, y])
    fit = np.linalg.lstsq(plane, w, rcond=None)[0]
    residual = np.sum((w - plane @ fit) ** 2) / np.sum(w ** 2)
    return "rigid" if residual < RIGID_RESIDUAL ** 2 else "bending"


def unit_peak(shapes):
    """Each shape (rows) scaled to a largest |w| of 1, its largest value positive."""
    peak = shapes[np.arange(len(shapes)), np.argmax(np.abs(shapes), axis=1)]
    return shapes / peak[:, None]


def orient_square_pairs(plate, freq_Hz, shapes, per_side=GRID_POINTS_PER_SIDE):
    """On a square plate a pair of one frequency comes out of a solver as any rotation of the
    pair: turn each pair to the shapes symmetric and antisymmetric about the diagonal x = y
    (in that order), as graindamp's modes command does, so that pairs compare by MAC."""
    if not plate.is_square():
        return shapes
    shapes = shapes.copy()
    m = 0
    while m + 1 < len(freq_Hz):
        if abs(freq_Hz[m + 1] / freq_Hz[m] - 1) > PAIR_GAP:
            m += 1
            continue
        pair = shapes[m:m + 2] / np.linalg.norm(shapes[m:m + 2], axis=1)[:, None]
        mirrored = pair.reshape(2, per_side, per_side).transpose(0, 2, 1).reshape(2, -1)
        reflection = pair @ mirrored.T
        _, vectors = np.linalg.eigh(0.5 * (reflection + reflection.T))
        shapes[m:m + 2] = unit_peak((vectors[:, ::-1].T) @ pair)  # symmetric first
        m += 2
    return shapes


# ---------------------------------------------------------------- one solve

def solve(plate, mesh, mode_count, threads=2, keep_folder=None, say=print):
    """The plate's lowest mode_count modes by ccx on mesh (in a temporary folder, or in
    keep_folder, which keeps the input and the log): a ModeSet."""
    folder = keep_folder or tempfile.mkdtemp(prefix="solid_plate_")
    os.makedirs(folder, exist_ok=True)
    try:
        deck, mid = input_deck(plate, mesh, mode_count)
        with open(os.path.join(folder, "plate.inp"), "w") as f:
            f.write(deck)
        wall_s = run_ccx(folder, "plate", threads)
        with open(os.path.join(folder, "plate.dat")) as f:
            dat = f.read()
        if keep_folder is None:
            shutil.rmtree(folder)
        else:  # keep the input and the log; the results are large and read now
            for f in ("plate.dat", "plate.frd", "plate.12d", "spooles.out"):
                if os.path.exists(os.path.join(folder, f)):
                    os.remove(os.path.join(folder, f))
    except BaseException:
        if keep_folder is None:
            shutil.rmtree(folder, ignore_errors=True)
        raise
    modes = mode_set(plate, mesh, mid, read_frequencies_Hz(dat), read_displacements(dat), wall_s)
    say(f"ccx: {mesh.label()}, h = {1e3 * plate.thickness_m:.4g} mm: {len(modes.freq_Hz)} "
        f"modes ({modes.kinds.count('bending')} bending) in {wall_s:.1f} s")
    return modes


def mode_set(plate, mesh, mid, freq_Hz, displacements, wall_s):
    """The ModeSet of one run from its frequencies and mid-surface displacements."""
    i, j = np.nonzero(mid)
    nodes = mid[i, j]
    x, y = lattice_coordinates(mesh.x_edges_m)[i], lattice_coordinates(mesh.y_edges_m)[j]
    gx, gy = grid_points(plate)
    kinds, shapes = [], []
    for values in displacements:
        u, v, w = np.array([values[n] for n in nodes]).T
        kinds.append(classify(u, v, w, x, y))
        w_lattice = np.zeros(mid.shape)
        w_lattice[i, j] = w
        shapes.append(sample_on_grid(mesh, w_lattice, gx, gy))
    if len(shapes) != len(freq_Hz):
        raise RuntimeError(f"ccx gave {len(freq_Hz)} frequencies but {len(shapes)} shapes")
    shapes = orient_square_pairs(plate, freq_Hz, unit_peak(np.array(shapes)))
    return ModeSet(freq_Hz, kinds, shapes, wall_s, mesh, plate)


def modes_for_band(plate, band_Hz):
    """Enough modes to pass the band: Weyl's count of the bending modes, A omega / (4 pi kappa),
    with room for the free edges' extra modes, the rigid ones and the 3D plate's lower
    frequencies (as graindamp's modes command counts)."""
    D = plate.youngs_modulus_Pa * plate.thickness_m ** 3 / (12 * (1 - plate.poissons_ratio ** 2))
    kappa = math.sqrt(D / (plate.density_kg_m3 * plate.thickness_m))
    weyl = plate.length_x_m * plate.length_y_m * 2 * math.pi * band_Hz / (4 * math.pi * kappa)
    return max(20, int(1.3 * weyl) + 13)


def solve_band(plate, mesh, band_Hz, threads=2, keep_folder=None, say=print):
    """solve() with enough modes that the last lies above band_Hz (asks again for more if not)."""
    count = modes_for_band(plate, band_Hz)
    while True:
        modes = solve(plate, mesh, count, threads, keep_folder, say)
        if modes.freq_Hz[-1] > band_Hz:
            return modes
        count = int(1.5 * count)


# ---------------------------------------------------------------- pairing by shape

def mac_matrix(shapes_a, shapes_b):
    """MAC[i, j] = (a_i . b_j)^2 / ((a_i . a_i)(b_j . b_j)) over the common grid points."""
    dots = shapes_a @ shapes_b.T
    return dots ** 2 / np.outer(np.sum(shapes_a ** 2, axis=1), np.sum(shapes_b ** 2, axis=1))


def pair_by_mac(shapes_a, shapes_b):
    """Each mode of a paired with one of b, the largest MAC first (greedy assignment):
    a list over a of (index in b, MAC), or (None, 0) where b ran out."""
    mac = mac_matrix(shapes_a, shapes_b)
    pairs = [(None, 0.0)] * len(shapes_a)
    free_a, free_b = set(range(len(shapes_a))), set(range(len(shapes_b)))
    for flat in np.argsort(-mac, axis=None):
        a, b = np.unravel_index(flat, mac.shape)
        if a in free_a and b in free_b:
            pairs[a] = (int(b), float(mac[a, b]))
            free_a.discard(a)
            free_b.discard(b)
        if not free_a or not free_b:
            break
    return pairs


# ---------------------------------------------------------------- the studies

def convergence(plate, meshes, band_Hz, threads=2, say=print):
    """The bending modes below the band on each mesh (coarse to fine), paired by MAC with
    the finest: rows of (mode, [frequency on each mesh], [MAC with the finest]) and the runs."""
    runs = [solve_band(plate, m, band_Hz, threads, say=say) for m in meshes]
    finest_Hz, finest_shapes = runs[-1].bending(band_Hz)
    rows = [[k, [], []] for k in range(len(finest_Hz))]
    for run in runs:
        freq_Hz, shapes = run.bending(1.05 * band_Hz)
        for row, (j, mac) in zip(rows, pair_by_mac(finest_shapes, shapes)):
            row[1].append(freq_Hz[j] if j is not None else math.nan)
            row[2].append(mac)
    return rows, runs


THIN_FACTORS = (1, 2, 4)  # the thin limit's thicknesses: h, h/2, h/4


def thin_limit_runs(plate, mesh_of, band_Hz, threads=2, say=print):
    """The plate at h, h/2, h/4 at fixed D and rho h (E x 8, rho x 2; E x 64, rho x 4), each
    on the mesh mesh_of(plate) gives it."""
    return [solve_band(plate.thinner(f), mesh_of(plate.thinner(f)), 1.05 * band_Hz, threads, say=say)
            for f in THIN_FACTORS]


def extrapolate(runs, band_Hz):
    """The Kirchhoff limit of the bending modes below the band from the runs at h, h/2, h/4:
    paired by MAC with the h run, f_K = (8 f(h/4) - 6 f(h/2) + f(h)) / 3 (exact for
    f = f_K + a h + b h^2). Rows of (f(h), f(h/2), f(h/4), f_K, the worst MAC)."""
    base_Hz, base_shapes = runs[0].bending(band_Hz)
    columns, macs = [base_Hz], [np.ones(len(base_Hz))]
    for run in runs[1:]:
        freq_Hz, shapes = run.bending(1.05 * band_Hz)
        pairs = pair_by_mac(base_shapes, shapes)
        columns.append(np.array([freq_Hz[j] if j is not None else math.nan for j, _ in pairs]))
        macs.append(np.array([m for _, m in pairs]))
    f_h, f_h2, f_h4 = columns
    f_K = (8 * f_h4 - 6 * f_h2 + f_h) / 3
    return np.column_stack([f_h, f_h2, f_h4, f_K, np.min(macs, axis=0)])


# ---------------------------------------------------------------- the command line

def plate_of(a):
    return Plate(a.lx, a.ly, a.h, a.E, a.rho, a.nu, a.k)


def print_modes(a):
    plate = plate_of(a)
    modes = solve(plate, Mesh.of_size(plate, a.cell_size[0], a.layers[0], a.edge), a.count, a.threads)
    print("# mode  frequency_Hz  kind")
    for m, (f, kind) in enumerate(zip(modes.freq_Hz, modes.kinds)):
        print(f"{m + 1:6d}  {f:12.5f}  {kind}")


def print_convergence(a):
    plate = plate_of(a)
    meshes = [Mesh.of_size(plate, s, a.layers[0], a.edge) for s in a.cell_size]
    meshes += [Mesh.of_size(plate, a.cell_size[-1], n, a.edge) for n in a.layers[1:]]
    rows, runs = convergence(plate, meshes, a.band, a.threads)
    print("# bending modes below the band; the change of each mesh from the last; the MAC of "
          "the pairing with the last")
    print("# " + " | ".join(r.mesh.label() + f" ({r.wall_s:.1f} s)" for r in runs))
    for k, freqs, macs in rows:
        changes = [f"{100 * (f / freqs[-1] - 1):+.4f}%" for f in freqs[:-1]]
        print(f"{k + 1:3d}  " + "  ".join(f"{f:10.4f}" for f in freqs) + "  " + "  ".join(changes)
              + f"  MAC >= {min(macs):.5f}")
    worst = [max(abs(r[1][m] / r[1][-1] - 1) for r in rows) for m in range(len(runs) - 1)]
    print("# largest |change| from the last mesh: " + ", ".join(f"{100 * w:.4f} %" for w in worst))


def print_thin_limit(a):
    plate = plate_of(a)
    runs = thin_limit_runs(plate, lambda p: Mesh.of_size(p, a.cell_size[0], a.layers[0], a.edge),
                           a.band, a.threads)
    rows = extrapolate(runs, a.band)
    print(f"# ccx wall times: {', '.join(f'{r.wall_s:.1f} s' for r in runs)}")
    print("# mode  f(h)_Hz  f(h/2)_Hz  f(h/4)_Hz  f_K_Hz  3D/f_K-1  worst_MAC")
    for k, r in enumerate(rows):
        print(f"{k + 1:3d}  {r[0]:10.4f}  {r[1]:10.4f}  {r[2]:10.4f}  {r[3]:10.4f}  "
              f"{100 * (r[0] / r[3] - 1):+.3f}%  {r[4]:.5f}")
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"plate": dataclasses.asdict(plate), "rows": rows.tolist(),
                       "wall_s": [r.wall_s for r in runs]}, f, indent=1)


def parse_arguments(argv):
    p = argparse.ArgumentParser(description=__doc__[:__doc__.index("\n\n")],
                                formatter_class=argparse.RawDescriptionHelpFormatter,
                                epilog=__doc__[__doc__.index("Commands"):])
    p.add_argument("command", choices=["modes", "convergence", "thin-limit"])
    default = Plate()
    for name, field, help_text in [("--lx", "length_x_m", "m"), ("--ly", "length_y_m", "m"),
                                   ("--h", "thickness_m", "m"), ("--E", "youngs_modulus_Pa", "Pa"),
                                   ("--rho", "density_kg_m3", "kg/m^3"), ("--nu", "poissons_ratio", ""),
                                   ("--k", "corner_spring_N_m", "each corner spring, N/m")]:
        p.add_argument(name, type=float, default=getattr(default, field),
                       help=f"{help_text} (default {getattr(default, field)})")
    p.add_argument("--cell-size", type=float, nargs="+", default=[0.0125],
                   help="in-plane element size(s), m (convergence: one mesh each; default 0.0125)")
    p.add_argument("--layers", type=int, nargs="+", default=[2],
                   help="elements through the thickness, even (convergence: one mesh each "
                        "further count; default 2)")
    p.add_argument("--edge", type=float, default=0.25,
                   help="grade the in-plane elements down to this times the thickness at the free "
                        "edges (default 0.25; 0: a uniform mesh)")
    p.add_argument("--band", type=float, default=1000.0, help="the band, Hz (default 1000)")
    p.add_argument("--count", type=int, default=40, help="modes: how many (default 40)")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--json", help="thin-limit: also write the table to this file")
    return p.parse_args(argv)


def main(argv=None):
    a = parse_arguments(argv)
    if shutil.which(CCX) is None:
        print(f"solid_plate: error: CalculiX ({CCX}) is not installed", file=sys.stderr)
        return 2
    {"modes": print_modes, "convergence": print_convergence, "thin-limit": print_thin_limit}[a.command](a)
    return 0


if __name__ == "__main__":
    sys.exit(main())
