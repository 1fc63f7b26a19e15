#!/usr/bin/env python3
"""Checks a ppc-written BOP split and ppc_eval's BOP 19 scores against the real bop_toolkit code.

  verify_with_bop_toolkit.py --bop-toolkit PATH --dataset DS --split test --results CSV [--results CSV2]
                             --ppc-eval BIN [--renderer vispy|none] [--work DIR]

Needs a bop_toolkit checkout (github.com/thodan/bop_toolkit; not vendored, not part of ctest) and what
its modules import (numpy, scipy, pypng, imageio, opencv; for the renderer vispy + PyOpenGL + a Mesa
EGL: on Debian python3-vispy python3-opengl libegl-mesa0, run headless with EGL_PLATFORM=surfaceless,
which this script sets). bop_toolkit's code does everything but render with --renderer none.

1. gt_info: scene_gt_info.json vs bop_toolkit's calc_gt_info.py rules, computed with bop_toolkit's
   functions (inout.load_depth x depth_scale, misc.depth_im_to_dist_im_fast,
   visibility.estimate_visib_mask_gt(delta 15, "bop19"), misc.calc_2d_bbox, the model rendered alone
   by bop_toolkit's renderer on the 3x canvas); also calc_2d_bbox of mask/ and mask_visib/, and the
   files read by inout.load_scene_camera / load_scene_gt / load_json (camera.json, targets).
2. errors: for every instance row of `ppc_eval score --instances` (the estimate it names), bop_toolkit's
   pose_error.mssd / mspd / vsd / add / adi (symmetries misc.get_symmetry_transformations(.., 0.01),
   points inout.load_ply vertices); VSD also with ppc's own depth renders (--vsd-dump) served through a
   renderer adapter, to separate rasterisation from the metric.
3. AR: eval_calc_errors.py's error lists (top inst_count estimates per target, errors to every GT of
   the object) for every estimate, then pose_matching.match_poses_scene and
   score.calc_localization_scores at BOP 19's thresholds, averaged as eval_bop19_pose.py does; vs ppc's
   JSON, (a) without --targets (ppc: every GT instance; here targets synthesised the same way,
   visib_gt_min 0.1) and (b) with the split's test_targets_bop19.json (ppc --targets; bop_toolkit with
   visib_gt_min 0.1, and with eval_bop19_pose.py's default visib_gt_min -1).
Exit status 1 if a check fails its tolerance.
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

TAUS = list(np.arange(0.05, 0.51, 0.05))
THS = {"vsd": list(np.arange(0.05, 0.51, 0.05)), "mssd": list(np.arange(0.05, 0.51, 0.05)),
       "mspd": list(np.arange(5, 51, 5))}


def import_toolkit(path):
    sys.path.insert(0, os.path.abspath(path))
    try:
        try:
            import imageio.v2  # noqa: F401
        except ImportError:  # Debian 12's imageio 2.4 has no v2 module: same imread/imwrite
            import imageio
            sys.modules["imageio.v2"] = imageio
        os.environ.setdefault("EGL_PLATFORM", "surfaceless")
        from bop_toolkit_lib import inout, misc, pose_error, pose_matching, score, visibility
    except ImportError as e:
        sys.exit(f"verify_with_bop_toolkit: {e}; bop_toolkit's Python modules (imageio, scipy, pypng, ...) "
                 "are installed by `bash tools/install_deps.sh --with-bop-toolkit` (this optional check is not "
                 "part of the test suite)")
    g = globals()
    g.update(inout=inout, misc=misc, pose_error=pose_error, pose_matching=pose_matching, score=score,
             visibility=visibility)


class DumpRenderer:
    """bop_toolkit's renderer interface serving the depth images ppc_eval rendered (--vsd-dump)."""

    def __init__(self, folder):
        self.rows = []
        with open(os.path.join(folder, "index.csv")) as f:
            for r in csv.DictReader(f):
                self.rows.append((int(r["obj_id"]), np.array(r["R"].split(), float).reshape(3, 3),
                                  np.array(r["t"].split(), float), os.path.join(folder, "render_%s.npy" % r["n"])))

    def render_object(self, obj_id, R, t, fx, fy, cx, cy):
        t = np.asarray(t, float).ravel()
        for o, r, tt, path in self.rows:
            if o == obj_id and np.abs(r - R).max() < 1e-9 and np.abs(tt - t).max() < 1e-6:
                return {"depth": np.load(path).astype(np.float32)}
        raise KeyError("no ppc render for obj %d at t=%s" % (obj_id, t))


