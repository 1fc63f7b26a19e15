#!/usr/bin/env python3
"""Recomputes a BOP split's scene_gt_info.json by the rules of the BOP toolkit's calc_gt_info.py
and compares it with the file; independent of ppc (numpy and zlib only, PNGs decoded here).

  check_bop_gt_info.py --dataset ROOT --split test [--model-depth DIR] [--delta 15]

Checked per GT instance, from the split's own files:
  - bbox_obj == calc_2d_bbox of mask/ (x, y, w = max - min, h = max - min), px_count_all == its pixels;
  - with --model-depth DIR (DIR/SCENE/IM_GT.npy: float32 depth in mm of the model alone in its GT
    pose, as calc_gt_info renders it: image-sized, or on the 3x canvas with the image in its middle
    for objects cut by the border; then px_count_all and bbox_obj count the whole silhouette and
    mask/ is the middle): the visible mask by estimate_visib_mask_gt("bop19", delta)
    against depth/ * depth_scale, on distance images; px_count_valid, px_count_visib and bbox_visib
    equal, |visib_fract - file| <= --fract-tol, mask_visib/ equal to the recomputed mask;
  - without it: bbox_visib == calc_2d_bbox of mask_visib/, px_count_visib == its pixels; px_count_all
    and bbox_obj are not checked for masks touching the border (their silhouette may go on outside);
  - ROOT/camera.json matches every scene_camera.json (cx, cy, fx, fy) and the image size.
Exits 1 naming the file, the record and the field of the first differences (all are listed).
"""
import argparse
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pngio import read_png  # noqa: E402  (zlib + numpy PNG reader shared by the tools)


def calc_2d_bbox(mask):
    ys, xs = mask.nonzero()
    return [int(xs.min()), int(ys.min()), int(xs.max() - xs.min()), int(ys.max() - ys.min())]


def dist_image(depth, K):
    """misc.depth_im_to_dist_im_fast: distance of each pixel's 3-D point from the camera centre."""
    h, w = depth.shape
    xs = (np.arange(w)[None, :] - K[0, 2]) / K[0, 0]
    ys = (np.arange(h)[:, None] - K[1, 2]) / K[1, 1]
    d = depth.astype(np.float64)
    return np.sqrt((xs * d) ** 2 + (ys * d) ** 2 + d ** 2)


def visib_mask_bop19(dist_scene, dist_model, delta):
    diff = dist_model.astype(np.float32) - dist_scene.astype(np.float32)
    return np.logical_and(np.logical_or(diff <= delta, dist_scene == 0), dist_model > 0)


class Checker:
    def __init__(self, fract_tol):
        self.errors, self.fract_tol, self.max_fract_diff, self.max_box_diff, self.instances = [], fract_tol, 0.0, 0, 0
        self.unchecked = 0  # truncated instances whose whole silhouette is unknown without --model-depth

    def equal(self, where, field, got, want):
        if isinstance(want, list):
            self.max_box_diff = max([self.max_box_diff] + [abs(a - b) for a, b in zip(got, want)])
        if got != want:
            self.errors.append(f"{where}: field '{field}': file has {want}, BOP's rule gives {got}")

    def instance(self, where, info, mask, visib_file, scene_mm, K, model_mm, delta):
        self.instances += 1
        full, offset = mask, (0, 0)
        if model_mm is not None and model_mm.shape != mask.shape:  # calc_gt_info's 3x canvas
            h, w = mask.shape
            full, offset, model_mm = model_mm > 0, (w, h), model_mm[h:2 * h, w:2 * w]
        unknown = model_mm is None and (mask[0].any() or mask[-1].any() or mask[:, 0].any() or mask[:, -1].any())
        self.unchecked += unknown
        if not unknown:
            self.equal(where, "px_count_all", int(full.sum()), info["px_count_all"])
        if model_mm is not None:
            if (model_mm > 0).sum() != mask.sum() or np.any((model_mm > 0) != mask):
                self.errors.append(f"{where}: mask/ differs from the model depth's silhouette")
            visib = visib_mask_bop19(dist_image(scene_mm, K), dist_image(model_mm, K), delta)
            self.equal(where, "px_count_valid", int((scene_mm[mask] > 0).sum()), info["px_count_valid"])
            fract = visib.sum() / full.sum() if full.sum() else 0.0
            self.max_fract_diff = max(self.max_fract_diff, abs(fract - info["visib_fract"]))
            if abs(fract - info["visib_fract"]) > self.fract_tol:
                self.errors.append(f"{where}: field 'visib_fract': file has {info['visib_fract']}, BOP's rule gives {fract}")
            if np.any(visib != visib_file):
                self.errors.append(f"{where}: mask_visib/ differs from BOP's visible mask at {int((visib != visib_file).sum())} px")
        else:
            visib = visib_file
        self.equal(where, "px_count_visib", int(visib.sum()), info["px_count_visib"])
        visible = visib.sum() > 0
        box = calc_2d_bbox(full)
        box = [box[0] - offset[0], box[1] - offset[1], box[2], box[3]] if visible else [-1] * 4
        if not unknown:
            self.equal(where, "bbox_obj", box, info["bbox_obj"])
        self.equal(where, "bbox_visib", calc_2d_bbox(visib) if visible else [-1] * 4, info["bbox_visib"])


