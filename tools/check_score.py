#!/usr/bin/env python3
"""Independent check of `ppc_eval score` (python3 + numpy; brute-force closest points).

Implements ARCHITECTURE.md "Metric definitions" from the text, not from the C++ code:
ADD / ADD-S (closest point, BOP `adi` direction) < 0.1 d, reproj < 5 px with the scene's cam_K,
5cm/5deg (rotation angle of R_e R_g^T <= 5 deg and |t_e - t_g| <= 50 mm), the -s variants as the
minimum over the symmetry set (identity, discrete symmetries, continuous ones sampled at 1 deg), the
ground truth replaced by (R_g R_s, R_g t_s + t_g). Recall per object over every GT instance of the
target frames; per (frame, object) and per metric the k = min(n, m) highest-scored estimates (ties:
file order) are greedily assigned, in score order, to the unassigned instance of lowest error.

Usage: check_score.py --dataset DIR --split NAME --results CSV [--targets FILE] [--objects 1,2]
                      [--symmetric 1,2] [--json OUT] [--compare PPC_JSON]
--compare exits 1 (listing the differences) unless every recall and instance count is equal.
"""
import argparse
import json
import math
import os
import sys

import numpy as np

METRICS = ["add_s_0.1d", "add_0.1d", "reproj_5px", "reproj_s_5px", "cm5_deg5", "cm5_deg5_s"]
PLY_TYPES = {"char": "i1", "uchar": "u1", "int8": "i1", "uint8": "u1", "short": "i2", "ushort": "u2",
             "int16": "i2", "uint16": "u2", "int": "i4", "uint": "u4", "int32": "i4", "uint32": "u4",
             "float": "f4", "float32": "f4", "double": "f8", "float64": "f8"}


def read_ply_vertices(path):
    """Vertices (N x 3, float64) of a PLY whose first element is `vertex` (BOP models)."""
    with open(path, "rb") as f:
        data = f.read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode("ascii").splitlines()
    fmt = next(l.split()[1] for l in header if l.startswith("format"))
    elements = []
    for line in header:
        w = line.split()
        if w[0] == "element":
            elements.append((w[1], int(w[2]), []))
        elif w[0] == "property" and w[1] != "list":
            elements[-1][2].append((w[2], PLY_TYPES[w[1]]))
    name, count, props = elements[0]
    assert name == "vertex", path
    if fmt == "ascii":
        rows = data[end:].decode("ascii").split("\n")[:count]
        table = np.array([[float(x) for x in r.split()[:len(props)]] for r in rows])
        cols = [p[0] for p in props]
        return np.stack([table[:, cols.index(a)] for a in "xyz"], axis=1).astype(np.float32).astype(np.float64)
    assert fmt == "binary_little_endian", fmt
    dtype = np.dtype([(n, "<" + t) for n, t in props])
    v = np.frombuffer(data, dtype=dtype, count=count, offset=end)
    return np.stack([v["x"], v["y"], v["z"]], axis=1).astype(np.float64)


def axis_angle(axis, angle):
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k


def symmetry_set(info, step_deg=1.0):
    syms = [(np.eye(3), np.zeros(3))]
    for m in info.get("symmetries_discrete", []):
        m = np.array(m, float).reshape(4, 4)
        syms.append((m[:3, :3], m[:3, 3]))
    count = int(math.ceil(360.0 / step_deg - 1e-9))
    for c in info.get("symmetries_continuous", []):
        offset = np.array(c["offset"], float)
        nxt = []
        for k in range(count):
            r = axis_angle(c["axis"], math.radians(360.0 * k / count))
            t = offset - r @ offset
            nxt += [(r @ rs, r @ ts + t) for rs, ts in syms]
        syms = nxt
    return syms


def read_results(path):
    out = []
    with open(path) as f:
        lines = f.read().splitlines()
    assert lines[0] == "scene_id,im_id,obj_id,score,R,t,time", path
    for line in lines[1:]:
        if not line.strip():
            continue
        s, i, o, score, r, t, _ = line.split(",")
        out.append((int(s), int(i), int(o), float(score), np.array(r.split(), float).reshape(3, 3),
                    np.array(t.split(), float)))
    return out


def project(k, pts):
    z = np.maximum(pts[:, 2], 1e-6)
    return np.stack([k[0, 0] * pts[:, 0] / z + k[0, 2], k[1, 1] * pts[:, 1] / z + k[1, 2]], axis=1)


