#!/usr/bin/env python3
"""Geometry check of a BOP split (python3 + numpy; no Blender): the annotations must agree with
the models, the masks and the depth maps.

Per ground-truth instance the models' triangles are rasterised at the pixel centres with cam_K and
cam_R_m2c / cam_t_m2c (a z-buffer of the object alone), and compared with:
  mask/        IoU of the rasterised silhouette and the mask (>= --min-iou), and >= 99 % of the
               projected vertices inside the image fall in the mask dilated by one pixel;
               the mean centroid offset over all instances (< 0.15 px: catches a half-pixel or
               axis-convention slip)
  mask_visib/  a subset of mask/; scene_gt_info.json's counts, visib_fract and bboxes equal the
               ones recomputed from the masks (bbox_obj from the projected vertices when cut)
  depth/       on the eroded visible pixels, |depth * depth_scale - rasterised z| median < 1 mm
Also writes the ground truth as a BOP results CSV with --write-gt-csv (for ppc_eval score).

Usage: check_split.py --dataset ROOT --split NAME [--min-iou 0.95] [--write-gt-csv FILE]
                      [--perturb-cx PX]   (self-test: shifts cx, the check must fail)
Exits 1 and lists the failures if any check fails.
"""
import argparse
import glob
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bop_io  # noqa: E402
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))  # tools/: pngio
import pngio  # noqa: E402

SMALL = 8  # triangles whose pixel box is at most SMALL x SMALL are rasterised in one batch


def rasterise(K, R, t, verts, faces, size):
    """Depth (mm, inf where empty) of the model seen alone, sampled at integer pixel centres."""
    w, h = size
    uv, z = bop_io.project(K, R, t, verts)
    tri_uv, tri_z = uv[faces], z[faces]
    keep = (tri_z > 1e-3).all(1)
    tri_uv, tri_z = tri_uv[keep], tri_z[keep]
    x0 = np.clip(np.ceil(tri_uv[:, :, 0].min(1)), 0, w).astype(int)
    x1 = np.clip(np.floor(tri_uv[:, :, 0].max(1)), -1, w - 1).astype(int)
    y0 = np.clip(np.ceil(tri_uv[:, :, 1].min(1)), 0, h).astype(int)
    y1 = np.clip(np.floor(tri_uv[:, :, 1].max(1)), -1, h - 1).astype(int)
    zbuf = np.full(h * w, np.inf)
    nonempty = (x1 >= x0) & (y1 >= y0)
    small = nonempty & (x1 - x0 < SMALL) & (y1 - y0 < SMALL)
    oy, ox = np.mgrid[0:SMALL, 0:SMALL]
    batches = [(np.nonzero(small)[0], ox.ravel(), oy.ravel())]
    for i in np.nonzero(nonempty & ~small)[0]:
        by, bx = np.mgrid[0:y1[i] - y0[i] + 1, 0:x1[i] - x0[i] + 1]
        batches.append((np.array([i]), bx.ravel(), by.ravel()))
    for idx, bx, by in batches:
        if len(idx) == 0:
            continue
        px = x0[idx, None] + bx[None]
        py = y0[idx, None] + by[None]
        ok = (px <= x1[idx, None]) & (py <= y1[idx, None])
        a, b, c = (tri_uv[idx, k] for k in range(3))
        area = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])
        area = np.where(np.abs(area) < 1e-12, np.nan, area)[:, None]

        def edge(p, q):
            return ((q[:, 0, None] - p[:, 0, None]) * (py - p[:, 1, None]) -
                    (q[:, 1, None] - p[:, 1, None]) * (px - p[:, 0, None])) / area
        l0, l1, l2 = edge(b, c), edge(c, a), edge(a, b)
        ok &= (l0 >= -1e-9) & (l1 >= -1e-9) & (l2 >= -1e-9)
        inv_z = l0 / tri_z[idx, 0, None] + l1 / tri_z[idx, 1, None] + l2 / tri_z[idx, 2, None]
        flat = (py * w + px)[ok]
        np.minimum.at(zbuf, flat, 1.0 / inv_z[ok])
    return zbuf.reshape(h, w)


def dilate(m):
    d = m.copy()
    d[1:] |= m[:-1]
    d[:-1] |= m[1:]
    d[:, 1:] |= d[:, :-1].copy()
    d[:, :-1] |= d[:, 1:].copy()
    return d


def erode(m):
    return ~dilate(~m)


def check_instance(K, gt, info, models, mask, visib, depth_mm, fails, where):
    """Returns (iou, vertex share in dilated mask, centroid offset (2,), depth median |err| mm)."""
    h, w = mask.shape
    verts, faces, _ = models[gt["obj_id"]]
    R, t = np.array(gt["cam_R_m2c"]).reshape(3, 3), np.array(gt["cam_t_m2c"])
    zbuf = rasterise(K, R, t, verts, faces, (w, h))
    raster = np.isfinite(zbuf)
    union = (raster | mask).sum()
    iou = (raster & mask).sum() / union if union else 1.0
    uv, _ = bop_io.project(K, R, t, verts)
    pix = np.floor(uv + 0.5).astype(int)
    inside = (pix[:, 0] >= 0) & (pix[:, 0] < w) & (pix[:, 1] >= 0) & (pix[:, 1] < h)
    dil = dilate(mask)
    share = dil[pix[inside, 1], pix[inside, 0]].mean() if inside.any() else 1.0
    offset = np.zeros(2)
    if mask.any() and raster.any():
        my, mx = np.nonzero(mask)
        ry, rx = np.nonzero(raster)
        offset = np.array([mx.mean() - rx.mean(), my.mean() - ry.mean()])
    core = erode(visib) & raster & (depth_mm > 0)
    derr = np.median(np.abs(depth_mm[core] - zbuf[core])) if core.sum() >= 10 else 0.0
    expect = bop_io.gt_info_entry(mask, visib, depth_mm > 0, uv)
    for key in ("px_count_all", "px_count_valid", "px_count_visib", "bbox_obj", "bbox_visib"):
        if info[key] != expect[key]:
            fails.append(f"{where}: scene_gt_info {key} {info[key]} != {expect[key]} "
                         "from the masks")
    if abs(info["visib_fract"] - expect["visib_fract"]) > 1e-9:
        fails.append(f"{where}: visib_fract {info['visib_fract']} != {expect['visib_fract']}")
    if (visib & ~mask).any():
        fails.append(f"{where}: mask_visib has {(visib & ~mask).sum()} pixels outside mask")
    return iou, share, offset, derr, int(mask.sum())


