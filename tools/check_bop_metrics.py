#!/usr/bin/env python3
"""Independent check of the BOP 19 metrics of `ppc_eval score` (python3 + numpy only).

Implements, from the BOP 19 definitions (Hodan et al. 2020; bop_toolkit's pose_error, visibility,
pose_matching and score modules, not the C++ code):
  MSSD = min_S max_p |est p - gt S p|, MSPD = min_S max_p |pi(est p) - pi(gt S p)|, symmetries S as
  bop_toolkit samples them (discrete set x continuous samples at 2 pi i / ceil(pi / 0.01));
  VSD from the test depth PNG (decoded here), the depth renders ppc dumped (--vsd-dump: only the
  renderer is shared), distances from the camera centre, bop19 visibility masks with delta, step
  cost, normalised by the diameter;
  valid instances visib_fract >= 0.1; per (frame, object) the inst_count best-scored estimates,
  greedy matching per threshold in score order to the unmatched valid instance of lowest error
  strictly below the threshold; MSSD / diameter, MSPD * 640 / width; AR_X = mean recall over the
  thresholds (VSD: over (tau, threshold) pairs), AR = mean of the three, the mean over objects, and
  eval_bop19_pose.py's pooled figure (recall over the valid instances of all objects).

Usage: check_bop_metrics.py --dataset DIR --split NAME --results CSV [--targets FILE] [--obj 1,2]
          [--vsd-dump DIR] --compare PPC_JSON [--instances PPC_CSV]
--compare exits 1 listing the differences unless every AR agrees within 1e-6 (relative), every
MSSD / MSPD of the per-instance CSV within 1e-6 and every VSD within one pixel of its union.
"""
import argparse
import csv
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_score import read_ply_vertices, read_results  # noqa: E402  (file readers only)
from pngio import read_png  # noqa: E402

TH01 = [float(x) for x in np.arange(0.05, 0.51, 0.05)]  # eval_bop19_pose.py's thresholds and taus
MSPD_TH = [float(x) for x in np.arange(5, 51, 5)]


def axis_rotation(axis, angle):
    a = np.asarray(axis, float) / np.linalg.norm(axis)
    k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k


def bop_symmetries(info):
    disc = [(np.eye(3), np.zeros(3))]
    for m in info.get("symmetries_discrete", []):
        m = np.array(m, float).reshape(4, 4)
        disc.append((m[:3, :3], m[:3, 3]))
    cont = []
    for c in info.get("symmetries_continuous", []):
        n = int(math.ceil(math.pi / 0.01))
        off = np.array(c["offset"], float)
        for i in range(n):
            r = axis_rotation(c["axis"], i * 2.0 * math.pi / n)
            cont.append((r, off - r @ off))
    if not cont:
        return disc
    return [(rc @ rd, rc @ td + tc) for rd, td in disc for rc, tc in cont]


def mssd_mspd(pts, syms, k, re, te, rg, tg):
    pe = pts @ re.T + te
    uve = pe @ k.T
    uve = uve[:, :2] / uve[:, 2:]
    mssd = mspd = math.inf
    for rs, ts in syms:
        pg = pts @ (rg @ rs).T + (rg @ ts + tg)
        mssd = min(mssd, np.linalg.norm(pe - pg, axis=1).max())
        uvg = pg @ k.T
        mspd = min(mspd, np.linalg.norm(uve - uvg[:, :2] / uvg[:, 2:], axis=1).max())
    return mssd, mspd


def dist_image(depth, k):
    h, w = depth.shape
    xs, ys = np.meshgrid(np.arange(w), np.arange(h))
    x = (xs - k[0, 2]) * depth / k[0, 0]
    y = (ys - k[1, 2]) * depth / k[1, 1]
    return np.sqrt(x ** 2 + y ** 2 + depth.astype(np.float64) ** 2)


