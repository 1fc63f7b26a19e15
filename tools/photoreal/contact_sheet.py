"""Contact sheet of a photoreal split (runs inside Blender, which decodes the JPEGs): a grid of
rgb frames, each followed by the same frame with the mask (full silhouette, white) and
mask_visib (visible part, green) outlines drawn over it.

  blender -b --factory-startup -noaudio -t 1 -P tools/photoreal/contact_sheet.py -- \
      --split ROOT/SPLIT --out docs/photoreal_contact_sheet.png [--frames 6] [--scale 1.0]
"""
import argparse
import glob
import os
import sys

import bpy
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))  # tools/: pngio
import pngio  # noqa: E402


def load_rgb(path):
    img = bpy.data.images.load(path)
    img.colorspace_settings.name = "Non-Color"
    w, h = img.size
    px = np.empty(w * h * 4, np.float32)
    img.pixels.foreach_get(px)
    bpy.data.images.remove(img)
    return np.flipud(px.reshape(h, w, 4))[:, :, :3]


def outline(mask):
    m = mask > 0
    inner = m.copy()
    inner[1:, :] &= m[:-1, :]
    inner[:-1, :] &= m[1:, :]
    inner[:, 1:] &= m[:, :-1]
    inner[:, :-1] &= m[:, 1:]
    return m & ~inner


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    p = argparse.ArgumentParser()
    p.add_argument("--split", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--frames", type=int, default=6)
    p.add_argument("--cols", type=int, default=4)
    a = p.parse_args(argv)
    tiles = []
    frames = sorted(glob.glob(os.path.join(a.split, "*", "rgb", "*.jpg")))
    step = max(1, len(frames) // a.frames)
    for path in frames[::step][:a.frames]:
        rgb = load_rgb(path)
        scene_dir = os.path.dirname(os.path.dirname(path))
        stem = os.path.splitext(os.path.basename(path))[0]
        over = rgb.copy()
        for mpath in sorted(glob.glob(os.path.join(scene_dir, "mask", stem + "_*.png"))):
            over[outline(pngio.read_png(mpath))] = [1.0, 1.0, 1.0]
            vpath = mpath.replace(os.sep + "mask" + os.sep, os.sep + "mask_visib" + os.sep)
            over[outline(pngio.read_png(vpath))] = [0.1, 1.0, 0.1]
        tiles += [rgb, over]
    h, w, _ = tiles[0].shape
    rows = (len(tiles) + a.cols - 1) // a.cols
    sheet = np.ones((rows * (h + 4), a.cols * (w + 4), 3))
    for k, t in enumerate(tiles):
        r, c = divmod(k, a.cols)
        sheet[r * (h + 4):r * (h + 4) + h, c * (w + 4):c * (w + 4) + w] = t
    pngio.write_png(a.out, np.clip(np.rint(sheet * 255), 0, 255).astype(np.uint8))
    print(f"contact_sheet: {len(tiles) // 2} frames -> {a.out}")


if __name__ == "__main__":
    main()
