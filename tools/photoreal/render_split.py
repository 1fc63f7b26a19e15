"""Renders a photorealistic BOP test split of ppc's objects with Blender Cycles (headless).

Run through tools/make_photoreal.sh, or directly:
  blender -b --factory-startup -noaudio -t 1 -P tools/photoreal/render_split.py -- \
      --dataset ROOT --split test_photoreal --objects 1,2,3,4,5,100,101,102 --scenes 2 \
      --frames 4 --width 320 --height 240 --samples 24 --seed 7
ROOT/models must hold the objects (tools/photoreal/make_objects.py). Writes ROOT/SPLIT/SCENE/
{rgb/*.jpg, depth/*.png, mask/, mask_visib/, scene_gt.json, scene_gt_info.json,
scene_camera.json}, ROOT/camera.json and ROOT/test_targets_bop19.json (docs/photoreal.md).

Poses: BOP's cam_R_m2c / cam_t_m2c (mm), OpenCV camera (x right, y down, z forward). Blender's
camera looks down -Z with +Y up, so cam_from_world(OpenCV) = diag(1, -1, -1) * inverse(Blender
camera matrix_world); pixel centres sit at integer coordinates, so cx = W / 2 - 0.5.
"""
import argparse
import json
import os
import sys
import time

import bpy
import numpy as np
from mathutils import Matrix, Vector

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bop_io  # noqa: E402
from cycles_passes import pass_settings, render_beauty, render_passes, save_jpeg  # noqa: E402
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))  # tools/: pngio
import pngio  # noqa: E402
import postprocess  # noqa: E402
import scene_builder as sb  # noqa: E402

DEPTH_SCALE = 0.1          # depth PNG unit: 0.1 mm (max 6553.5 mm)
FX_OVER_WIDTH = 572.4 / 640.0  # LINEMOD's focal length relative to the image width
SENSOR_MM = 36.0
CV_FROM_BLENDER_CAM = np.diag([1.0, -1.0, -1.0, 1.0])  # the one OpenCV <-> Blender flip


def parse_args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    p = argparse.ArgumentParser(description="photoreal BOP split renderer (run inside blender)")
    p.add_argument("--dataset", required=True, help="BOP root; models/ must exist")
    p.add_argument("--split", default="test_photoreal")
    p.add_argument("--objects", default="1,2,3,4,5,100,101,102", help="annotated object ids")
    p.add_argument("--per-scene", default="3,5", help="min,max annotated objects per scene")
    p.add_argument("--scenes", type=int, default=2)
    p.add_argument("--frames", type=int, default=4, help="camera views per scene")
    p.add_argument("--width", type=int, default=320)
    p.add_argument("--height", type=int, default=240)
    p.add_argument("--samples", type=int, default=24, help="Cycles samples per pixel")
    p.add_argument("--seed", type=int, default=7)
    a = p.parse_args(argv)
    a.objects = [int(x) for x in a.objects.split(",")]
    a.per_scene = [int(x) for x in a.per_scene.split(",")]
    if a.width < 16 or a.height < 16 or a.samples < 1 or a.scenes < 1 or a.frames < 1:
        raise SystemExit("render_split: width/height >= 16, samples, scenes, frames >= 1")
    return a


def reset_blender():
    bpy.ops.wm.read_factory_settings(use_empty=True)


def configure_render(a):
    sc = bpy.context.scene
    sc.render.engine = "CYCLES"
    sc.cycles.device = "CPU"
    sc.render.resolution_x, sc.render.resolution_y = a.width, a.height
    sc.render.resolution_percentage = 100
    sc.cycles.use_denoising = False            # Debian's Blender has no OpenImageDenoise
    sc.cycles.sample_clamp_indirect = 5.0
    sc.cycles.max_bounces = 6
    sc.cycles.use_adaptive_sampling = True
    sc.render.use_persistent_data = False
    sc.frame_start = sc.frame_end = sc.frame_current = 1
    vl = sc.view_layers[0]
    vl.use_pass_z = True
    vl.use_pass_object_index = True


