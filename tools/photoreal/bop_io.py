"""BOP helpers shared by the Blender renderer and the split checker (python3 + numpy only).

Poses follow BOP: cam_R_m2c (row-major 3x3) and cam_t_m2c (mm) map model points (mm) into the
OpenCV camera (x right, y down, z forward); cam_K is row-major 3x3 with pixel centres at integer
coordinates; depth PNGs are uint16 with depth_mm = value * depth_scale.
"""
import json
import os

import numpy as np

PLY_TYPES = {"char": "i1", "uchar": "u1", "int8": "i1", "uint8": "u1", "short": "i2",
             "ushort": "u2", "int16": "i2", "uint16": "u2", "int": "i4", "uint": "u4",
             "int32": "i4", "uint32": "u4", "float": "f4", "float32": "f4", "double": "f8",
             "float64": "f8"}


def read_ply(path):
    """Reads a binary little-endian triangle PLY: (vertices N x 3 float64 mm, faces M x 3 int64,
    colours N x 3 float64 in [0, 1] or None)."""
    with open(path, "rb") as f:
        blob = f.read()
    end = blob.index(b"end_header\n") + len(b"end_header\n")
    header = blob[:end].decode("ascii").splitlines()
    if "format binary_little_endian 1.0" not in header:
        raise ValueError(f"{path}: only binary little-endian PLY files are supported")
    elements, current = [], None
    for line in header:
        tok = line.split()
        if tok[0] == "element":
            current = {"name": tok[1], "count": int(tok[2]), "props": []}
            elements.append(current)
        elif tok[0] == "property":
            current["props"].append(tok[1:])
    pos, verts, faces, colors = end, None, None, None
    for el in elements:
        if el["name"] == "vertex":
            dt = np.dtype([(p[1], "<" + PLY_TYPES[p[0]]) for p in el["props"]])
            v = np.frombuffer(blob, dt, el["count"], pos)
            pos += dt.itemsize * el["count"]
            verts = np.stack([v["x"], v["y"], v["z"]], 1).astype(np.float64)
            if "red" in dt.names:
                colors = np.stack([v["red"], v["green"], v["blue"]], 1) / 255.0
        elif el["name"] == "face":
            p = el["props"][0]  # list <count type> <index type> vertex_indices
            if p[0] != "list":
                raise ValueError(f"{path}: face element without a vertex list")
            dt = np.dtype([("n", "<" + PLY_TYPES[p[1]]), ("i", "<" + PLY_TYPES[p[2]], (3,))])
            fa = np.frombuffer(blob, dt, el["count"], pos)
            if (fa["n"] != 3).any():
                raise ValueError(f"{path}: only triangle faces are supported")
            pos += dt.itemsize * el["count"]
            faces = fa["i"].astype(np.int64)
        else:
            raise ValueError(f"{path}: unexpected PLY element {el['name']}")
    return verts, faces, colors


def calc_2d_bbox(xs, ys):
    """BOP's misc.calc_2d_bbox without clipping: [x, y, w, h] with w = max - min (not + 1)."""
    if len(xs) == 0:
        return [-1, -1, -1, -1]
    x0, y0 = int(np.min(xs)), int(np.min(ys))
    return [x0, y0, int(np.max(xs)) - x0, int(np.max(ys)) - y0]


def project(K, R, t, points_mm):
    """Pixel coordinates (N x 2) and depths (N, mm) of model points under cam_from_model (R, t)."""
    p = points_mm @ np.asarray(R).T + np.asarray(t).reshape(1, 3)
    uv = p @ np.asarray(K).T
    return uv[:, :2] / uv[:, 2:3], p[:, 2]


def gt_info_entry(mask, mask_visib, depth_valid, proj_uv):
    """scene_gt_info.json entry as bop_toolkit's calc_gt_info: bbox_obj from the full mask (from
    the projected model vertices when the object is cut by the image border), bbox_visib from
    mask_visib, px_count_valid = full-mask pixels with a valid depth."""
    h, w = mask.shape
    ys, xs = np.nonzero(mask)
    inside = (proj_uv[:, 0] >= 0) & (proj_uv[:, 0] <= w - 1) & (proj_uv[:, 1] >= 0) & \
        (proj_uv[:, 1] <= h - 1)
    if inside.all() or len(xs) == 0:
        bbox_obj = calc_2d_bbox(xs, ys)
    else:
        bbox_obj = calc_2d_bbox(np.floor(proj_uv[:, 0] + 0.5), np.floor(proj_uv[:, 1] + 0.5))
    vys, vxs = np.nonzero(mask_visib)
    n_all, n_visib = int(mask.sum()), int(mask_visib.sum())
    return {"bbox_obj": bbox_obj, "bbox_visib": calc_2d_bbox(vxs, vys), "px_count_all": n_all,
            "px_count_valid": int((mask & depth_valid).sum()), "px_count_visib": n_visib,
            "visib_fract": float(n_visib) / n_all if n_all > 0 else 0.0}


def write_json(path, obj):
    """Writes `obj` as BOP-style JSON (one key per line at the top level), atomically."""
    if isinstance(obj, dict):
        keys = sorted(obj, key=lambda k: int(k))
        body = "{\n" + ",\n".join(f'  "{k}": {json.dumps(obj[k], sort_keys=True)}'
                                  for k in keys) + "\n}\n"
    else:
        body = "[\n" + ",\n".join("  " + json.dumps(e, sort_keys=True) for e in obj) + "\n]\n"
    with open(path + ".tmp", "w") as f:
        f.write(body)
    os.replace(path + ".tmp", path)


def load_models(models_dir, obj_ids):
    """{obj_id: (vertices, faces, colours)} for the given ids from a BOP models folder."""
    out = {}
    for i in obj_ids:
        path = os.path.join(models_dir, f"obj_{i:06d}.ply")
        if not os.path.isfile(path):
            raise FileNotFoundError(f"no {path}; run tools/photoreal/make_objects.py --out "
                                    f"{models_dir} first")
        out[i] = read_ply(path)
    return out
