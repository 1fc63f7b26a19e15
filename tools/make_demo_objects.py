#!/usr/bin/env python3
"""Writes ppc's demo object set in BOP model layout (python3 + numpy only, deterministic).

  tools/demo_assets/models/obj_00000{1..4}.ply   binary little-endian PLY, mm, vertex normals+colours
  tools/demo_assets/models/models_info.json      diameter, min_*, size_*, symmetries_discrete

Objects (colour patterns make rotations observable):
  1 mug     cylinder with colour bands, a coloured emblem on one side and a red handle (~110 mm)
  2 box     box whose six faces carry different colours and patterns (~130 mm)
  3 duck    yellow body, head, orange beak, dark eyes, white wing patches (~150 mm)
  4 bottle  elliptic bottle exactly 180-degree symmetric about z, colours included (~170 mm)

With --holdout, also object 5, never used to choose any setting of ppc (the check of issue 5's
"objects it has never seen"):
  5 kettle  squat body with a checker belt, cone spout, arched handle, lid knob (~200 mm)

Usage: /usr/bin/python3 tools/make_demo_objects.py [--out tools/demo_assets/models] [--holdout]
"""
import argparse
import json
import os

import numpy as np

TWO_PI = 2.0 * np.pi


class Part:
    """A triangle mesh part: vertices (N x 3, mm), faces (M x 3), colours (N x 3 in [0, 1])."""

    def __init__(self, verts, faces, colors=None, normals=None):
        self.verts = np.asarray(verts, dtype=np.float64)
        self.faces = np.asarray(faces, dtype=np.int64)
        self.colors = np.full_like(self.verts, 0.5) if colors is None else np.asarray(colors, float)
        self.normals = normals

    def orient_outward(self):
        """Flips the faces if the (closed) part's signed volume is negative."""
        a, b, c = (self.verts[self.faces[:, k]] for k in range(3))
        if np.einsum("ij,ij->i", a, np.cross(b, c)).sum() < 0:
            self.faces = self.faces[:, ::-1].copy()
        return self


def grid_faces(nu, nv, periodic_v=False):
    """Quad-grid triangles over an nu (periodic) x nv vertex grid, index = j * nu + i."""
    faces = []
    rows = nv if periodic_v else nv - 1
    for j in range(rows):
        j1 = (j + 1) % nv
        for i in range(nu):
            i1 = (i + 1) % nu
            a, b, c, d = j * nu + i, j * nu + i1, j1 * nu + i1, j1 * nu + i
            faces += [(a, b, c), (a, c, d)]
    return np.array(faces)


def closed_surface(fn, nu, nv):
    """A sphere-topology surface from fn(u, v) -> (x, y, z) arrays, u in [0, 2pi) periodic,
    v in (0, pi) inner rows plus the two poles fn(., 0) and fn(., pi) as single vertices."""
    u = np.arange(nu) * TWO_PI / nu
    v = (np.arange(nv) + 1) * np.pi / (nv + 1)
    uu, vv = np.meshgrid(u, v)
    body = np.stack(fn(uu, vv), axis=-1).reshape(-1, 3)
    north = np.array(fn(np.zeros(1), np.zeros(1))).reshape(1, 3)
    south = np.array(fn(np.zeros(1), np.full(1, np.pi))).reshape(1, 3)
    verts = np.vstack([body, north, south])
    faces = list(grid_faces(nu, nv))
    n_id, s_id = nu * nv, nu * nv + 1
    last = (nv - 1) * nu
    for i in range(nu):
        i1 = (i + 1) % nu
        faces.append((n_id, i1, i))
        faces.append((s_id, last + i, last + i1))
    return Part(verts, faces).orient_outward()


def torus(r_major, r_minor, nu, nv, arc=TWO_PI):
    """A torus in the xz plane around the origin (all of it; `arc` unused parts are hidden)."""
    u = np.arange(nu) * arc / nu
    v = np.arange(nv) * TWO_PI / nv
    uu, vv = np.meshgrid(u, v)
    x = (r_major + r_minor * np.cos(vv)) * np.cos(uu)
    z = (r_major + r_minor * np.cos(vv)) * np.sin(uu)
    y = r_minor * np.sin(vv)
    verts = np.stack([x, y, z], axis=-1).reshape(-1, 3)
    return Part(verts, grid_faces(nu, nv, periodic_v=True)).orient_outward()