def check_scene(checker, scene_dir, scene, args, camera):
    cams = json.load(open(os.path.join(scene_dir, "scene_camera.json")))
    gts = json.load(open(os.path.join(scene_dir, "scene_gt.json")))
    infos = json.load(open(os.path.join(scene_dir, "scene_gt_info.json")))
    for im, gt_list in sorted(gts.items(), key=lambda kv: int(kv[0])):
        cam = cams[im]
        K = np.array(cam["cam_K"], np.float64).reshape(3, 3)
        where_cam = f"{scene_dir}/scene_camera.json: image {im}"
        for field, value in (("fx", K[0, 0]), ("fy", K[1, 1]), ("cx", K[0, 2]), ("cy", K[1, 2])):
            if abs(value - camera[field]) > 1e-9:
                checker.errors.append(f"{where_cam}: field '{field}': {value} differs from camera.json's {camera[field]}")
        depth_path = os.path.join(scene_dir, "depth", f"{int(im):06d}.png")
        scene_mm = read_png(depth_path).astype(np.float32) * np.float32(cam["depth_scale"])
        if scene_mm.shape != (camera["height"], camera["width"]):
            checker.errors.append(f"{depth_path}: size {scene_mm.shape[::-1]} differs from camera.json's")
        for g in range(len(gt_list)):
            name = f"{int(im):06d}_{g:06d}"
            where = f"{scene_dir}/scene_gt_info.json: image {im}, instance {g}"
            mask = read_png(os.path.join(scene_dir, "mask", name + ".png")) > 0
            visib_file = read_png(os.path.join(scene_dir, "mask_visib", name + ".png")) > 0
            model_mm = None
            if args.model_depth:
                model_mm = np.load(os.path.join(args.model_depth, f"{scene:06d}", name + ".npy"))
            checker.instance(where, infos[im][g], mask, visib_file, scene_mm, K, model_mm, args.delta)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--dataset", required=True, help="BOP dataset root (holds camera.json)")
    parser.add_argument("--split", required=True, help="split folder under the root")
    parser.add_argument("--model-depth", help="DIR/SCENE/IM_GT.npy model depth renders (mm)")
    parser.add_argument("--delta", type=float, default=15.0, help="visibility tolerance, mm (calc_gt_info: 15)")
    parser.add_argument("--fract-tol", type=float, default=0.01, help="allowed |visib_fract difference|")
    args = parser.parse_args()
    camera = json.load(open(os.path.join(args.dataset, "camera.json")))
    checker = Checker(args.fract_tol)
    split_dir = os.path.join(args.dataset, args.split)
    for name in sorted(os.listdir(split_dir)):
        if len(name) == 6 and name.isdigit():
            check_scene(checker, os.path.join(split_dir, name), int(name), args, camera)
    print(f"check_bop_gt_info: {checker.instances} instances ({checker.unchecked} at the border, bbox_obj unchecked), max |visib_fract difference| "
          f"{checker.max_fract_diff:.6f}, max box difference {checker.max_box_diff} px, {len(checker.errors)} error(s)")
    for e in checker.errors[:20]:
        print("  " + e, file=sys.stderr)
    return 1 if checker.errors or checker.instances == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
