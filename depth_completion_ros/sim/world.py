"""Procedural worlds: an NCD-style campus (courtyards, arches, a narrow garden passage), the same
campus opening onto parkland with distant structure (`park`), and a street domain (Virtual
KITTI-like) for synthetic pre-training. Deterministic for a seed.

A world is one triangle mesh with a material per face and the route a sensor rig follows.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import partial

import numpy as np
import trimesh


@dataclass
class Material:
    """Surface appearance: `kind` selects the texture function in textures.py, `params` tune it."""

    kind: str
    albedo: float
    params: dict = field(default_factory=dict)
    seed: int = 0


@dataclass
class World:
    style: str
    seed: int
    mesh: trimesh.Trimesh
    face_material: np.ndarray  # (F,) index into materials
    materials: list
    route: np.ndarray  # (K, 2) waypoints (x, y) the rig walks or drives through
    ground_coeffs: np.ndarray  # gentle slopes: z = sum a*sin(b.x + c)

    def ground_height(self, xy: np.ndarray) -> np.ndarray:
        return ground_height(self.ground_coeffs, xy)


def ground_height(coeffs: np.ndarray, xy: np.ndarray) -> np.ndarray:
    xy = np.atleast_2d(xy)
    return sum(a * np.sin(bx * xy[:, 0] + by * xy[:, 1] + c) for a, bx, by, c in coeffs)


class _Builder:
    """Collects meshes with their materials; boxes sit on the sloped ground."""

    def __init__(self, rng: np.random.Generator, ground_coeffs: np.ndarray):
        self.rng = rng
        self.coeffs = ground_coeffs
        self.meshes: list[trimesh.Trimesh] = []
        self.mat_of_mesh: list[int] = []
        self.materials: list[Material] = []

    def material(self, kind: str, albedo: float, **params) -> int:
        self.materials.append(Material(kind, float(albedo), params, int(self.rng.integers(1 << 30))))
        return len(self.materials) - 1

    def add(self, mesh: trimesh.Trimesh, material: int):
        self.meshes.append(mesh)
        self.mat_of_mesh.append(material)

    def base_z(self, x0, x1, y0, y1) -> float:
        xs, ys = np.meshgrid(np.linspace(x0, x1, 5), np.linspace(y0, y1, 5))
        return float(ground_height(self.coeffs, np.c_[xs.ravel(), ys.ravel()]).min()) - 0.3

    def box(self, x0, x1, y0, y1, height, material, z0=None):
        """Axis-aligned box on the ground (z0 None) or from z0 up, `height` above the highest ground point."""
        if z0 is None:
            xs, ys = np.meshgrid(np.linspace(x0, x1, 5), np.linspace(y0, y1, 5))
            top = float(ground_height(self.coeffs, np.c_[xs.ravel(), ys.ravel()]).max()) + height
            z0 = self.base_z(x0, x1, y0, y1)
        else:
            top = z0 + height
        b = trimesh.creation.box(extents=(x1 - x0, y1 - y0, top - z0))
        b.apply_translation(((x0 + x1) / 2, (y0 + y1) / 2, (z0 + top) / 2))
        self.add(b, material)

    def building(self, x0, x1, y0, y1, height):
        """A building with its own facade material (stone blocks, window grid, doors)."""
        r = self.rng
        mat = self.material(
            "facade", r.uniform(0.35, 0.7), ground=self.base_z(x0, x1, y0, y1) + 0.3,
            block_w=r.uniform(0.4, 0.9), block_h=r.uniform(0.2, 0.45),
            win_dx=r.uniform(2.4, 3.6), win_w=r.uniform(0.9, 1.5), storey=r.uniform(3.2, 4.0),
            win_h=r.uniform(1.4, 2.0), door_every=int(r.integers(3, 7)), ground_floor=r.uniform(0.6, 1.0),
        )
        self.box(x0, x1, y0, y1, height, mat)
        return mat

    def arch_block(self, x0, x1, y0, y1, height, gap_y0, gap_y1, gap_h):
        """A building pierced by an arched gateway along x (walkable, gap_h high)."""
        mat = self.building(x0, x1, y0, gap_y0, height)
        self.box(x0, x1, gap_y1, y1, height, mat)
        z_lintel = float(ground_height(self.coeffs, np.array([[(x0 + x1) / 2, (gap_y0 + gap_y1) / 2]]))[0]) + gap_h
        top = self.base_z(x0, x1, gap_y0, gap_y1) + 0.3 + height
        self.box(x0, x1, gap_y0, gap_y1, top - z_lintel, mat, z0=z_lintel)
        # Stepped round soffit under the lintel so the opening reads as an arch.
        radius = (gap_y1 - gap_y0) / 2
        spring = z_lintel - radius
        for k in range(6):
            z_a, z_b = spring + radius * k / 6, spring + radius * (k + 1) / 6
            fill = radius - np.sqrt(max(radius**2 - (z_b - spring) ** 2, 0.0))
            self.box(x0, x1, gap_y0, gap_y0 + fill, z_b - z_a, mat, z0=z_a)
            self.box(x0, x1, gap_y1 - fill, gap_y1, z_b - z_a, mat, z0=z_a)

    def tree(self, x, y):
        r = self.rng
        z = float(ground_height(self.coeffs, np.array([[x, y]]))[0])
        trunk_h, trunk_r = r.uniform(2.0, 3.5), r.uniform(0.12, 0.3)
        trunk = trimesh.creation.cylinder(radius=trunk_r, height=trunk_h + 0.5, sections=12)
        trunk.apply_translation((x, y, z + trunk_h / 2 - 0.25))
        self.add(trunk, self.material("bark", r.uniform(0.15, 0.3)))
        crown = trimesh.creation.icosphere(subdivisions=2, radius=1.0)
        crown.vertices *= r.uniform(1.5, 3.0) * (1 + 0.15 * r.standard_normal(crown.vertices.shape))
        crown.vertices[:, 2] *= r.uniform(0.8, 1.3)
        crown.apply_translation((x, y, z + trunk_h + 1.2))
        self.add(crown, self.material("foliage", r.uniform(0.12, 0.3)))

    def pole(self, x, y, height=None, radius=None):
        r = self.rng
        z = float(ground_height(self.coeffs, np.array([[x, y]]))[0])
        height = height or r.uniform(3.0, 6.0)
        p = trimesh.creation.cylinder(radius=radius or r.uniform(0.04, 0.08), height=height + 0.3, sections=10)
        p.apply_translation((x, y, z + height / 2 - 0.15))
        self.add(p, self.material("metal", r.uniform(0.2, 0.5)))

    def bench(self, x, y, along_x: bool):
        r = self.rng
        mat = self.material("wood", r.uniform(0.3, 0.55))
        lx, ly = (1.8, 0.5) if along_x else (0.5, 1.8)
        self.box(x - lx / 2, x + lx / 2, y - ly / 2, y + ly / 2, 0.45, mat)
        if along_x:
            self.box(x - lx / 2, x + lx / 2, y + ly / 2 - 0.08, y + ly / 2, 0.9, mat)
        else:
            self.box(x + lx / 2 - 0.08, x + lx / 2, y - ly / 2, y + ly / 2, 0.9, mat)

    def hedge(self, x0, x1, y0, y1):
        self.box(x0, x1, y0, y1, self.rng.uniform(0.8, 1.5), self.material("hedge", self.rng.uniform(0.12, 0.25)))

    def wall(self, x0, x1, y0, y1, height=None):
        self.box(x0, x1, y0, y1, height or self.rng.uniform(1.0, 2.6),
                 self.material("wall", self.rng.uniform(0.35, 0.6), block_w=0.3, block_h=0.1))

    def ground(self, x0, x1, y0, y1, region_kind, cell=1.0):
        """Sloped ground grid; `region_kind(xy) -> material index` per cell."""
        xs = np.arange(x0, x1 + cell, cell)
        ys = np.arange(y0, y1 + cell, cell)
        gx, gy = np.meshgrid(xs, ys)
        verts = np.c_[gx.ravel(), gy.ravel(), ground_height(self.coeffs, np.c_[gx.ravel(), gy.ravel()])]
        nx = len(xs)
        i, j = np.meshgrid(np.arange(len(ys) - 1), np.arange(nx - 1), indexing="ij")
        a = (i * nx + j).ravel()
        b, c, d = a + 1, a + nx, a + nx + 1
        faces = np.r_[np.c_[a, b, d], np.c_[a, d, c]]
        mesh = trimesh.Trimesh(verts, faces, process=False)
        mats = region_kind(mesh.triangles_center[:, :2])
        for m in np.unique(mats):
            self.add(trimesh.Trimesh(verts, faces[mats == m], process=False), int(m))

    def build(self, style, seed, route) -> World:
        face_material = np.concatenate([np.full(len(m.faces), k, np.int32) for m, k in zip(self.meshes, self.mat_of_mesh)])
        mesh = trimesh.util.concatenate(self.meshes)
        return World(style, seed, mesh, face_material, self.materials, np.asarray(route, float), self.coeffs)


def _slopes(rng, amplitude=0.4):
    return np.array([
        [rng.uniform(0.5, 1.0) * amplitude, rng.uniform(-0.06, 0.06), rng.uniform(-0.06, 0.06), rng.uniform(0, 2 * np.pi)]
        for _ in range(2)
    ])


def _split(rng, x0, x1, min_len=8.0):
    """Random cut points splitting [x0, x1] into building segments of at least min_len."""
    cuts = [x0]
    while x1 - cuts[-1] > 2 * min_len:
        cuts.append(cuts[-1] + rng.uniform(min_len, min(2.5 * min_len, x1 - cuts[-1] - min_len)))
    return cuts + [x1]


def _parkland(b: _Builder, west, g, dw, ds, dn, hc, east) -> float:
    """Park west of the first courtyard (to `west`) and south of the garden: trees, lamp posts, a
    bench, and buildings along its far edges. Returns the park's south limit."""
    rng = b.rng
    south = -ds - rng.uniform(40, 50)
    park_trees = [(rng.uniform(-west + 4, -dw - 3), rng.uniform(-ds - 6, hc + dn)) for _ in range(int(rng.integers(8, 14)))]
    park_trees += [(rng.uniform(g - 10, east + 10), rng.uniform(south + 4, -ds - 26)) for _ in range(int(rng.integers(5, 9)))]
    for x, y in park_trees:
        b.tree(x, y)
    b.building(-west - rng.uniform(10, 16), -west, hc + rng.uniform(2, 6), hc + dn + 10, rng.uniform(8, 20))
    cuts = _split(rng, -west, east + 20, min_len=14.0)
    for x0, x1 in zip(cuts[:-1], cuts[1:]):
        if rng.random() < 0.75:
            b.building(x0 + rng.uniform(0, 4), x1, south - rng.uniform(10, 16), south, rng.uniform(8, 20))
    for y in np.arange(rng.uniform(1, 5), hc, rng.uniform(7, 10)):
        b.pole(-rng.uniform(6, 12), y, height=rng.uniform(3.5, 5.0))
    b.bench(-rng.uniform(4, 8), rng.uniform(2, hc - 2), along_x=False)
    return south


