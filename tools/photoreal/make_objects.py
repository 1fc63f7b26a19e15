#!/usr/bin/env python3
"""Writes the photoreal test set's models folder (BOP layout, python3 + numpy, deterministic).

  OUT/obj_00000{1..5}.ply      ppc's demo objects 1-4 and the held-out object 5
                               (tools/make_demo_objects.py --holdout, unchanged)
  OUT/obj_000100.ply ...       procedural objects that no training pool contains (ids >= 100):
                                 100 gear  12-tooth extruded gear, one red tooth, a hub stripe
                                 101 knot  trefoil-knot tube, a colour ramp along the knot
                                 102 vase  wavy surface of revolution with a colour spiral
  OUT/models_info.json         entries for all of them (diameter, min_*, size_*; object 4 keeps
                               its discrete symmetry; the procedural ones have none: their
                               colours break the geometric symmetries)

Usage: /usr/bin/python3 tools/photoreal/make_objects.py --out DIR
"""
import argparse
import json
import os
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
import make_demo_objects as demo  # noqa: E402  (tools/make_demo_objects.py)

TWO_PI = 2.0 * np.pi


def make_gear():
    """An extruded gear: 12 teeth on a 45 mm radius, 30 mm thick (z in [-15, 15])."""
    n_out, teeth = 192, 12
    u = np.arange(n_out) * TWO_PI / n_out
    phase = (u * teeth / TWO_PI) % 1.0
    r = np.where(phase < 0.5, 58.0, 45.0)  # square teeth
    ring = np.stack([r * np.cos(u), r * np.sin(u)], axis=1)
    levels = np.linspace(-15.0, 15.0, 7)
    side = np.vstack([np.column_stack([ring, np.full(n_out, z)]) for z in levels])
    faces = list(demo.grid_faces(n_out, len(levels)))
    verts = [side]
    base = len(side)
    for z, flip in ((-15.0, True), (15.0, False)):  # caps: fan around a centre vertex, 4 rings
        rings = [np.column_stack([ring * s, np.full(n_out, z)]) for s in (0.25, 0.5, 0.75)]
        cap = np.vstack([np.array([[0.0, 0.0, z]])] + rings)
        c = base
        for i in range(n_out):
            i1 = (i + 1) % n_out
            f = (c, c + 1 + i, c + 1 + i1)
            faces.append(f[::-1] if flip else f)
        for k in range(2):
            a0, b0 = c + 1 + k * n_out, c + 1 + (k + 1) * n_out
            for i in range(n_out):
                i1 = (i + 1) % n_out
                quad = [(a0 + i, b0 + i, b0 + i1), (a0 + i, b0 + i1, a0 + i1)]
                faces += [q[::-1] for q in quad] if flip else quad
        outer = levels.tolist().index(z) * n_out  # the side ring at this z
        a0 = c + 1 + 2 * n_out
        for i in range(n_out):
            i1 = (i + 1) % n_out
            quad = [(a0 + i, outer + i, outer + i1), (a0 + i, outer + i1, a0 + i1)]
            faces += [q[::-1] for q in quad] if flip else quad
        verts.append(cap)
        base += len(cap)
    part = demo.Part(np.vstack(verts), np.array(faces, dtype=np.int64)).orient_outward()
    x, y, z = part.verts.T
    ang = np.arctan2(y, x) % TWO_PI
    rad = np.hypot(x, y)
    cols = np.tile([0.55, 0.58, 0.62], (len(x), 1))       # steel grey
    cols[rad > 50.0] = [0.2, 0.35, 0.75]                     # blue teeth
    cols[(rad > 50.0) & (ang < TWO_PI / teeth)] = [0.9, 0.12, 0.1]  # one red tooth
    cols[(rad < 20.0) & (z > 14.0)] = [0.95, 0.8, 0.15]      # yellow hub on top
    cols[(np.abs(y) < 5.0) & (x > 0) & (rad < 45.0) & (z > 14.0)] = [0.1, 0.1, 0.1]  # hub stripe
    part.colors = cols
    return part