def vsd(test, d_est, d_gt, k, delta, taus, diameter):
    dt, de, dg = dist_image(test, k), dist_image(d_est, k), dist_image(d_gt, k)
    vis_gt = np.logical_and(np.logical_or(dg - dt <= delta, dt == 0), dg > 0)
    vis_est = np.logical_and(np.logical_or(de - dt <= delta, dt == 0), de > 0)
    vis_est = np.logical_or(vis_est, np.logical_and(vis_gt, de > 0))
    inter, union = np.logical_and(vis_gt, vis_est), np.logical_or(vis_gt, vis_est)
    n_union = int(union.sum())
    comp = n_union - int(inter.sum())
    d = np.abs(dg[inter] - de[inter]) / diameter
    if n_union == 0:
        return [1.0] * len(taus), 0
    return [(int((d >= tau).sum()) + comp) / float(n_union) for tau in taus], n_union


class Renders:
    """The depth renders ppc dumped, looked up by (scene, image, object, pose)."""

    def __init__(self, folder):
        self.folder, self.rows = folder, []
        with open(os.path.join(folder, "index.csv")) as f:
            for r in csv.DictReader(f):
                self.rows.append(((int(r["scene_id"]), int(r["im_id"]), int(r["obj_id"])),
                                  np.array(r["R"].split(), float).reshape(3, 3), np.array(r["t"].split(), float),
                                  os.path.join(folder, "render_%s.npy" % r["n"])))

    def get(self, key, rot, t):
        for k, r, tt, path in self.rows:
            if k == key and np.abs(r - rot).max() < 1e-12 and np.abs(tt - t).max() < 1e-9:
                return np.load(path).astype(np.float64)
        raise KeyError("no dumped render for %s" % (key,))


def load_split(root, split):
    scenes = {}
    base = os.path.join(root, split)
    for name in sorted(os.listdir(base)):
        if len(name) == 6 and name.isdigit():
            d = os.path.join(base, name)
            load = lambda f: json.load(open(os.path.join(d, f)))  # noqa: E731
            scenes[int(name)] = (d, load("scene_camera.json"), load("scene_gt.json"), load("scene_gt_info.json"))
    return scenes


def group_errors(args, ctx, key, ests, n_eval):
    """Per estimate (score order, the first n_eval) and instance: (mssd, mspd, vsd list or None)."""
    s, i, o = key
    d, cams, gts, infos = ctx["scenes"][s]
    k = np.array(cams[str(i)]["cam_K"], float).reshape(3, 3)
    inst = [(j, np.array(g["cam_R_m2c"], float).reshape(3, 3), np.array(g["cam_t_m2c"], float))
            for j, g in enumerate(gts[str(i)]) if g["obj_id"] == o]
    valid = [infos[str(i)][j]["visib_fract"] >= 0.1 for j, _, _ in inst]
    pts, syms, diameter = ctx["objects"][o]
    test = None
    if ctx["renders"] is not None and any(valid):
        png = os.path.join(d, "depth", "%06d.png" % i)
        test = read_png(png).astype(np.float64) * float(cams[str(i)].get("depth_scale", 1.0))
    table = []
    for e in ests[:n_eval]:
        row = []
        for (j, rg, tg), ok in zip(inst, valid):
            mssd, mspd = mssd_mspd(pts, syms, k, e[4], e[5], rg, tg)
            v = None
            if test is not None and ok:
                v = vsd(test, ctx["renders"].get(key, e[4], e[5]), ctx["renders"].get(key, rg, tg), k, 15.0,
                        TH01, diameter)
            row.append((mssd, mspd, v))
        table.append(row)
    return inst, valid, table


def match(errors, valid, th):
    matched = [-1] * len(valid)
    for e, row in enumerate(errors):
        best, best_err = -1, th
        for g, err in enumerate(row):
            if valid[g] and matched[g] < 0 and err < best_err:
                best, best_err = g, err
        if best >= 0:
            matched[best] = e
    return matched