def make_campus(seed: int, parkland: bool = False) -> World:
    """Courtyards, an arched block and the narrow passage to a garden. With `parkland` the first
    courtyard's west side and the garden's south end open onto a park with scattered trees and
    buildings 25-60 m out: the far field where 16 beams fall furthest behind 64."""
    rng = np.random.default_rng(seed)
    b = _Builder(rng, _slopes(rng))
    wc0, wc1, hc = rng.uniform(18, 26), rng.uniform(16, 24), rng.uniform(18, 26)
    sep = rng.uniform(8, 12)
    dn, ds, dw, de = (rng.uniform(8, 14) for _ in range(4))
    x_total = wc0 + sep + wc1
    height = lambda: rng.uniform(6, 20)  # noqa: E731

    # Courtyard 0 | arched block | courtyard 1, enclosed by building rows.
    arch_w, arch_h = rng.uniform(3.0, 4.0), rng.uniform(3.2, 4.2)
    arch_y = rng.uniform(3, hc - 3 - arch_w)
    b.arch_block(wc0, wc0 + sep, 0, hc, height(), arch_y, arch_y + arch_w, arch_h)
    cuts = _split(rng, -dw, x_total + de)
    for x0, x1 in zip(cuts[:-1], cuts[1:]):
        b.building(x0, x1, hc, hc + dn, height())
    # The west row closes the first courtyard; with parkland it stands at the park's far side. Its
    # distance comes from a generator of its own, so the rest of the layout is the seed's campus.
    west = np.random.default_rng([seed, 1]).uniform(45, 60) if parkland else 0.0
    b.building(-dw - west, -west, -ds, hc, height())
    b.building(x_total, x_total + de, -ds, hc, height())

    # South row with the narrow garden passage: down through a gap, a tight corner, then east.
    w = rng.uniform(1.2, 1.6)
    g = rng.uniform(0.35, 0.65) * wc0
    b.building(-dw, g, -ds, 0, height())
    cuts = _split(rng, g + w, x_total)
    for x0, x1 in zip(cuts[:-1], cuts[1:]):
        b.building(x0, x1, -ds, 0, height())
    leg = rng.uniform(6, 10)
    d3 = rng.uniform(6, 10)
    b.building(g - 8, g + w + leg, -ds - w - d3, -ds - w, rng.uniform(6, 12))
    b.wall(g - 0.3, g, -ds - w, -ds, 2.5)
    garden_x = g + w + leg

    # Courtyard furniture: trees, benches, lamp posts, hedges, a low wall.
    for cx0, cx1 in ((0, wc0), (wc0 + sep, x_total)):
        for _ in range(int(rng.integers(1, 3))):
            b.tree(rng.uniform(cx0 + 4, cx1 - 4), rng.uniform(hc * 0.55, hc - 4))
        b.bench(rng.uniform(cx0 + 3, cx1 - 3), hc - 1.5, along_x=True)
        b.pole(cx0 + 2.0, rng.uniform(2, hc - 2))
        b.pole(cx1 - 2.0, rng.uniform(2, hc - 2), radius=0.05)
        hx = rng.uniform(cx0 + 3, cx1 - 8)
        b.hedge(hx, hx + rng.uniform(3, 5), hc * 0.5 - 0.4, hc * 0.5 + 0.4)
    b.wall(wc0 + sep + 2, wc0 + sep + 6, 1.5, 1.8, 0.9)

    # Garden south of the row: trees, hedges and benches on grass, a wall at its end (or parkland).
    for _ in range(int(rng.integers(3, 6))):
        b.tree(rng.uniform(garden_x + 3, x_total + de), rng.uniform(-ds - 22, -ds - 4))
    b.hedge(garden_x + 1, garden_x + 1.8, -ds - 14, -ds - 6)
    b.bench(garden_x + 6, -ds - 11, along_x=True)
    b.pole(garden_x + 3, -ds - 2.5)
    ground_x0, ground_y0 = -dw - 30, -ds - 40
    if parkland:
        south = _parkland(b, west, g, dw, ds, dn, hc, x_total + de)
        ground_x0, ground_y0 = -west - 30, south - 30
    else:
        b.wall(garden_x, x_total + de, -ds - 26, -ds - 25.6)

    grass = b.material("grass", 0.25)
    paving = b.material("paving", 0.5, slab=rng.uniform(0.4, 0.8))
    gravel = b.material("gravel", 0.55)

    def ground_kind(xy):
        x, y = xy[:, 0], xy[:, 1]
        courtyard = (y > 0) & (y < hc) & (x > 0) & (x < x_total)
        path = (y < -ds) & (y > -ds - 2.5) & (x > g - 1) & (x < garden_x + 12)
        return np.where(courtyard, paving, np.where(path, gravel, grass))

    b.ground(ground_x0, x_total + de + 30, ground_y0, hc + dn + 30, ground_kind)

    yc = -ds - w / 2
    route = [
        (g + w / 2, hc * 0.4), (g + w / 2, 0.5), (g + w / 2, yc), (garden_x + 2.5, yc),
        (garden_x + 7, -ds - 5), (garden_x + 4, -ds - 9), (garden_x + 1.0, yc),
        (g + w / 2 + 0.02, yc), (g + w / 2, 0.5), (wc0 * 0.25, hc * 0.3), (wc0 * 0.25, hc * 0.75),
        (wc0 * 0.75, hc * 0.75), (wc0 - 1.5, arch_y + arch_w / 2), (wc0 + sep + 1.5, arch_y + arch_w / 2),
        (wc0 + sep + wc1 * 0.5, hc * 0.25), (x_total - 3, hc * 0.5), (wc0 + sep + wc1 * 0.5, hc * 0.8),
        (wc0 + sep + 1.5, arch_y + arch_w / 2), (wc0 - 1.5, arch_y + arch_w / 2), (g + w / 2, hc * 0.4),
    ]
    return b.build("campus", seed, route)