class OffsetRenderer:
    """Passes cx + off, cy + off to a bop_toolkit renderer (--ren-offset: pixel-centre conventions)."""

    def __init__(self, ren, off):
        self.ren, self.off = ren, off

    def add_object(self, obj_id, path):
        self.ren.add_object(obj_id, path)

    def render_object(self, obj_id, R, t, fx, fy, cx, cy):
        return self.ren.render_object(obj_id, R, t, fx, fy, cx + self.off, cy + self.off)


def make_renderer(args, w, h):
    from bop_toolkit_lib.rendering import renderer
    ren = renderer.create_renderer(w, h, args.renderer, mode="depth")
    return OffsetRenderer(ren, args.ren_offset) if args.ren_offset else ren


def scenes_of(ds, split):
    base = os.path.join(ds, split)
    return [(int(n), os.path.join(base, n)) for n in sorted(os.listdir(base)) if len(n) == 6 and n.isdigit()]


def load_split(ds, split):
    out = {}
    for sid, d in scenes_of(ds, split):
        out[sid] = dict(dir=d, cam=inout.load_scene_camera(os.path.join(d, "scene_camera.json")),
                        gt=inout.load_scene_gt(os.path.join(d, "scene_gt.json")),
                        info=inout.load_json(os.path.join(d, "scene_gt_info.json"), keys_to_int=True))
    return out