def score(args):
    root = args.dataset
    infos = {int(k): v for k, v in json.load(open(os.path.join(root, "models", "models_info.json"))).items()}
    width = args.im_width or json.load(open(os.path.join(root, "camera.json")))["width"]
    ctx = {"scenes": load_split(root, args.split), "renders": Renders(args.vsd_dump) if args.vsd_dump else None}
    wanted = set(int(x) for x in args.obj.split(",")) if args.obj else None
    groups = {}
    if args.targets:
        for t in json.load(open(args.targets)):
            groups[(t["scene_id"], t["im_id"], t["obj_id"])] = t["inst_count"]
    else:
        for s, (_, _, gts, _) in ctx["scenes"].items():
            for i, lst in gts.items():
                for o in set(g["obj_id"] for g in lst):
                    groups[(s, int(i), o)] = None
    groups = {k: v for k, v in groups.items() if wanted is None or k[2] in wanted}
    obj_ids = sorted(set(k[2] for k in groups))
    ctx["objects"] = {o: (read_ply_vertices(os.path.join(root, "models", "obj_%06d.ply" % o)),
                          bop_symmetries(infos[o]), float(infos[o]["diameter"])) for o in obj_ids}
    estimates = read_results(args.results)
    counts = {o: {"targets": 0, "mssd": [0] * 10, "mspd": [0] * 10, "vsd": [0] * 100} for o in obj_ids}
    per_instance = {}
    for key in sorted(groups):
        ests = sorted([e for e in estimates if (e[0], e[1], e[2]) == key], key=lambda e: -e[3])
        _, _, gts, infos_s = ctx["scenes"][key[0]]
        n_valid = sum(1 for j, g in enumerate(gts[str(key[1])])
                      if g["obj_id"] == key[2] and infos_s[str(key[1])][j]["visib_fract"] >= 0.1)
        n = groups[key] if groups[key] is not None else n_valid
        inst, valid, table = group_errors(args, ctx, key, ests, n)
        c = counts[key[2]]
        c["targets"] += sum(valid)
        diameter = ctx["objects"][key[2]][2]
        passes = {j: [0, 0, 0] for j, _, _ in inst}
        for t, th in enumerate(TH01):
            m = match([[x[0] / diameter for x in row] for row in table], valid, th)
            c["mssd"][t] += sum(1 for x in m if x >= 0)
            for g, x in enumerate(m):
                passes[inst[g][0]][0] += x >= 0
        for t, th in enumerate(MSPD_TH):
            m = match([[x[1] * 640.0 / width for x in row] for row in table], valid, th)
            c["mspd"][t] += sum(1 for x in m if x >= 0)
            for g, x in enumerate(m):
                passes[inst[g][0]][1] += x >= 0
        if ctx["renders"] is not None:
            for a in range(10):
                for t, th in enumerate(TH01):
                    m = match([[x[2][0][a] if x[2] else math.inf for x in row] for row in table], valid, th)
                    c["vsd"][a * 10 + t] += sum(1 for x in m if x >= 0)
                    for g, x in enumerate(m):
                        passes[inst[g][0]][2] += x >= 0
        for g, (j, _, _) in enumerate(inst):
            per_instance[key + (j,)] = ([row[g] for row in table], passes[j])
    return counts, per_instance, ctx["renders"] is not None, ctx


def ar(tp, targets):
    return None if targets == 0 else 100.0 * float(np.mean([x / float(targets) for x in tp]))


def summarise(counts, with_vsd):
    out = {}
    for o, c in counts.items():
        e = {"ar_mssd": ar(c["mssd"], c["targets"]), "ar_mspd": ar(c["mspd"], c["targets"]),
             "ar_vsd": ar(c["vsd"], c["targets"]) if with_vsd else None}
        e["ar"] = None if None in e.values() else (e["ar_mssd"] + e["ar_mspd"] + e["ar_vsd"]) / 3.0
        out[str(o)] = e
    mean = {}
    for key in ["ar_mssd", "ar_mspd", "ar_vsd", "ar"]:
        vals = [e[key] for e in out.values() if e[key] is not None]
        mean[key] = float(np.mean(vals)) if vals else None
    # eval_bop19_pose.py's figure: scores["recall"] pools the instances of all objects.
    total = {"targets": sum(c["targets"] for c in counts.values())}
    for m in ["mssd", "mspd", "vsd"]:
        total[m] = [sum(c[m][i] for c in counts.values()) for i in range(len(next(iter(counts.values()))[m]))]
    pooled = {"ar_mssd": ar(total["mssd"], total["targets"]), "ar_mspd": ar(total["mspd"], total["targets"]),
              "ar_vsd": ar(total["vsd"], total["targets"]) if with_vsd else None}
    pooled["ar"] = None if None in pooled.values() else (pooled["ar_mssd"] + pooled["ar_mspd"] + pooled["ar_vsd"]) / 3.0
    for key, value in pooled.items():
        mean["bop19_" + key] = value
    out["mean"] = mean
    return out