def make_street(seed: int) -> World:
    """A straight street with side streets, parked cars, trees, lamp posts and facades (Virtual KITTI-like)."""
    rng = np.random.default_rng(seed)
    b = _Builder(rng, _slopes(rng, amplitude=0.25))
    length = 260.0
    road_half = rng.uniform(3.5, 5.0)
    walk = rng.uniform(2.0, 3.5)
    asphalt = b.material("asphalt", 0.2, lane=road_half)
    sidewalk = b.material("paving", 0.5, slab=0.6)
    grass = b.material("grass", 0.25)

    for side in (-1, 1):
        x = 0.0
        while x < length:
            span = rng.uniform(10, 30)
            if rng.random() < 0.15:
                x += rng.uniform(8, 14)  # side street / gap
                continue
            setback = road_half + walk + rng.uniform(0, 3)
            depth = rng.uniform(8, 15)
            y0, y1 = (setback, setback + depth) if side > 0 else (-setback - depth, -setback)
            b.building(x, x + span, y0, y1, rng.uniform(6, 22))
            x += span + rng.uniform(0, 2)
        for xc in np.arange(rng.uniform(2, 10), length, rng.uniform(12, 22)):
            y = side * (road_half + walk * 0.7)
            b.tree(xc, y) if rng.random() < 0.6 else b.pole(xc, y, height=rng.uniform(5, 8), radius=0.1)
        for xc in np.arange(rng.uniform(0, 10), length, rng.uniform(6, 12)):
            if rng.random() < 0.55:
                yc = side * (road_half - 0.95)  # parked at the kerb, clear of the driving lane
                car = b.material("car", rng.uniform(0.1, 0.8))
                b.box(xc, xc + 4.3, yc - 0.9, yc + 0.9, rng.uniform(1.0, 1.2), car)
                z0 = b.base_z(xc, xc + 4.3, yc - 0.9, yc + 0.9) + 1.2
                b.box(xc + 1.0, xc + 3.3, yc - 0.8, yc + 0.8, rng.uniform(0.4, 0.6), car, z0=z0)

    def ground_kind(xy):
        y = np.abs(xy[:, 1])
        return np.where(y < road_half, asphalt, np.where(y < road_half + walk, sidewalk, grass))

    b.ground(-20, length + 20, -40, 40, ground_kind, cell=1.0)
    lane = -0.25 * road_half  # >= 0.7 m from the parked cars' flank
    route = [(2.0, lane), (length - 10, lane)]
    return b.build("street", seed, route)


WORLD_STYLES = {"campus": make_campus, "park": partial(make_campus, parkland=True), "street": make_street}


def make_world(seed: int, style: str = "campus") -> World:
    """A world of `style`; `park` is the campus with parkland, its World.style "campus" (the layout)."""
    if style not in WORLD_STYLES:
        raise ValueError(f"unknown world style {style!r}; choose from {sorted(WORLD_STYLES)}")
    return WORLD_STYLES[style](int(seed))