def place_objects(rng, ids, models, placed, half):
    """Rests each model on the ground (z = 0) in one of its six axis-aligned orientations (z up
    with p = 0.5), random yaw, its footprint circle clear of those in `placed` (appended to) inside
    a square of half-size `half` m (grown by 20 % after 500 misses); returns {id: world_from_model
    4x4 (m)}."""
    flips = [np.eye(3), np.diag([1.0, -1, -1]), np.array([[1.0, 0, 0], [0, 0, -1], [0, 1, 0]]),
             np.array([[1.0, 0, 0], [0, 0, 1], [0, -1, 0]]),
             np.array([[0.0, 0, 1], [0, 1, 0], [-1, 0, 0]]),
             np.array([[0.0, 0, -1], [0, 1, 0], [1, 0, 0]])]
    poses = {}
    for i in ids:
        v = models[i][0] * 1e-3
        flip = flips[0] if rng.random() < 0.5 else flips[rng.integers(6)]
        yaw = rng.uniform(0, 2 * np.pi)
        rz = np.array([[np.cos(yaw), -np.sin(yaw), 0], [np.sin(yaw), np.cos(yaw), 0], [0, 0, 1]])
        R = rz @ flip
        w = v @ R.T
        centre = (w.max(0) + w.min(0)) / 2
        radius = np.linalg.norm(w[:, :2] - centre[:2], axis=1).max()
        while True:
            tries = (rng.uniform(-half, half, 2) for _ in range(500))
            xy = next((xy for xy in tries if all(np.linalg.norm(xy - q) > radius + r + 0.005
                                                   for q, r in placed)), None)
            if xy is not None:
                break
            half *= 1.2
        placed.append((xy, radius))
        T = np.eye(4)
        T[:3, :3] = R
        T[:3, 3] = [xy[0] - centre[0], xy[1] - centre[1], -w[:, 2].min()]
        poses[i] = T
    return poses


def look_at(eye, target, roll):
    """Blender camera world matrix at `eye` looking at `target` (-Z forward, +Y up), rolled."""
    rot = (Vector(target) - Vector(eye)).to_track_quat("-Z", "Y").to_matrix().to_4x4()
    m = Matrix.Translation(Vector(eye)) @ rot @ Matrix.Rotation(roll, 4, "Z")
    return np.array(m)


def sample_camera(rng, placed, room_half, K, size, centres):
    """A LINEMOD-like view: 400-1200 mm from a point near the objects, elevation 15-70 deg,
    any azimuth, roll within +-15 deg; every annotated object's centre inside the image (5 %
    margin) and the camera inside the room and clear of the objects."""
    xy = centres[:, :2].mean(0)
    w, h = size
    for _ in range(200):
        target = np.array([*(xy + rng.normal(0, 0.02, 2)), rng.uniform(0.02, 0.06)])
        dist, elev, azim = rng.uniform(0.4, 1.2), np.radians(rng.uniform(15, 70)), \
            rng.uniform(0, 2 * np.pi)
        eye = target + dist * np.array([np.cos(elev) * np.cos(azim),
                                        np.cos(elev) * np.sin(azim), np.sin(elev)])
        if np.abs(eye[:2]).max() > room_half - 0.1 or any(
                np.linalg.norm(eye[:2] - q) < r + 0.1 and eye[2] < 0.35 for q, r in placed):
            continue
        M = look_at(eye, target, np.radians(rng.uniform(-15, 15)))
        cam_from_world = CV_FROM_BLENDER_CAM @ np.linalg.inv(M)
        p = centres @ cam_from_world[:3, :3].T + cam_from_world[:3, 3]
        uv = p @ K.T
        uv = uv[:, :2] / uv[:, 2:]
        if (p[:, 2] > 0.2).all() and (uv[:, 0] > 0.05 * w).all() and (uv[:, 0] < 0.95 * w).all() \
                and (uv[:, 1] > 0.05 * h).all() and (uv[:, 1] < 0.95 * h).all():
            return M, dist, target
    raise RuntimeError("sample_camera: no valid view in 200 tries; objects spread too wide")