def pair_errors(pts, diameter, symmetric, syms, k, re, te, rg, tg):
    pe, pg = pts @ re.T + te, pts @ rg.T + tg
    add = np.linalg.norm(pe - pg, axis=1).mean()
    if symmetric:
        d2 = ((pg[:, None, :] - pe[None, :, :]) ** 2).sum(axis=2)
        adds = np.sqrt(d2.min(axis=1)).mean()
    else:
        adds = add
    uv_e = project(k, pe)
    reproj = np.linalg.norm(uv_e - project(k, pg), axis=1).mean()
    reproj_s, deg_s, pass_s = math.inf, math.inf, False
    deg_plain, pass_plain = None, None
    for rs, ts in syms:
        rgs, tgs = rg @ rs, rg @ ts + tg
        if len(syms) > 1:
            reproj_s = min(reproj_s, np.linalg.norm(uv_e - project(k, pts @ rgs.T + tgs), axis=1).mean())
        ang = math.degrees(math.acos(min(1.0, max(-1.0, (np.trace(re @ rgs.T) - 1) / 2))))
        dist = np.linalg.norm(te - tgs)
        score = max(ang / 5.0, dist / 50.0)
        ok = ang <= 5.0 and dist <= 50.0
        if deg_plain is None:
            deg_plain, pass_plain = score, ok
        deg_s, pass_s = min(deg_s, score), pass_s or ok
    if len(syms) == 1:
        reproj_s = reproj
    err = [adds, add, reproj, reproj_s, deg_plain, deg_s]
    limit = 0.1 * diameter
    ok = [adds < limit, add < limit, reproj < 5.0, reproj_s < 5.0, pass_plain, pass_s]
    return err, ok


def score(args):
    root = args.dataset
    models_dir = os.path.join(root, "models")
    infos = {int(k): v for k, v in json.load(open(os.path.join(models_dir, "models_info.json"))).items()}
    split = os.path.join(root, args.split)
    scenes = {}
    for name in sorted(os.listdir(split)):
        if len(name) == 6 and name.isdigit():
            d = os.path.join(split, name)
            scenes[int(name)] = (json.load(open(os.path.join(d, "scene_camera.json"))),
                                 json.load(open(os.path.join(d, "scene_gt.json"))))
    wanted = set(int(x) for x in args.objects.split(",")) if args.objects else None
    groups = {}  # (scene, im, obj) -> (K, [(R, t)])

    def add_group(s, i, o):
        cams, gts = scenes[s]
        inst = [(np.array(g["cam_R_m2c"], float).reshape(3, 3), np.array(g["cam_t_m2c"], float))
                for g in gts[str(i)] if g["obj_id"] == o]
        if inst:
            groups[(s, i, o)] = (np.array(cams[str(i)]["cam_K"], float).reshape(3, 3), inst)

    if args.targets:
        for t in json.load(open(args.targets)):
            if wanted is None or t["obj_id"] in wanted:
                add_group(t["scene_id"], t["im_id"], t["obj_id"])
    else:
        for s, (cams, gts) in scenes.items():
            for i, lst in gts.items():
                for o in sorted(set(g["obj_id"] for g in lst)):
                    if wanted is None or o in wanted:
                        add_group(s, int(i), o)
    obj_ids = sorted(set(key[2] for key in groups))
    sym_override = None if args.symmetric is None else set(int(x) for x in args.symmetric.split(",") if x)
    objects = {}
    for o in obj_ids:
        symmetric = (o in sym_override) if sym_override is not None else bool(
            infos[o].get("symmetries_discrete") or infos[o].get("symmetries_continuous"))
        objects[o] = (read_ply_vertices(os.path.join(models_dir, "obj_%06d.ply" % o)), infos[o]["diameter"],
                      symmetric, symmetry_set(infos[o]))
    estimates = read_results(args.results)
    passed = {o: [0] * 6 for o in obj_ids}
    instances = {o: 0 for o in obj_ids}
    for key, (k, inst) in sorted(groups.items()):
        o = key[2]
        instances[o] += len(inst)
        ests = [e for e in estimates if (e[0], e[1], e[2]) == key]
        ests = sorted(ests, key=lambda e: -e[3])[:len(inst)]  # sorted() is stable: file order on ties
        table = [[pair_errors(*objects[o], k, e[4], e[5], rg, tg) for rg, tg in inst] for e in ests]
        for m in range(6):
            taken = [False] * len(inst)
            for row in table:
                best = min((j for j in range(len(inst)) if not taken[j]), key=lambda j: (row[j][0][m], j))
                taken[best] = True
                passed[o][m] += int(row[best][1][m])
    out = {}
    for o in obj_ids:
        out[str(o)] = {"instances": instances[o], "symmetric": objects[o][2]}
        for m, name in enumerate(METRICS):
            out[str(o)][name] = 100.0 * passed[o][m] / instances[o]
    mean = {"instances": sum(instances.values())}
    for name in METRICS:
        total = 0.0
        for o in obj_ids:
            total += out[str(o)][name]
        mean[name] = total / len(obj_ids)
    out["mean"] = mean
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--dataset", required=True)
    p.add_argument("--split", required=True)
    p.add_argument("--results", required=True)
    p.add_argument("--targets")
    p.add_argument("--objects")
    p.add_argument("--symmetric")
    p.add_argument("--json")
    p.add_argument("--compare")
    args = p.parse_args()
    out = score(args)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(out, f, indent=2)
    if args.compare:
        ppc = json.load(open(args.compare))
        diffs = []
        for key in sorted(set(out) | set(ppc)):
            for field in METRICS + ["instances", "symmetric"]:
                a, b = out.get(key, {}).get(field), ppc.get(key, {}).get(field)
                if a != b:
                    diffs.append("%s %s: check_score %r, ppc_eval %r" % (key, field, a, b))
        if diffs:
            print("check_score: %d difference(s)\n  %s" % (len(diffs), "\n  ".join(diffs)))
            return 1
        print("check_score: ppc_eval agrees on %d object(s), %d recall(s)" % (len(out) - 1, 6 * len(out)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