def merge(parts):
    verts, faces, colors, base = [], [], [], 0
    for p in parts:
        verts.append(p.verts)
        faces.append(p.faces + base)
        colors.append(p.colors)
        base += len(p.verts)
    return Part(np.vstack(verts), np.vstack(faces), np.vstack(colors))


def vertex_normals(part):
    a, b, c = (part.verts[part.faces[:, k]] for k in range(3))
    fn = np.cross(b - a, c - a)
    n = np.zeros_like(part.verts)
    for k in range(3):
        np.add.at(n, part.faces[:, k], fn)
    return n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)


def hsv_like(h):
    """A saturated colour from a hue in [0, 1)."""
    k = (np.array([5.0, 3.0, 1.0]) + h * 6.0) % 6.0
    return 1.0 - np.clip(np.minimum(k, 4.0 - k), 0.0, 1.0)


def make_mug():
    def body(u, v):  # rounded cylinder: radius 40, height 90
        r = 40.0 * np.clip(1.4 * np.sin(v), 0.0, 1.0)
        z = -45.0 * np.clip(1.6 * np.cos(v), -1.0, 1.0)
        return r * np.cos(u), r * np.sin(u), z
    cup = closed_surface(body, 64, 40)
    x, y, z = cup.verts.T
    band = np.floor((z + 45.0) / 15.0).astype(int) % 3
    cols = np.array([[0.15, 0.35, 0.8], [0.95, 0.95, 0.9], [0.2, 0.65, 0.3]])[band]
    ang = np.arctan2(y, x)
    emblem = (np.abs(ang - np.pi / 2) < 0.5) & (np.abs(z) < 20.0)
    cols[emblem] = [0.95, 0.75, 0.1]
    cols[z > 43.0] = [0.3, 0.2, 0.15]  # dark coffee top
    cup.colors = cols
    handle = torus(24.0, 6.0, 40, 14)
    handle.verts[:, 0] -= 40.0  # handle centred on the -x side
    handle.colors = np.tile([0.85, 0.1, 0.1], (len(handle.verts), 1))
    return merge([cup, handle])


def box_face(origin, du, dv, n, pattern, color_a, color_b):
    s = np.linspace(0.0, 1.0, n)
    ss, tt = np.meshgrid(s, s)
    verts = origin + ss.reshape(-1, 1) * du + tt.reshape(-1, 1) * dv
    faces = []
    for j in range(n - 1):
        for i in range(n - 1):
            a, b, c, d = j * n + i, j * n + i + 1, (j + 1) * n + i + 1, (j + 1) * n + i
            faces += [(a, b, c), (a, c, d)]
    mask = pattern(ss.reshape(-1), tt.reshape(-1))
    colors = np.where(mask[:, None], color_a, color_b)
    return Part(verts, faces, colors)


def make_box():
    hx, hy, hz = 50.0, 35.0, 25.0
    patterns = [
        lambda s, t: (np.floor(s * 4) + np.floor(t * 4)) % 2 == 0,       # checker
        lambda s, t: np.floor(s * 6) % 2 == 0,                           # stripes
        lambda s, t: (s - 0.5) ** 2 + (t - 0.5) ** 2 < 0.09,             # disc
        lambda s, t: np.abs(s - t) < 0.15,                               # diagonal
        lambda s, t: (np.abs(s - 0.5) < 0.12) | (np.abs(t - 0.5) < 0.12),  # cross
        lambda s, t: t < 0.35,                                           # half
    ]
    corners = [  # origin, du, dv (right-handed outward with du x dv)
        ([hx, -hy, -hz], [0, 2 * hy, 0], [0, 0, 2 * hz]),
        ([-hx, hy, -hz], [0, -2 * hy, 0], [0, 0, 2 * hz]),
        ([hx, hy, -hz], [-2 * hx, 0, 0], [0, 0, 2 * hz]),
        ([-hx, -hy, -hz], [2 * hx, 0, 0], [0, 0, 2 * hz]),
        ([-hx, -hy, hz], [2 * hx, 0, 0], [0, 2 * hy, 0]),
        ([-hx, hy, -hz], [2 * hx, 0, 0], [0, -2 * hy, 0]),
    ]
    parts = []
    for k, (o, du, dv) in enumerate(corners):
        ca, cb = hsv_like(k / 6.0), 0.35 + 0.6 * hsv_like((k / 6.0 + 0.5) % 1.0) * 0.6
        parts.append(box_face(np.array(o, float), np.array(du, float), np.array(dv, float), 21,
                              patterns[k], ca, cb))
    return merge(parts)