def check_gt_info(args, split, models_path, ok):
    print("== 1. scene_gt_info.json vs bop_toolkit calc_gt_info rules (delta %g)" % args.delta)
    cam_json = inout.load_json(os.path.join(args.dataset, "camera.json"))
    targets = inout.load_json(os.path.join(args.dataset, args.targets))
    bad_cam = 0
    for sid, s in split.items():
        for im_id, c in s["cam"].items():
            K = c["cam_K"]
            bad_cam += int(abs(K[0, 0] - cam_json["fx"]) > 1e-9 or abs(K[1, 1] - cam_json["fy"]) > 1e-9 or
                           abs(K[0, 2] - cam_json["cx"]) > 1e-9 or abs(K[1, 2] - cam_json["cy"]) > 1e-9 or
                           abs(c["depth_scale"] - cam_json["depth_scale"]) > 1e-12)
    n_im = sum(len(s["gt"]) for s in split.values())
    tgt_bad = sum(1 for t in targets if t["scene_id"] not in split or t["im_id"] not in split[t["scene_id"]]["gt"]
                  or not any(g["obj_id"] == t["obj_id"] for g in split[t["scene_id"]]["gt"][t["im_id"]]))
    print("loaded by bop_toolkit: %d scenes, %d images; camera.json %s; %d targets (%d naming no GT); "
          "scene_camera vs camera.json mismatches: %d" % (len(split), n_im, sorted(cam_json), len(targets), tgt_bad, bad_cam))
    ok &= bad_cam == 0 and tgt_bad == 0
    # scripts/enumerate_test_targets.py (min_visib_fract 0.1) restricted to the file's (frame, object)s
    miss, low = [], []
    for t in targets:
        s = split.get(t["scene_id"])
        if s is None or t["im_id"] not in s["gt"]:
            continue
        n = sum(1 for j, g in enumerate(s["gt"][t["im_id"]])
                if g["obj_id"] == t["obj_id"] and s["info"][t["im_id"]][j]["visib_fract"] >= 0.1)
        if n == 0:
            miss.append((t["scene_id"], t["im_id"], t["obj_id"]))
        elif n != t["inst_count"]:
            low.append((t["scene_id"], t["im_id"], t["obj_id"], t["inst_count"], n))
    print("targets vs enumerate_test_targets.py's rule (instances with visib_fract >= 0.1): %d targets it would not "
          "list %s, %d with another inst_count %s" % (len(miss), miss, len(low), low))
    ok &= not miss and not low
    if args.renderer == "none":
        print("(--renderer none: visibility not recomputed)")
    else:
        W, H = cam_json["width"], cam_json["height"]
        ren = make_renderer(args, 3 * W, 3 * H)
        for obj_id in sorted({g["obj_id"] for s in split.values() for v in s["gt"].values() for g in v}):
            ren.add_object(obj_id, os.path.join(models_path, "obj_%06d.ply" % obj_id))
    diff = {k: 0.0 for k in ["bbox_obj", "bbox_visib", "px_count_all", "px_count_valid", "px_count_visib", "visib_fract"]}
    mask = dict(n=0, bbox_obj=0.0, bbox_visib=0.0, visib_px=0, sil_px=0, border=0)
    worst, n = [], 0
    for sid, s in split.items():
        for im_id, gts in s["gt"].items():
            c = s["cam"][im_id]
            K = c["cam_K"]
            depth = inout.load_depth(os.path.join(s["dir"], "depth", "%06d.png" % im_id)) * c["depth_scale"]
            H, W = depth.shape
            for gt_id, gt in enumerate(gts):
                n += 1
                f = s["info"][im_id][gt_id]
                m = inout.load_im(os.path.join(s["dir"], "mask", "%06d_%06d.png" % (im_id, gt_id))) > 0
                mv = inout.load_im(os.path.join(s["dir"], "mask_visib", "%06d_%06d.png" % (im_id, gt_id))) > 0
                border = m[0].any() or m[-1].any() or m[:, 0].any() or m[:, -1].any()
                mask["border"] += int(border)
                if m.any() and not border:
                    ys, xs = m.nonzero()
                    mask["bbox_obj"] = max(mask["bbox_obj"], np.abs(np.subtract(misc.calc_2d_bbox(xs, ys), f["bbox_obj"])).max())
                if mv.any():
                    ys, xs = mv.nonzero()
                    mask["bbox_visib"] = max(mask["bbox_visib"], np.abs(np.subtract(misc.calc_2d_bbox(xs, ys), f["bbox_visib"])).max())
                mask["n"] += 1
                if args.renderer == "none":
                    continue
                # calc_gt_info.py, statement by statement.
                fx, fy, cx, cy = K[0, 0], K[1, 1], K[0, 2], K[1, 2]
                large = ren.render_object(gt["obj_id"], gt["cam_R_m2c"], gt["cam_t_m2c"], fx, fy, cx + W, cy + H)["depth"]
                depth_gt = large[H:2 * H, W:2 * W]
                dist_gt = misc.depth_im_to_dist_im_fast(depth_gt, K)
                dist_im = misc.depth_im_to_dist_im_fast(depth, K)
                visib_gt = visibility.estimate_visib_mask_gt(dist_im, dist_gt, args.delta, visib_mode="bop19")
                mask_large = large > 0
                px_all = int(np.sum(mask_large))
                px_valid = int(np.sum(dist_im[dist_gt > 0] > 0))
                px_visib = int(visib_gt.sum())
                vf = px_visib / float(px_all) if px_all > 0 else 0.0
                bb, bbv = [-1] * 4, [-1] * 4
                if px_visib > 0:
                    ys, xs = mask_large.nonzero()
                    bb = misc.calc_2d_bbox(xs - W, ys - H, (W, H))
                    ys, xs = visib_gt.nonzero()
                    bbv = misc.calc_2d_bbox(xs, ys, (W, H))
                mine = dict(bbox_obj=bb, bbox_visib=bbv, px_count_all=px_all, px_count_valid=px_valid,
                            px_count_visib=px_visib, visib_fract=vf)
                for k in diff:
                    diff[k] = max(diff[k], float(np.abs(np.subtract(mine[k], f[k])).max()))
                mask["visib_px"] += int((visib_gt != mv).sum())
                mask["sil_px"] += int(((depth_gt > 0) != m).sum())
                worst.append((abs(vf - f["visib_fract"]), sid, im_id, gt_id, f["visib_fract"], vf,
                              f["px_count_all"], px_all, f["px_count_visib"], px_visib, f["bbox_obj"], bb))
    print("%d instances (%d touch the border); calc_2d_bbox of mask/ vs bbox_obj (not at the border): max |diff| %g;"
          " of mask_visib/ vs bbox_visib: %g" % (n, mask["border"], mask["bbox_obj"], mask["bbox_visib"]))
    ok &= mask["bbox_obj"] == 0 and mask["bbox_visib"] == 0
    if args.renderer != "none":
        print("recomputed with bop_toolkit (%s renderer, cx/cy offset %g), max |bop_toolkit - ppc|: %s" %
              (args.renderer, args.ren_offset, ", ".join("%s %g" % kv for kv in diff.items())))
        print("pixels differing in all instances: silhouette (vispy depth>0 vs mask/) %d, visible mask vs mask_visib/ %d"
              % (mask["sil_px"], mask["visib_px"]))
        worst.sort(reverse=True)
        for w in worst[:3]:
            print("  worst visib_fract: scene %d im %d gt %d: ppc %.4f bop_toolkit %.4f (px_all %d/%d, px_visib %d/%d, bbox_obj %s/%s)" % w[1:])
        ok &= diff["visib_fract"] <= args.fract_tol
    return ok