def set_camera_motion(cam, M, rng, blur):
    """Camera at M on frame 1; with `blur`, frames 0 and 2 are offset by -+ a small motion
    (5-20 mm, up to 1 deg) so that Cycles' centred shutter blurs around the GT pose."""
    cam.animation_data_clear()
    cam.matrix_world = Matrix(M.tolist())
    if not blur:
        return None
    step_t = rng.normal(0, 1, 3)
    step_t *= rng.uniform(0.005, 0.02) / np.linalg.norm(step_t)
    axis = rng.normal(0, 1, 3)
    step_r = Matrix.Rotation(np.radians(rng.uniform(0.2, 1.0)), 4,
                             Vector(axis / np.linalg.norm(axis)))
    for frame, sign in ((0, -1), (1, 0), (2, 1)):
        rot = Matrix.Identity(4) if sign == 0 else (step_r if sign > 0 else step_r.inverted())
        m = Matrix.Translation(Vector(sign * step_t)) @ Matrix(M.tolist()) @ rot
        cam.matrix_world = m
        cam.keyframe_insert("location", frame=frame)
        cam.keyframe_insert("rotation_euler", frame=frame)
    for fc in cam.animation_data.action.fcurves:
        for kp in fc.keyframe_points:
            kp.interpolation = "LINEAR"
    bpy.context.scene.frame_set(1)
    return float(np.linalg.norm(step_t) * 2e3)


def build_scene(a, scene_id, obj_ids, models):
    """The scene's room, annotated objects, distractors, lights, world and camera."""
    reset_blender()
    configure_render(a)
    rng = np.random.default_rng([a.seed, scene_id])
    room, room_half, kinds = sb.build_room(rng)
    placed = []
    poses = place_objects(rng, obj_ids, models, placed, 0.1 + 0.035 * len(obj_ids))
    gt_objs = []
    for k, i in enumerate(obj_ids):
        v, f, c = models[i]
        obj = sb.mesh_object(f"obj_{i:06d}", v * 1e-3, f, c)
        obj.data.materials.append(sb.object_material(f"mat_{i}", rng))
        obj.matrix_world = Matrix(poses[i].tolist())
        obj.pass_index = k + 1
        gt_objs.append(obj)
    distractors = []
    for k in range(int(rng.integers(1, 4))):
        obj, v = sb.distractor(f"distractor{k}", rng)
        d_pose = place_objects(rng, ["d"], {"d": (v * 1e3, None, None)}, placed,
                               0.1 + 0.035 * len(obj_ids))
        obj.matrix_world = Matrix(d_pose["d"].tolist())
        obj.pass_index = 1000 + k
        distractors.append(obj)
    centre = np.mean([q for q, _ in placed[:len(obj_ids)]], axis=0)
    lights = sb.add_area_lights(rng, (centre[0], centre[1], 0.05))
    world = sb.set_world(rng)
    cam_data = bpy.data.cameras.new("camera")
    cam_data.sensor_fit, cam_data.sensor_width = "HORIZONTAL", SENSOR_MM
    cam_data.lens = FX_OVER_WIDTH * SENSOR_MM
    cam_data.clip_start, cam_data.clip_end = 0.02, 30.0
    cam = bpy.data.objects.new("camera", cam_data)
    bpy.context.scene.collection.objects.link(cam)
    bpy.context.scene.camera = cam
    vs = bpy.context.scene.view_settings
    vs.view_transform = "Filmic"
    looks = [e.identifier for e in vs.bl_rna.properties["look"].enum_items
             if e.identifier.startswith("Filmic - ") and e.identifier.endswith("Contrast")
             and ("High" in e.identifier)]
    vs.look = looks[rng.integers(len(looks))] if looks else "None"
    vs.exposure = rng.uniform(-0.3, 0.5)
    desc = {"room_textures": kinds, "lights": lights, "world": world, "look": vs.look,
            "exposure": vs.exposure, "distractors": len(distractors)}
    return gt_objs, distractors, room, placed, room_half, cam, desc