def close(a, b, rel=1e-6):
    if a is None or b is None:
        return a is None and b is None
    return abs(a - b) <= rel * max(1.0, abs(a), abs(b))


def results_by_line(path):
    """{line number: (R, t)} of a BOP results CSV (1-based lines, the header is line 1)."""
    out = {}
    for n, line in enumerate(open(path).read().splitlines(), start=1):
        if n > 1 and line.strip():
            f = line.split(",")
            out[n] = (np.array(f[4].split(), float).reshape(3, 3), np.array(f[5].split(), float))
    return out


def compare_instances(args, ctx, per_instance, diffs):
    """Each ppc CSV row's MSSD / MSPD / VSD recomputed for its est_line estimate, and the pass counts."""
    rows = results_by_line(args.results)
    checked = 0
    for r in csv.DictReader(open(args.instances)):
        key = (int(r["scene_id"]), int(r["im_id"]), int(r["obj_id"]), int(r["gt_id"]))
        passes = per_instance[key][1]
        got = [int(r["mssd_passed"] or 0), int(r["mspd_passed"] or 0), int(r["vsd_passed"] or 0)]
        if got != passes:
            diffs.append("%s passed counts: check %r, ppc %r" % (key, passes, got))
        if int(r["est_line"]) < 0:
            continue
        d, cams, gts, infos = ctx["scenes"][key[0]]
        k = np.array(cams[str(key[1])]["cam_K"], float).reshape(3, 3)
        g = gts[str(key[1])][key[3]]
        rg, tg = np.array(g["cam_R_m2c"], float).reshape(3, 3), np.array(g["cam_t_m2c"], float)
        re, te = rows[int(r["est_line"])]
        pts, syms, diameter = ctx["objects"][key[2]]
        mssd, mspd = mssd_mspd(pts, syms, k, re, te, rg, tg)
        if not close(mssd, float(r["mssd"])) or not close(mspd, float(r["mspd"])):
            diffs.append("%s mssd/mspd: check %r/%r, ppc %s/%s" % (key, mssd, mspd, r["mssd"], r["mspd"]))
        if ctx["renders"] is not None and infos[str(key[1])][key[3]]["visib_fract"] >= 0.1:
            test = read_png(os.path.join(d, "depth", "%06d.png" % key[1])).astype(np.float64) * float(
                cams[str(key[1])].get("depth_scale", 1.0))
            errs, n_union = vsd(test, ctx["renders"].get(key[:3], re, te), ctx["renders"].get(key[:3], rg, tg), k,
                                15.0, TH01, diameter)
            for a, tau in enumerate(TH01):
                v = float(r["vsd_%g" % round(tau, 2)])
                if abs(v - errs[a]) * max(n_union, 1) > 1.0 + 1e-9:
                    diffs.append("%s vsd tau %g: check %r, ppc %r" % (key, tau, errs[a], v))
        checked += 1
    return checked


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    for a in ["--dataset", "--split", "--results", "--compare"]:
        p.add_argument(a, required=True)
    for a in ["--targets", "--obj", "--vsd-dump", "--instances"]:
        p.add_argument(a)
    p.add_argument("--im-width", type=int, default=0)
    args = p.parse_args()
    counts, per_instance, with_vsd, ctx = score(args)
    out = summarise(counts, with_vsd)
    ppc = json.load(open(args.compare))
    diffs = []
    for key in sorted(set(out) | set(k for k in ppc if k.isdigit() or k == "mean")):
        fields = ["ar_mssd", "ar_mspd", "ar_vsd", "ar"]
        for field in fields + (["bop19_" + f for f in fields] if key == "mean" else []):
            a, b = out.get(key, {}).get(field), ppc.get(key, {}).get(field)
            if not close(a, b):
                diffs.append("%s %s: check %r, ppc_eval %r" % (key, field, a, b))
    checked = compare_instances(args, ctx, per_instance, diffs) if args.instances else 0
    if diffs:
        print("check_bop_metrics: %d difference(s)\n  %s" % (len(diffs), "\n  ".join(diffs)))
        return 1
    print("check_bop_metrics: ppc_eval agrees on %d object(s) (AR within 1e-6), %d instance row(s)" %
          (len(out) - 1, checked))
    return 0


if __name__ == "__main__":
    sys.exit(main())