def top_estimates(results, targets, split):
    """eval_calc_errors.py with n_top -1: per target the inst_count best-scored estimates of the object."""
    by = {}
    for i, r in enumerate(results):
        by.setdefault((r["scene_id"], r["im_id"], r["obj_id"]), []).append((i, r))
    chosen = []
    for t in targets:
        key = (t["scene_id"], t["im_id"], t["obj_id"])
        ests = sorted(by.get(key, []), key=lambda x: x[1]["score"], reverse=True)[:t["inst_count"]]
        chosen += ests
    return chosen


def compute_errors(results, chosen, split, models, models_info, syms, ren, W):
    """{type: {scene: [err dicts as eval_calc_errors writes them]}}, and {(est index, gt key): errors}."""
    out = {k: {} for k in ["vsd", "mssd", "mspd"]}
    pair = {}
    for est_id, r in chosen:
        s = split[r["scene_id"]]
        c = s["cam"][r["im_id"]]
        K = c["cam_K"]
        obj = r["obj_id"]
        pts, diam = models[obj]["pts"], float(models_info[obj]["diameter"])
        depth = None
        errs = {k: {} for k in out}
        vf = {}
        for gt_id, gt in enumerate(s["gt"][r["im_id"]]):
            if gt["obj_id"] != obj:
                continue
            Rg, tg, Re, te = gt["cam_R_m2c"], gt["cam_t_m2c"], r["R"], r["t"]
            vf[gt_id] = s["info"][r["im_id"]][gt_id]["visib_fract"]
            e = {}
            e["mssd"] = pose_error.mssd(Re, te, Rg, tg, pts, syms[obj]) if np.linalg.norm(te - tg) < diam else float("inf")
            e["mspd"] = pose_error.mspd(Re, te, Rg, tg, K, pts, syms[obj])
            e["add"] = pose_error.add(Re, te, Rg, tg, pts)
            e["adi"] = pose_error.adi(Re, te, Rg, tg, pts)
            if ren is not None:
                if depth is None:
                    depth = inout.load_depth(os.path.join(s["dir"], "depth", "%06d.png" % r["im_id"])) * c["depth_scale"]
                if misc.overlapping_sphere_projections(0.5 * diam, te.squeeze(), tg.squeeze()):
                    e["vsd"] = pose_error.vsd(Re, te, Rg, tg, depth, K, 15, TAUS, True, diam, ren, obj, "step")
                else:
                    e["vsd"] = [1.0] * len(TAUS)
            for k in out:
                if k in e:
                    v = e[k] if k == "vsd" else [e[k]]
                    if k == "mssd":
                        v = [x / diam for x in v]
                    if k == "mspd":
                        v = [x * 640.0 / W for x in v]
                    errs[k][gt_id] = v
            pair[(est_id, r["scene_id"], r["im_id"], gt_id)] = e
        for k in out:
            if errs[k]:
                out[k].setdefault(r["scene_id"], []).append(dict(im_id=r["im_id"], obj_id=obj, est_id=est_id,
                                                                 score=r["score"], errors=errs[k], gt_visib_fracts=vf))
    return out, pair