def ellipsoid(c, r, nu, nv, color):
    def fn(u, v):
        return (c[0] + r[0] * np.sin(v) * np.cos(u), c[1] + r[1] * np.sin(v) * np.sin(u),
                c[2] + r[2] * np.cos(v))
    p = closed_surface(fn, nu, nv)
    p.colors = np.tile(color, (len(p.verts), 1))
    return p


def make_duck():
    body = ellipsoid([0, 0, -10], [65, 42, 35], 56, 32, [0.98, 0.85, 0.1])
    x, y, z = body.verts.T
    wing = (np.abs(y) > 30) & (x > -30) & (x < 25) & (z > -15)
    body.colors[wing] = [0.95, 0.95, 0.95]
    body.colors[x < -55] = [0.55, 0.35, 0.1]  # tail
    head = ellipsoid([38, 0, 38], [25, 22, 24], 40, 24, [0.98, 0.85, 0.1])
    hx, hy, hz = head.verts.T
    eye = (hx > 48) & (np.abs(np.abs(hy) - 11) < 5) & (np.abs(hz - 45) < 5)
    head.colors[eye] = [0.05, 0.05, 0.1]
    beak = ellipsoid([68, 0, 33], [16, 10, 5], 24, 12, [0.95, 0.45, 0.05])
    return merge([body, head, beak])


