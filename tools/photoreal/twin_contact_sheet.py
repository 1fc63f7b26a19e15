#!/usr/bin/python3
"""Side-by-side contact sheet of a BOP split and its Phong twin (ppc_datagen --like): views 0 and 2
of scenes 1 and 2, the source left, the twin right, each with its own scene_gt_info bbox_obj boxes
(green). Needs Debian's python3-pil (JPEG decoding); drew docs/photoreal_phong_twin.jpg:
    /usr/bin/python3 tools/photoreal/twin_contact_sheet.py DATASET test_photoreal test_photoreal_phong OUT.jpg
"""
import glob
import json
import sys
from PIL import Image, ImageDraw
ds, a, b, out = sys.argv[1:5]
rows = []
for scene in ("000001", "000002"):
    for im in (0, 2):
        row = []
        for split in (a, b):
            p = glob.glob(f"{ds}/{split}/{scene}/rgb/{im:06d}.*")[0]
            img = Image.open(p).convert("RGB")
            d = ImageDraw.Draw(img)
            info = json.load(open(f"{ds}/{split}/{scene}/scene_gt_info.json"))[str(im)]
            for g in info:
                x, y, w, h = g["bbox_obj"]
                d.rectangle([x, y, x + w, y + h], outline=(0, 255, 0))
            row.append(img)
        rows.append(row)
W, H = rows[0][0].size
sheet = Image.new("RGB", (2 * W, len(rows) * H))
for r, row in enumerate(rows):
    for c, img in enumerate(row):
        sheet.paste(img, (c * W, r * H))
sheet.save(out, quality=85)