def recalls(errs, split, targets, obj_ids, visib_gt_min):
    """eval_calc_scores.py (localization, n_top -1) for each threshold, averaged as eval_bop19_pose.py."""
    torg = {}
    for t in targets:
        torg.setdefault(t["scene_id"], {}).setdefault(t["im_id"], {})[t["obj_id"]] = t
    res = {}
    for k in ["vsd", "mssd", "mspd"]:
        if not errs[k]:
            continue
        recs, objrecs = [], {o: [] for o in obj_ids}
        sets = [(ti, th) for ti in range(len(TAUS)) for th in THS[k]] if k == "vsd" else [(0, th) for th in THS[k]]
        for ti, th in sets:
            matches = []
            for sid, st in torg.items():
                s = split[sid]
                gt_curr = {i: s["gt"][i] for i in st}
                valid = {}
                for im_id, im_t in st.items():
                    im_gt, info = s["gt"][im_id], s["info"][im_id]
                    if visib_gt_min >= 0:
                        valid[im_id] = [g["obj_id"] in im_t and info[j]["visib_fract"] >= visib_gt_min for j, g in enumerate(im_gt)]
                    else:
                        valid[im_id] = [False] * len(im_gt)
                        to_add = {o: t["inst_count"] for o, t in im_t.items()}
                        for j in sorted(range(len(im_gt)), key=lambda j: info[j]["visib_fract"], reverse=True):
                            o = im_gt[j]["obj_id"]
                            if to_add.get(o, 0) > 0:
                                valid[im_id][j] = True
                                to_add[o] -= 1
                e = [dict(x, errors={g: [v[ti]] for g, v in x["errors"].items()}) for x in errs[k].get(sid, [])]
                matches += pose_matching.match_poses_scene(sid, gt_curr, {i: s["info"][i] for i in st}, valid, e, [th], -1)
            sc = score.calc_localization_scores(sorted(split), obj_ids, matches, -1, do_print=False)
            recs.append(sc["recall"])
            for o in obj_ids:
                objrecs[o].append(sc["obj_recalls"][o])
        res[k] = (float(np.mean(recs)), {o: float(np.mean(v)) for o, v in objrecs.items()})
    return res


def run_ppc(args, csv_path, work, tag, targets):
    """targets: None (ppc's default), or the path of a targets file."""
    inst, js, dump = [os.path.join(work, "%s.%s" % (tag, x)) for x in ["instances.csv", "json", "dump"]]
    cmd = [args.ppc_eval, "score", "--dataset", args.dataset, "--split", args.split, "--results", csv_path,
           "--instances", inst, "--json", js, "--vsd-dump", dump]
    if targets:
        cmd += ["--targets", targets]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    d = json.load(open(js))
    if "mean" not in d:  # keyed by results column
        d = next(iter(d.values()))
    return list(csv.DictReader(open(inst))), d, dump