def check_frame(a, sdir, scene_id, im_id, gts, infos, cam, models, fails, rows, stats):
    """Checks one frame's instances; appends failures, results CSV rows and per-instance stats."""
    K = np.array(cam["cam_K"]).reshape(3, 3)
    K[0, 2] += a.perturb_cx
    rgb = glob.glob(os.path.join(sdir, "rgb", f"{im_id:06d}.*"))
    if not rgb:
        fails.append(f"scene {scene_id} im {im_id}: no rgb/{im_id:06d}.png|jpg")
    depth = pngio.read_png(os.path.join(sdir, "depth", f"{im_id:06d}.png"))
    if depth.dtype != np.uint16:
        fails.append(f"scene {scene_id} im {im_id}: depth is {depth.dtype}, not uint16")
    depth_mm = depth.astype(np.float64) * cam["depth_scale"]
    for k, gt in enumerate(gts):
        where = f"scene {scene_id} im {im_id} gt {k} (obj {gt['obj_id']})"
        name = f"{im_id:06d}_{k:06d}.png"
        mask = pngio.read_png(os.path.join(sdir, "mask", name)) > 127
        visib = pngio.read_png(os.path.join(sdir, "mask_visib", name)) > 127
        res = check_instance(K, gt, infos[k], models, mask, visib, depth_mm, fails,
                             where)
        stats.append(res)
        iou, share, _, derr, n = res
        if n >= a.min_pixels and iou < a.min_iou:
            fails.append(f"{where}: IoU(rasterised model, mask) {iou:.3f} < {a.min_iou}")
        if share < 0.99:
            fails.append(f"{where}: {100 * share:.1f} % of the vertices in the dilated mask")
        if derr > 1.0:
            fails.append(f"{where}: depth median |error| {derr:.2f} mm > 1 mm")
        rows.append(f"{scene_id},{im_id},{gt['obj_id']},1," +
                    " ".join(f"{x:.9g}" for x in gt["cam_R_m2c"]) + "," +
                    " ".join(f"{x:.9g}" for x in gt["cam_t_m2c"]) + ",-1")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--dataset", required=True)
    p.add_argument("--split", required=True)
    p.add_argument("--min-iou", type=float, default=0.95)
    p.add_argument("--min-pixels", type=int, default=100, help="smaller masks skip the IoU test")
    p.add_argument("--write-gt-csv")
    p.add_argument("--perturb-cx", type=float, default=0.0,
                   help="self-test: add this many pixels to every cx (the check must then fail)")
    a = p.parse_args()
    split_dir = os.path.join(a.dataset, a.split)
    scene_dirs = sorted(d for d in glob.glob(os.path.join(split_dir, "*")) if os.path.isdir(d)
                        and os.path.isfile(os.path.join(d, "scene_gt.json")))
    if not scene_dirs:
        sys.exit(f"check_split: no SCENE/scene_gt.json under {split_dir}; is --dataset the root?")
    with open(os.path.join(a.dataset, "models", "models_info.json")) as f:
        ids = sorted(int(k) for k in json.load(f))
    models = bop_io.load_models(os.path.join(a.dataset, "models"), ids)
    fails, rows, stats = [], [], []
    for sdir in scene_dirs:
        scene_id = int(os.path.basename(sdir))
        load = lambda name: json.load(open(os.path.join(sdir, name)))  # noqa: E731
        scene_gt, infos, cams = load("scene_gt.json"), load("scene_gt_info.json"), \
            load("scene_camera.json")
        for im, gts in sorted(scene_gt.items(), key=lambda kv: int(kv[0])):
            check_frame(a, sdir, scene_id, int(im), gts, infos[im], cams[im], models, fails,
                        rows, stats)
    big = [s for s in stats if s[4] >= a.min_pixels]
    ious = np.array([s[0] for s in big])
    offset = np.mean([s[2] for s in big], axis=0)
    if np.abs(offset).max() > 0.15:
        fails.append(f"mean centroid offset mask - model {offset.round(3).tolist()} px > 0.15")
    print(f"check_split: {len(stats)} instances in {len(scene_dirs)} scenes; IoU(model, mask) "
          f"min {ious.min():.4f} mean {ious.mean():.4f} over {len(big)} with >= {a.min_pixels} px; "
          f"vertices in dilated mask min {100 * min(s[1] for s in stats):.2f} %; "
          f"centroid offset {offset.round(3).tolist()} px; depth median |err| max "
          f"{max(s[3] for s in stats):.3f} mm")
    if a.write_gt_csv:
        with open(a.write_gt_csv, "w") as f:
            f.write("scene_id,im_id,obj_id,score,R,t,time\n" + "\n".join(rows) + "\n")
    if fails:
        print("check_split: FAILED\n  " + "\n  ".join(fails))
        sys.exit(1)
    print("check_split: OK")


if __name__ == "__main__":
    main()