def make_knot():
    """A trefoil knot tube: centreline (sin t + 2 sin 2t, cos t - 2 cos 2t, -sin 3t) * 16 mm."""
    nu, nv = 240, 16
    t = np.arange(nu) * TWO_PI / nu
    c = np.stack([np.sin(t) + 2 * np.sin(2 * t), np.cos(t) - 2 * np.cos(2 * t), -np.sin(3 * t)], 1)
    c *= 16.0
    tangent = np.roll(c, -1, 0) - np.roll(c, 1, 0)
    tangent /= np.linalg.norm(tangent, axis=1, keepdims=True)
    normal = np.cross(tangent, [0.0, 0.0, 1.0])
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)
    binormal = np.cross(tangent, normal)
    v = np.arange(nv) * TWO_PI / nv
    radius = 9.0
    verts = (c[None] + radius * (np.cos(v)[:, None, None] * normal[None] +
                                 np.sin(v)[:, None, None] * binormal[None])).reshape(-1, 3)
    part = demo.Part(verts, demo.grid_faces(nu, nv, periodic_v=True)).orient_outward()
    along = np.tile(t / TWO_PI, nv)
    part.colors = np.array([demo.hsv_like(0.8 * a) for a in along]) * 0.85 + 0.1
    return part


def make_vase():
    """A surface of revolution (radius 22-45 mm, height 150 mm) with a colour spiral."""
    def fn(u, v):
        z = -75.0 * np.cos(v)
        r = (30.0 + 12.0 * np.sin(z / 22.0) + 6.0 * np.cos(z / 9.0)) * \
            np.clip(1.5 * np.sin(v), 0, 1)
        return r * np.cos(u), r * np.sin(u), z
    part = demo.closed_surface(fn, 72, 48)
    x, y, z = part.verts.T
    ang = np.arctan2(y, x)
    spiral = ((ang + z / 25.0) % (TWO_PI / 3.0)) < 0.7
    cols = np.tile([0.85, 0.8, 0.7], (len(x), 1))           # cream glaze
    cols[spiral] = [0.6, 0.15, 0.1]                          # terracotta spiral
    cols[(np.abs(ang - 1.0) < 0.3) & (np.abs(z) < 15.0)] = [0.1, 0.4, 0.2]  # green marker
    cols[z > 70.0] = [0.25, 0.2, 0.18]                       # dark rim
    part.colors = cols
    return part


PROCEDURAL = {100: make_gear, 101: make_knot, 102: make_vase}


def info_entry(part):
    v = part.verts.astype(np.float32).astype(np.float64)
    lo, hi = v.min(0), v.max(0)
    entry = {"diameter": round(demo.diameter(part.verts), 6)}
    for k, a in enumerate("xyz"):
        entry["min_" + a] = round(float(lo[k]), 6)
    for k, a in enumerate("xyz"):
        entry["size_" + a] = round(float(hi[k] - lo[k]), 6)
    return entry


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out", required=True, help="models folder to write (created)")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    subprocess.run([sys.executable, os.path.join(os.path.dirname(HERE), "make_demo_objects.py"),
                    "--holdout", "--out", args.out], check=True)
    path = os.path.join(args.out, "models_info.json")
    with open(path) as f:
        info = json.load(f)
    for obj_id, make in PROCEDURAL.items():
        part = make()
        assert 2000 <= len(part.verts) <= 10000, (obj_id, len(part.verts))
        demo.write_ply(part, os.path.join(args.out, f"obj_{obj_id:06d}.ply"))
        info[str(obj_id)] = info_entry(part)
        print(f"obj {obj_id}: {len(part.verts)} vertices, {len(part.faces)} faces, "
              f"diameter {info[str(obj_id)]['diameter']:.1f} mm")
    with open(path + ".tmp", "w") as f:
        json.dump(info, f, indent=2, sort_keys=True)
        f.write("\n")
    os.replace(path + ".tmp", path)


if __name__ == "__main__":
    main()