def gt_pose(obj, cam):
    """BOP cam_R_m2c (row-major) and cam_t_m2c (mm) from the Blender matrices at frame 1."""
    cam_from_world = CV_FROM_BLENDER_CAM @ np.linalg.inv(np.array(cam.matrix_world))
    T = cam_from_world @ np.array(obj.matrix_world)
    return T[:3, :3], T[:3, 3] * 1e3, cam_from_world


def render_frame(a, K, im_id, scene_id, objs, dirs, tmp, models, obj_ids):
    """Renders one view: rgb, depth, masks; returns (gt list, gt_info list, camera entry, desc)."""
    gt_objs, distractors, room, placed, room_half, cam = objs
    frng = np.random.default_rng([a.seed, scene_id, 1000 + im_id])
    centres = np.array([np.array(o.matrix_world)[:3, 3] for o in gt_objs])
    M, dist, _ = sample_camera(frng, placed, room_half, K, (a.width, a.height), centres)
    blur = frng.random() < 0.2
    dof = frng.random() < 0.3
    sc = bpy.context.scene
    motion_mm = set_camera_motion(cam, M, frng, blur)
    pass_settings(True, a, frng)
    sc.render.use_motion_blur = blur
    if blur:
        sc.render.motion_blur_shutter = frng.uniform(0.5, 1.0)
    cam.data.dof.use_dof = dof
    cam.data.dof.focus_distance = dist * frng.uniform(0.9, 1.1)
    cam.data.dof.aperture_fstop = frng.uniform(1.2, 2.8)
    t0 = time.time()
    beauty = render_beauty(tmp, a, frng)
    rgb8, post = postprocess.apply(beauty, frng)
    quality = int(frng.integers(80, 96))
    save_jpeg(os.path.join(dirs["rgb"], f"{im_id:06d}.jpg"), rgb8, quality)
    t_beauty = time.time() - t0
    pass_settings(False)
    depth_m, index = render_passes(tmp, f"s{scene_id}_{im_id}_all", a.height)
    valid = (depth_m > 0) & (depth_m * 1e3 / DEPTH_SCALE < 65535)
    depth = np.where(valid, np.rint(depth_m * 1e3 / DEPTH_SCALE), 0).astype(np.uint16)
    pngio.write_png(os.path.join(dirs["depth"], f"{im_id:06d}.png"), depth)
    gts, infos, cam_from_world = annotate(a, K, im_id, scene_id, objs, dirs, tmp, models,
                                          obj_ids, index, depth)
    camera = {"cam_K": K.ravel().tolist(), "depth_scale": DEPTH_SCALE,
              "cam_R_w2c": cam_from_world[:3, :3].ravel().tolist(),
              "cam_t_w2c": (cam_from_world[:3, 3] * 1e3).tolist()}
    desc = {"distance_mm": dist * 1e3, "dof_fstop": cam.data.dof.aperture_fstop if dof else None,
            "motion_blur_mm": motion_mm, "jpeg_quality": quality, "post": post,
            "beauty_s": round(t_beauty, 2), "total_s": round(time.time() - t0, 2)}
    return gts, infos, camera, desc


def annotate(a, K, im_id, scene_id, objs, dirs, tmp, models, obj_ids, index, depth):
    """Writes mask/ (one render per annotated object, the rest hidden) and mask_visib/ (from the
    whole scene's object-index pass); returns (scene_gt list, scene_gt_info list,
    cam_from_world 4x4 in m)."""
    gt_objs, distractors, room, _, _, cam = objs
    everything = gt_objs + distractors + room
    gts, infos = [], []
    for k, obj in enumerate(gt_objs):
        for o in everything:
            o.hide_render = o is not obj
        _, alone = render_passes(tmp, f"s{scene_id}_{im_id}_{k}", a.height)
        mask = alone == k + 1
        visib = (index == k + 1) & mask
        pngio.write_png(os.path.join(dirs["mask"], f"{im_id:06d}_{k:06d}.png"),
                        mask.astype(np.uint8) * 255)
        pngio.write_png(os.path.join(dirs["mask_visib"], f"{im_id:06d}_{k:06d}.png"),
                        visib.astype(np.uint8) * 255)
        R, t, cam_from_world = gt_pose(obj, cam)
        gts.append({"obj_id": obj_ids[k], "cam_R_m2c": R.ravel().tolist(),
                    "cam_t_m2c": t.tolist()})
        uv, _ = bop_io.project(K, R, t, models[obj_ids[k]][0])
        infos.append(bop_io.gt_info_entry(mask, visib, depth > 0, uv))
    for o in everything:
        o.hide_render = False
    return gts, infos, cam_from_world


