#!/usr/bin/env python3
"""Writes the unminimised seed inputs of the fuzz targets into OUT/<target>/ (tools/fuzz.sh --seed
merges them into fuzz/corpus/<target>/ with libFuzzer's -merge=1; docs/testing.md).

The seeds are the project's own valid files: the BOP files of the shipped photoreal test split and
the demo objects, the eval configs, results CSV and PLY files in exactly the layout ppc writes
(WriteResultsCsv, WritePly) built from that split's ground truth, and a few small valid variants of
each (an empty scene, a symmetric object, an ASCII PLY, overrides after a NUL for the YAML target).

Usage: /usr/bin/python3 fuzz/make_seeds.py OUT
"""
import json
import os
import shutil
import struct
import sys

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
SPLIT = os.path.join(ROOT, "tests/photoreal/data")


def put(out, target, name, data):
    os.makedirs(os.path.join(out, target), exist_ok=True)
    mode = "wb" if isinstance(data, bytes) else "w"
    with open(os.path.join(out, target, name), mode) as f:
        f.write(data)


def copy(out, target, name, src):
    os.makedirs(os.path.join(out, target), exist_ok=True)
    shutil.copyfile(os.path.join(ROOT, src), os.path.join(out, target, name))


def scene_files(out):
    for scene in ("000001", "000002"):
        d = f"tests/photoreal/data/test_photoreal/{scene}"
        copy(out, "bop_scene_gt", f"{scene}.json", f"{d}/scene_gt.json")
        copy(out, "bop_scene_gt_info", f"{scene}.json", f"{d}/scene_gt_info.json")
        copy(out, "bop_scene_camera", f"{scene}.json", f"{d}/scene_camera.json")
    gt = json.load(open(os.path.join(SPLIT, "test_photoreal/000001/scene_gt.json")))
    first = gt["0"][0]
    put(out, "bop_scene_gt", "one_instance.json", json.dumps({"0": [first]}))
    put(out, "bop_scene_gt", "empty.json", "{}")
    info = json.load(open(os.path.join(SPLIT, "test_photoreal/000001/scene_gt_info.json")))
    put(out, "bop_scene_gt_info", "one_instance.json", json.dumps({"0": info["0"][:1]}))
    cam = json.load(open(os.path.join(SPLIT, "test_photoreal/000001/scene_camera.json")))
    only_k = {"cam_K": cam["0"]["cam_K"]}
    put(out, "bop_scene_camera", "cam_k_only.json", json.dumps({"0": only_k, "7": dict(only_k, depth_scale=0.1)}))
    copy(out, "bop_camera", "camera.json", "tests/photoreal/data/camera.json")
    put(out, "bop_camera", "no_depth_scale.json",
        json.dumps({"cx": 325.26, "cy": 242.05, "fx": 572.41, "fy": 573.57, "height": 480, "width": 640}))
    copy(out, "bop_models_info", "photoreal.json", "tests/photoreal/data/models/models_info.json")
    copy(out, "bop_models_info", "demo.json", "tools/demo_assets/models/models_info.json")
    put(out, "bop_models_info", "continuous.json", json.dumps({
        "7": {"diameter": 100.0, "symmetries_continuous": [{"axis": [0, 0, 1], "offset": [0, 0, 0]}],
              "symmetries_discrete": [[1, 0, 0, 0, 0, -1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1]]}}))
    copy(out, "bop_targets", "test_targets_bop19.json", "tests/photoreal/data/test_targets_bop19.json")
    put(out, "bop_targets", "empty.json", "[]")
    return gt


def results_csv(out, gt):
    header = "scene_id,im_id,obj_id,score,R,t,time\n"
    rows = []
    for im_id, instances in sorted(gt.items(), key=lambda kv: int(kv[0]))[:3]:
        for inst in instances:
            r = " ".join(repr(x) for x in inst["cam_R_m2c"])
            t = " ".join(repr(x) for x in inst["cam_t_m2c"])
            rows.append(f"1,{im_id},{inst['obj_id']},0.87,{r},{t},-1\n")
    put(out, "results_csv", "photoreal_gt.csv", header + "".join(rows))
    put(out, "results_csv", "one_row.csv", header + rows[0].replace(",-1\n", ",0.25\n"))
    put(out, "results_csv", "header_only.csv", header)


def tetrahedron_ply_binary():
    """A tetrahedron in WritePly's layout (binary little-endian, normals, uchar colours)."""
    v = [(0, 0, 0), (100, 0, 0), (0, 50, 0), (0, 0, 25)]
    n = [(-0.577, -0.577, -0.577), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
    c = [(255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 255)]
    f = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]
    head = ("ply\nformat binary_little_endian 1.0\nelement vertex 4\n"
            "property float x\nproperty float y\nproperty float z\n"
            "property float nx\nproperty float ny\nproperty float nz\n"
            "property uchar red\nproperty uchar green\nproperty uchar blue\n"
            "element face 4\nproperty list uchar int vertex_indices\nend_header\n").encode()
    body = b"".join(struct.pack("<6f3B", *v[i], *n[i], *c[i]) for i in range(4))
    body += b"".join(struct.pack("<B3i", 3, *face) for face in f)
    return head + body


def ply(out):
    put(out, "ply_mesh", "tetrahedron_binary.ply", tetrahedron_ply_binary())
    put(out, "ply_mesh", "triangle_ascii.ply",
        "ply\nformat ascii 1.0\nelement vertex 3\n"
        "property float x\nproperty float y\nproperty float z\n"
        "property float nx\nproperty float ny\nproperty float nz\n"
        "property uchar red\nproperty uchar green\nproperty uchar blue\n"
        "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
        "0 0 0 0 0 1 255 0 0\n10 0 0 0 0 1 0 255 0\n0 20 0 0 0 1 0 0 255\n3 0 1 2\n")
    put(out, "ply_mesh", "quad_ascii_no_normals.ply",
        "ply\nformat ascii 1.0\ncomment a quad, triangulated on load\nelement vertex 4\n"
        "property float x\nproperty float y\nproperty float z\n"
        "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
        "0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n")
    big = tetrahedron_ply_binary().replace(b"binary_little_endian", b"binary_big_endian")
    head, body = big.split(b"end_header\n", 1)
    v = [struct.unpack("<6f3B", body[i * 27:(i + 1) * 27]) for i in range(4)]
    f = [struct.unpack("<B3i", body[108 + i * 13:108 + (i + 1) * 13]) for i in range(4)]
    body_be = b"".join(struct.pack(">6f3B", *x) for x in v) + b"".join(struct.pack(">B3i", *x) for x in f)
    put(out, "ply_mesh", "tetrahedron_big_endian.ply", head + b"end_header\n" + body_be)


def yaml(out):
    for name in ("demo", "lm", "lmo"):
        copy(out, "yaml_config", f"eval_{name}.yaml", f"configs/eval/{name}.yaml")
    put(out, "yaml_config", "empty.yaml", "")
    put(out, "yaml_config", "overrides.yaml",
        "refine:\n  iterations: 20\n\0refine.rotation.step=0.05\nrenderer.max_width=512\n"
        "refine.rotation.schedule.iterations=[0, 50, 100]\nrefine.rotation.schedule.multipliers=[1, 0.5, 0.1]\n")
    put(out, "yaml_config", "flow.yaml", "{refine: {gradient: central, result: best, seed: 7}, oracle: {max_points: 50}}\n")


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    gt = scene_files(out)
    results_csv(out, gt)
    ply(out)
    yaml(out)


if __name__ == "__main__":
    main()
