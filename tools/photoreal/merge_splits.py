#!/usr/bin/env python3
"""Merges BOP splits of several roots into one root (python3 only; no Blender).

tools/make_photoreal.sh renders one split per seed; a larger test set is several seeds merged:

  merge_splits.py --in out/photoreal --in out/photoreal_s13 --in out/photoreal_s14 \
      --split test_photoreal --out out/photoreal_all

The roots must share their models/ and camera.json byte for byte (else an error names the file).
The scenes of each root are renumbered in order (root 1's scenes first), their folders copied, or
symlinked with --link; test_targets_bop19.json is merged with the new scene ids; render_log.json
keeps each root's log under "merged"; merge.json maps every new scene id to its root and old id.
The result is written under OUT.tmp and renamed to OUT at the end (no partial output); an existing
OUT is refused unless --force.
"""
import argparse
import filecmp
import json
import os
import shutil
import sys


def fail(msg):
    sys.exit(f"merge_splits: error: {msg}")


def scene_ids(split_dir):
    ids = []
    for name in sorted(os.listdir(split_dir)):
        if os.path.isdir(os.path.join(split_dir, name)):
            if not (name.isdigit() and len(name) == 6):
                fail(f"{os.path.join(split_dir, name)}: a scene folder is named by 6 digits")
            ids.append(int(name))
    if not ids:
        fail(f"{split_dir}: no scene folders")
    return ids


def same_tree(a, b):
    """The relative path of the first file that differs between folders a and b, or None."""
    cmp = filecmp.dircmp(a, b)
    for name in cmp.left_only + cmp.right_only + cmp.funny_files:
        return name
    _, mismatch, errors = filecmp.cmpfiles(a, b, cmp.common_files, shallow=False)
    if mismatch or errors:
        return (mismatch + errors)[0]
    for sub in cmp.common_dirs:
        diff = same_tree(os.path.join(a, sub), os.path.join(b, sub))
        if diff is not None:
            return os.path.join(sub, diff)
    return None


def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        fail(f"{path}: {e}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--in", dest="roots", action="append", required=True, help="a BOP root (repeat)")
    ap.add_argument("--split", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--link", action="store_true", help="symlink the scene folders instead of copying")
    ap.add_argument("--force", action="store_true", help="replace an existing OUT")
    a = ap.parse_args()
    if len(a.roots) < 2:
        fail("--in: at least two roots")
    out = os.path.abspath(a.out)
    if os.path.exists(out) and not a.force:
        fail(f"{out} exists (--force replaces it)")
    first = a.roots[0]
    for root in a.roots:
        for need in ("models", "camera.json", a.split, "test_targets_bop19.json"):
            if not os.path.exists(os.path.join(root, need)):
                fail(f"{os.path.join(root, need)}: missing")
    for root in a.roots[1:]:
        diff = same_tree(os.path.join(first, "models"), os.path.join(root, "models"))
        if diff is not None:
            fail(f"{os.path.join(root, 'models', diff)}: differs from {os.path.join(first, 'models', diff)}"
                 " (the roots must share their models)")
        if not filecmp.cmp(os.path.join(first, "camera.json"), os.path.join(root, "camera.json"), shallow=False):
            fail(f"{os.path.join(root, 'camera.json')}: differs from {os.path.join(first, 'camera.json')}")

    tmp = out + ".tmp"
    shutil.rmtree(tmp, ignore_errors=True)
    try:
        os.makedirs(os.path.join(tmp, a.split))
        shutil.copytree(os.path.join(first, "models"), os.path.join(tmp, "models"))
        shutil.copy2(os.path.join(first, "camera.json"), os.path.join(tmp, "camera.json"))
        targets, logs, mapping, new_id = [], [], [], 0
        for root in a.roots:
            split_dir = os.path.join(root, a.split)
            renumber = {}
            for old in scene_ids(split_dir):
                new_id += 1
                renumber[old] = new_id
                src = os.path.abspath(os.path.join(split_dir, f"{old:06d}"))
                dst = os.path.join(tmp, a.split, f"{new_id:06d}")
                if a.link:
                    os.symlink(src, dst)
                else:
                    shutil.copytree(src, dst)
                mapping.append({"scene_id": new_id, "root": os.path.abspath(root), "source_scene_id": old})
            tpath = os.path.join(root, "test_targets_bop19.json")
            for i, t in enumerate(read_json(tpath)):
                if t.get("scene_id") not in renumber:
                    fail(f"{tpath}: record {i}: field scene_id {t.get('scene_id')}: no such scene in {split_dir}")
                targets.append(dict(t, scene_id=renumber[t["scene_id"]]))
            log = os.path.join(split_dir, "render_log.json")
            logs.append({"root": os.path.abspath(root), "log": read_json(log) if os.path.exists(log) else None})
        targets.sort(key=lambda t: (t["scene_id"], t["im_id"], t["obj_id"]))
        with open(os.path.join(tmp, "test_targets_bop19.json"), "w") as f:
            f.write("[\n" + ",\n".join("  " + json.dumps(t, sort_keys=True) for t in targets) + "\n]\n")
        with open(os.path.join(tmp, a.split, "render_log.json"), "w") as f:
            json.dump({"merged": logs}, f, indent=1)
        with open(os.path.join(tmp, "merge.json"), "w") as f:
            json.dump({"split": a.split, "scenes": mapping}, f, indent=1)
        if os.path.exists(out):
            shutil.rmtree(out)
        os.rename(tmp, out)
    except BaseException:  # an error on the way leaves nothing behind
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    n = sum(t["inst_count"] for t in targets)
    print(f"merge_splits: {len(a.roots)} roots -> {out}: {new_id} scenes, {len(targets)} targets, {n} instances")


if __name__ == "__main__":
    main()
