"""Cycles render passes and image IO inside Blender 3.4: the beauty render (Filmic, 16-bit PNG read
back unconverted), the crisp 1-sample geometry passes (depth, object index) and JPEG writing.
Blender's pixel arrays start at the bottom row; every function here returns or takes top-first
numpy images."""
import os

import bpy
import numpy as np


def read_exr(path, h):
    img = bpy.data.images.load(path)
    img.colorspace_settings.name = "Non-Color"
    px = np.empty(len(img.pixels), np.float32)
    img.pixels.foreach_get(px)
    bpy.data.images.remove(img)
    return np.flipud(px.reshape(h, -1, 4))[:, :, 0]  # Blender rows start at the bottom


def render_passes(tmp, tag, h):
    """One 1-sample render without DoF/motion blur (crisp pixel centres): (depth m, index)."""
    sc = bpy.context.scene
    sc.use_nodes = True
    nt = sc.node_tree
    nt.nodes.clear()
    rl = nt.nodes.new("CompositorNodeRLayers")
    out = nt.nodes.new("CompositorNodeOutputFile")
    out.base_path = tmp
    out.format.file_format, out.format.color_depth = "OPEN_EXR", "32"
    out.file_slots.clear()
    out.file_slots.new(f"{tag}_depth_")
    out.file_slots.new(f"{tag}_index_")
    nt.links.new(rl.outputs["Depth"], out.inputs[0])
    nt.links.new(rl.outputs["IndexOB"], out.inputs[1])
    comp = nt.nodes.new("CompositorNodeComposite")
    nt.links.new(rl.outputs["Image"], comp.inputs["Image"])
    bpy.ops.render.render(write_still=False)
    depth = read_exr(os.path.join(tmp, f"{tag}_depth_0001.exr"), h)
    index = read_exr(os.path.join(tmp, f"{tag}_index_0001.exr"), h)
    return depth, np.rint(index).astype(np.int32)


def pass_settings(enable_beauty, a=None, frng=None):
    """Switches between the beauty render and the crisp 1-sample geometry passes."""
    sc = bpy.context.scene
    vl = sc.view_layers[0]
    if enable_beauty:
        sc.use_nodes = False
        sc.cycles.samples, sc.cycles.use_adaptive_sampling = a.samples, True
        sc.cycles.filter_width, sc.cycles.max_bounces = 1.5, 6
        sc.cycles.seed = int(frng.integers(2 ** 31))
        vl.material_override = None
    else:
        sc.cycles.samples, sc.cycles.use_adaptive_sampling = 1, False
        sc.cycles.filter_width, sc.cycles.max_bounces = 0.01, 0
        sc.cycles.seed = 0
        sc.render.use_motion_blur = False
        sc.camera.data.dof.use_dof = False
        if "flat" not in bpy.data.materials:
            bpy.data.materials.new("flat")
        vl.material_override = bpy.data.materials["flat"]


def render_beauty(tmp, a, frng):
    sc = bpy.context.scene
    sc.render.image_settings.file_format = "PNG"
    sc.render.image_settings.color_mode, sc.render.image_settings.color_depth = "RGB", "16"
    sc.render.filepath = os.path.join(tmp, "beauty.png")
    bpy.ops.render.render(write_still=True)
    img = bpy.data.images.load(sc.render.filepath)
    img.colorspace_settings.name = "Non-Color"  # the stored Filmic values, unconverted
    px = np.empty(len(img.pixels), np.float32)
    img.pixels.foreach_get(px)
    bpy.data.images.remove(img)
    return np.flipud(px.reshape(a.height, a.width, 4))[:, :, :3].astype(np.float64)


def save_jpeg(path, rgb8, quality):
    h, w, _ = rgb8.shape
    img = bpy.data.images.new("jpeg_out", w, h)
    rgba = np.ones((h, w, 4), np.float32)
    rgba[:, :, :3] = np.flipud(rgb8) / 255.0
    img.pixels.foreach_set(rgba.ravel())
    img.filepath_raw, img.file_format = path, "JPEG"
    img.save(quality=quality)
    bpy.data.images.remove(img)