def scene_objects(a, scene_id, rng):
    """Annotated ids of a scene: each id of a.objects appears in some scene (round robin), the
    rest drawn at random, between a.per_scene[0] and a.per_scene[1] objects."""
    n = int(rng.integers(a.per_scene[0], a.per_scene[1] + 1))
    ids = [a.objects[((scene_id - 1) * a.per_scene[0] + j) % len(a.objects)]
           for j in range(a.per_scene[0])]
    rest = [i for i in a.objects if i not in ids]
    ids += [int(i) for i in rng.permutation(rest)[:max(0, n - len(ids))]]
    return ids


def main():
    a = parse_args()
    models = bop_io.load_models(os.path.join(a.dataset, "models"), a.objects)
    fx = FX_OVER_WIDTH * a.width
    K = np.array([[fx, 0, a.width / 2 - 0.5], [0, fx, a.height / 2 - 0.5], [0, 0, 1]])
    split_dir = os.path.join(a.dataset, a.split)
    tmp = os.path.join(split_dir, ".tmp_render")
    os.makedirs(tmp, exist_ok=True)
    targets, log = [], []
    for scene_id in range(1, a.scenes + 1):
        obj_ids = scene_objects(a, scene_id, np.random.default_rng([a.seed, scene_id, 999]))
        *objs, desc = build_scene(a, scene_id, obj_ids, models)
        sdir = os.path.join(split_dir, f"{scene_id:06d}")
        dirs = {k: os.path.join(sdir, k) for k in ("rgb", "depth", "mask", "mask_visib")}
        for d in dirs.values():
            os.makedirs(d, exist_ok=True)
        scene_gt, scene_info, scene_cam = {}, {}, {}
        for im_id in range(a.frames):
            gts, infos, cam, fdesc = render_frame(a, K, im_id, scene_id, objs, dirs, tmp,
                                                  models, obj_ids)
            scene_gt[str(im_id)], scene_info[str(im_id)], scene_cam[str(im_id)] = gts, infos, cam
            for g, inf in zip(gts, infos):
                if inf["visib_fract"] >= 0.1:
                    targets.append({"im_id": im_id, "inst_count": 1, "obj_id": g["obj_id"],
                                    "scene_id": scene_id})
            log.append({"scene_id": scene_id, "im_id": im_id, **fdesc})
            print(f"render_split: scene {scene_id} frame {im_id}: {fdesc['total_s']:.1f} s "
                  f"(beauty {fdesc['beauty_s']:.1f} s)", flush=True)
        bop_io.write_json(os.path.join(sdir, "scene_gt.json"), scene_gt)
        bop_io.write_json(os.path.join(sdir, "scene_gt_info.json"), scene_info)
        bop_io.write_json(os.path.join(sdir, "scene_camera.json"), scene_cam)
        with open(os.path.join(sdir, "scene_render.json"), "w") as f:
            json.dump({"objects": obj_ids, **desc}, f, indent=1, default=float)
    for name in os.listdir(tmp):
        os.remove(os.path.join(tmp, name))
    os.rmdir(tmp)
    bop_io.write_json(os.path.join(a.dataset, "test_targets_bop19.json"), targets)
    with open(os.path.join(a.dataset, "camera.json"), "w") as f:
        json.dump({"cx": K[0, 2], "cy": K[1, 2], "depth_scale": DEPTH_SCALE, "fx": fx, "fy": fx,
                   "height": a.height, "width": a.width}, f, indent=2)
    with open(os.path.join(split_dir, "render_log.json"), "w") as f:
        json.dump({"args": vars(a), "frames": log}, f, indent=1, default=float)
    print(f"render_split: wrote {len(log)} frames to {split_dir}")


if __name__ == "__main__":
    main()