def rel(a, b):
    if np.isinf(a) and np.isinf(b):
        return 0.0
    return abs(a - b) / max(abs(b), 1e-9)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bop-toolkit", required=True)
    ap.add_argument("--dataset", required=True)
    ap.add_argument("--split", default="test")
    ap.add_argument("--results", action="append", default=[])
    ap.add_argument("--ppc-eval", default="ppc_eval")
    ap.add_argument("--targets", default="test_targets_bop19.json")
    ap.add_argument("--renderer", default="vispy", help="bop_toolkit renderer type, or none (no VSD, no visibility)")
    ap.add_argument("--ren-offset", type=float, default=0.0,
                    help="add this to cx, cy given to bop_toolkit's renderer (0.5: ppc's pixel-centre convention)")
    ap.add_argument("--delta", type=float, default=15)
    ap.add_argument("--fract-tol", type=float, default=0.01)
    ap.add_argument("--err-rtol", type=float, default=1e-6, help="MSSD, MSPD, ADD, ADI")
    ap.add_argument("--vsd-tol", type=float, default=0.01, help="VSD (absolute, fraction of pixels)")
    ap.add_argument("--ar-tol", type=float, default=0.5, help="AR, percent points")
    ap.add_argument("--work", default=None)
    args = ap.parse_args()
    import_toolkit(args.bop_toolkit)
    work = args.work or tempfile.mkdtemp(prefix="ppc_boptk_")
    os.makedirs(work, exist_ok=True)
    models_path = os.path.join(args.dataset, "models")
    split = load_split(args.dataset, args.split)
    ok = check_gt_info(args, split, models_path, True)
    if not args.results:
        return 0 if ok else 1
    models_info = inout.load_json(os.path.join(models_path, "models_info.json"), keys_to_int=True)
    obj_ids = sorted(models_info)
    models = {o: inout.load_ply(os.path.join(models_path, "obj_%06d.ply" % o)) for o in obj_ids}
    syms = {o: misc.get_symmetry_transformations(models_info[o], max_sym_disc_step=0.01) for o in obj_ids}
    W = inout.load_json(os.path.join(args.dataset, "camera.json"))["width"]
    ren = None
    if args.renderer != "none":
        H = inout.load_json(os.path.join(args.dataset, "camera.json"))["height"]
        ren = make_renderer(args, W, H)
        for o in obj_ids:
            ren.add_object(o, os.path.join(models_path, "obj_%06d.ply" % o))
    file_targets = inout.load_json(os.path.join(args.dataset, args.targets))
    for ri, csv_path in enumerate(args.results):
        print("== results %s" % csv_path)
        results = inout.load_bop_results(csv_path, version="bop19")
        rows, js, dump = run_ppc(args, csv_path, work, "r%d_all" % ri, None)
        # ppc's default targets: every (frame, object) with its valid instances (visib_fract >= 0.1).
        cnt = {}
        for sid, s in split.items():
            for im_id, gts in s["gt"].items():
                for j, g in enumerate(gts):
                    if s["info"][im_id][j]["visib_fract"] >= 0.1:
                        cnt[(sid, im_id, g["obj_id"])] = cnt.get((sid, im_id, g["obj_id"]), 0) + 1
        all_targets = [dict(scene_id=k[0], im_id=k[1], obj_id=k[2], inst_count=v) for k, v in sorted(cnt.items())]
        every = list(enumerate(results))
        errs_all, pair = compute_errors(results, top_estimates(results, all_targets, split), split, models, models_info,
                                        syms, ren, W)
        _, pair_every = compute_errors(results, every, split, models, models_info, syms, None, W)
        # 2. per-instance errors
        mx = {k: 0.0 for k in ["mssd", "mspd", "add", "adi", "vsd", "vsd_ppc_renders"]}
        npairs, nvsd = 0, 0
        dren = DumpRenderer(dump) if os.path.exists(os.path.join(dump, "index.csv")) else None
        worst_vsd = (0.0, None)
        for r in rows:
            if int(r["est_line"]) < 0 or r["mssd"] == "":
                continue
            est = int(r["est_line"]) - 2
            key = (est, int(r["scene_id"]), int(r["im_id"]), int(r["gt_id"]))
            e = pair.get(key) or pair_every[key]
            npairs += 1
            for k in ["mssd", "mspd", "add", "adi"]:
                mx[k] = max(mx[k], rel(e[k], float(r[k])))
            if r.get("vsd_0.05", "") != "" and ren is not None:
                nvsd += 1
                if "vsd" not in e:  # an estimate outside the top inst_count: compute it here
                    s = split[key[1]]
                    c = s["cam"][key[2]]
                    gt = s["gt"][key[2]][key[3]]
                    depth = inout.load_depth(os.path.join(s["dir"], "depth", "%06d.png" % key[2])) * c["depth_scale"]
                    e["vsd"] = pose_error.vsd(results[est]["R"], results[est]["t"], gt["cam_R_m2c"], gt["cam_t_m2c"], depth,
                                              c["cam_K"], 15, TAUS, True, float(models_info[gt["obj_id"]]["diameter"]), ren,
                                              gt["obj_id"], "step")
                ppc_v = [float(r["vsd_%g" % t]) for t in TAUS]
                d = float(np.abs(np.subtract(e["vsd"], ppc_v)).max())
                if d > worst_vsd[0]:
                    worst_vsd = (d, key)
                mx["vsd"] = max(mx["vsd"], d)
                if dren is not None:
                    s = split[key[1]]
                    c = s["cam"][key[2]]
                    gt = s["gt"][key[2]][key[3]]
                    depth = inout.load_depth(os.path.join(s["dir"], "depth", "%06d.png" % key[2])) * c["depth_scale"]
                    v2 = pose_error.vsd(results[est]["R"], results[est]["t"], gt["cam_R_m2c"], gt["cam_t_m2c"], depth,
                                        c["cam_K"], 15, TAUS, True, float(models_info[gt["obj_id"]]["diameter"]), dren,
                                        gt["obj_id"], "step")
                    mx["vsd_ppc_renders"] = max(mx["vsd_ppc_renders"], float(np.abs(np.subtract(v2, ppc_v)).max()))
        print("2. %d (estimate, GT) pairs (%d with VSD): max relative |bop_toolkit - ppc| mssd %.2e, mspd %.2e, add %.2e, "
              "adi %.2e; VSD max abs diff (10 taus): %.4f with bop_toolkit's renderer (worst est/scene/im/gt %s), "
              "%.2e with ppc's renders through bop_toolkit's vsd()" % (npairs, nvsd, mx["mssd"], mx["mspd"], mx["add"],
                                                                       mx["adi"], mx["vsd"], worst_vsd[1], mx["vsd_ppc_renders"]))
        ok &= max(mx["mssd"], mx["mspd"], mx["add"], mx["adi"]) <= args.err_rtol and mx["vsd"] <= args.vsd_tol
        # 3. recalls
        print("3. AR x100, bop_toolkit vs ppc (pooled bop19_ar_*; per object ar_*):")
        cases = [("every GT instance (ppc default), visib_gt_min 0.1", all_targets, errs_all, js, 0.1)]
        rows_t, js_t, _ = run_ppc(args, csv_path, work, "r%d_tgt" % ri, os.path.join(args.dataset, args.targets))
        errs_t, _ = compute_errors(results, top_estimates(results, file_targets, split), split, models, models_info, syms, ren, W)
        cases.append(("%s, visib_gt_min 0.1 (ppc --targets)" % args.targets, file_targets, errs_t, js_t, 0.1))
        cases.append(("%s, visib_gt_min -1 (eval_bop19_pose default) vs ppc --targets" % args.targets, file_targets, errs_t, js_t, -1))
        # The targets file as enumerate_test_targets.py would write it (visib_fract >= 0.1) for the same frames.
        enum_targets = [t for t in file_targets if (t["scene_id"], t["im_id"], t["obj_id"]) in cnt]
        enum_targets = [dict(t, inst_count=cnt[(t["scene_id"], t["im_id"], t["obj_id"])]) for t in enum_targets]
        enum_path = os.path.join(work, "targets_enumerated.json")
        json.dump(enum_targets, open(enum_path, "w"))
        _, js_e, _ = run_ppc(args, csv_path, work, "r%d_enum" % ri, enum_path)
        errs_e, _ = compute_errors(results, top_estimates(results, enum_targets, split), split, models, models_info, syms, ren, W)
        cases.append(("targets by enumerate_test_targets.py's rule (%d), visib_gt_min -1 (eval_bop19_pose) vs ppc --targets"
                      % len(enum_targets), enum_targets, errs_e, js_e, -2))
        for name, tg, errs, pj, vmin in cases:
            rc = recalls(errs, split, tg, obj_ids, max(vmin, -1))
            if not rc:
                continue
            ar = {k: 100 * v[0] for k, v in rc.items()}
            if len(ar) == 3:
                ar["ar"] = float(np.mean(list(ar.values())))
            line, dmax = [], 0.0
            for k, pk in [("vsd", "bop19_ar_vsd"), ("mssd", "bop19_ar_mssd"), ("mspd", "bop19_ar_mspd"), ("ar", "bop19_ar")]:
                if k in ar and pj["mean"].get(pk) is not None:
                    line.append("%s %.2f/%.2f" % (k, ar[k], pj["mean"][pk]))
                    dmax = max(dmax, abs(ar[k] - pj["mean"][pk]))
            odmax = 0.0
            for o in obj_ids:
                po = pj.get(str(o), {})
                for k in rc:
                    if po.get("ar_" + k) is not None:
                        odmax = max(odmax, abs(100 * rc[k][1][o] - po["ar_" + k]))
            npair = sum(len(x["errors"]) for v in errs["mssd"].values() for x in v)
            print("  [%s] (%d estimates, %d (estimate, GT) pairs)\n    %s; max |diff| pooled %.3f, per object %.3f"
                  % (name, sum(len(v) for v in errs["mssd"].values()), npair, ", ".join(line), dmax, odmax))
            if vmin != -1:
                ok &= dmax <= args.ar_tol and odmax <= args.ar_tol
    print("OK" if ok else "DIFFERENCES above tolerance")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