def make_bottle():
    """Exactly invariant under (x, y, z) -> (-x, -y, z): the second half of every ring is the
    negated first half, colours depend on x*y, x^2, y^2, z only."""
    nu, nv = 64, 44

    def fn(u, v):
        z = -80.0 * np.cos(v)
        neck = np.where(z > 40.0, 0.45, 1.0)
        r = np.clip(1.3 * np.sin(v), 0.0, 1.0) * neck
        return 45.0 * r * np.cos(u), 28.0 * r * np.sin(u), z
    p = closed_surface(fn, nu, nv)
    for j in range(nv):  # exact symmetry: ring index i + nu/2 is the negation of i
        ring = p.verts[j * nu:(j + 1) * nu]
        ring[nu // 2:, 0] = -ring[:nu // 2, 0]
        ring[nu // 2:, 1] = -ring[:nu // 2, 1]
        ring[nu // 2:, 2] = ring[:nu // 2, 2]
    for pole in (nu * nv, nu * nv + 1):
        p.verts[pole, :2] = 0.0
    x, y, z = p.verts.T
    cols = np.tile([0.9, 0.9, 0.85], (len(x), 1))
    cols[(x * y > 0) & (z < 40)] = [0.1, 0.55, 0.75]      # two opposite blue quadrants
    cols[(np.abs(z) < 12) & (x * x > 900.0)] = [0.85, 0.15, 0.2]  # red labels on +-x
    cols[z > 40] = [0.2, 0.2, 0.2]                       # dark neck
    cols[(z < -30) & (y * y > 400.0)] = [0.95, 0.7, 0.1]  # yellow base bands on +-y
    p.colors = cols
    normals = vertex_normals(p)
    for j in range(nv):
        ring = normals[j * nu:(j + 1) * nu]
        ring[nu // 2:, :2] = -ring[:nu // 2, :2]
        ring[nu // 2:, 2] = ring[:nu // 2, 2]
    normals[[nu * nv, nu * nv + 1], :2] = 0.0
    p.normals = normals
    check_symmetric(p)
    return p


def make_kettle():
    body = ellipsoid([0, 0, 0], [60, 60, 48], 60, 36, [0.75, 0.78, 0.82])
    x, y, z = body.verts.T
    ang = np.arctan2(y, x)
    belt = np.abs(z) < 14
    checker = (np.floor((ang + np.pi) / (np.pi / 8)) + np.floor((z + 14) / 14)) % 2 == 0
    body.colors[belt & checker] = [0.1, 0.2, 0.55]
    body.colors[z < -40] = [0.2, 0.2, 0.2]                 # dark base
    body.colors[(z > 20) & (np.abs(ang) < 0.6)] = [0.9, 0.5, 0.1]  # orange patch above the spout

    def spout_fn(u, v):  # a cone along +x, from the body's side to the tip
        t = v / np.pi
        r = 14.0 * (1.0 - 0.65 * t)
        return 45.0 + 60.0 * t, r * np.cos(u), 5.0 + 35.0 * t + r * np.sin(u)
    spout = closed_surface(spout_fn, 24, 16)
    spout.colors = np.tile([0.15, 0.6, 0.3], (len(spout.verts), 1))
    handle = torus(30.0, 6.0, 40, 12)
    handle.verts[:, 0] -= 55.0   # arched on the -x side
    handle.verts[:, 2] += 10.0
    handle.colors = np.tile([0.55, 0.1, 0.45], (len(handle.verts), 1))
    knob = ellipsoid([0, 0, 52], [12, 12, 9], 20, 10, [0.85, 0.15, 0.15])
    return merge([body, spout, handle, knob])


def check_symmetric(part):
    flipped = part.verts * np.array([-1.0, -1.0, 1.0])
    key = {tuple(v): i for i, v in enumerate(part.verts)}
    perm = np.array([key[tuple(v)] for v in flipped])  # KeyError if not symmetric
    assert np.array_equal(part.colors[perm], part.colors)
    faces = {tuple(sorted(f)) for f in part.faces.tolist()}
    assert all(tuple(sorted(perm[f])) in faces for f in part.faces)


def write_ply(part, path):
    normals = part.normals if part.normals is not None else vertex_normals(part)
    n, m = len(part.verts), len(part.faces)
    vdt = np.dtype([(k, "<f4") for k in ("x", "y", "z", "nx", "ny", "nz")] +
                   [(k, "u1") for k in ("red", "green", "blue")])
    vert = np.empty(n, dtype=vdt)
    for k, name in enumerate("xyz"):
        vert[name] = part.verts[:, k]
        vert["n" + name] = normals[:, k]
    for k, name in enumerate(("red", "green", "blue")):
        vert[name] = np.clip(np.round(part.colors[:, k] * 255.0), 0, 255)
    fdt = np.dtype([("n", "u1"), ("i", "<i4", (3,))])
    face = np.empty(m, dtype=fdt)
    face["n"] = 3
    face["i"] = part.faces
    header = ("ply\nformat binary_little_endian 1.0\ncomment ppc demo object (tools/make_demo_objects.py)\n"
              f"element vertex {n}\n" +
              "".join(f"property float {k}\n" for k in ("x", "y", "z", "nx", "ny", "nz")) +
              "property uchar red\nproperty uchar green\nproperty uchar blue\n"
              f"element face {m}\nproperty list uchar int vertex_indices\nend_header\n")
    with open(path + ".tmp", "wb") as f:
        f.write(header.encode("ascii"))
        f.write(vert.tobytes())
        f.write(face.tobytes())
    os.replace(path + ".tmp", path)


def diameter(verts):
    v = verts.astype(np.float32)  # the values stored in the PLY
    best = 0.0
    for s in range(0, len(v), 512):
        d = ((v[s:s + 512, None, :].astype(np.float64) - v[None, :, :]) ** 2).sum(-1)
        best = max(best, float(d.max()))
    return float(np.sqrt(best))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    here = os.path.dirname(os.path.abspath(__file__))
    parser.add_argument("--out", default=os.path.join(here, "demo_assets", "models"))
    parser.add_argument("--holdout", action="store_true", help="also write object 5 (kettle), for held-out checks")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    objects = [make_mug(), make_box(), make_duck(), make_bottle()] + ([make_kettle()] if args.holdout else [])
    info = {}
    for obj_id, part in enumerate(objects, start=1):
        assert 2000 <= len(part.verts) <= 10000, (obj_id, len(part.verts))
        write_ply(part, os.path.join(args.out, f"obj_{obj_id:06d}.ply"))
        v = part.verts.astype(np.float32).astype(np.float64)
        lo, hi = v.min(0), v.max(0)
        entry = {"diameter": round(diameter(part.verts), 6)}
        for k, a in enumerate("xyz"):
            entry["min_" + a] = round(float(lo[k]), 6)
        for k, a in enumerate("xyz"):
            entry["size_" + a] = round(float(hi[k] - lo[k]), 6)
        if obj_id == 4:
            entry["symmetries_discrete"] = [[-1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]]
        info[str(obj_id)] = entry
        print(f"obj {obj_id}: {len(part.verts)} vertices, {len(part.faces)} faces, "
              f"diameter {entry['diameter']:.1f} mm")
    path = os.path.join(args.out, "models_info.json")
    with open(path + ".tmp", "w") as f:
        json.dump(info, f, indent=2, sort_keys=True)
        f.write("\n")
    os.replace(path + ".tmp", path)


if __name__ == "__main__":
    main()
