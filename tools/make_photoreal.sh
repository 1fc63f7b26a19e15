#!/usr/bin/env bash
# Renders ppc's photorealistic BOP test split with Blender Cycles (tools/photoreal/, docs/photoreal.md):
# objects 1-5 and the procedural objects 100-102 on procedural rooms, PBR materials, area lights and
# sky/gradient worlds, occluders, depth of field, motion blur, camera noise and a tone curve.
#   tools/make_photoreal.sh            the full split: 10 scenes x 6 views, 640x480, 24 spp, seed 12,
#                                      under out/photoreal/ (gitignored)
#   tools/make_photoreal.sh --small    the shipped test split (tests/photoreal/data): 2 scenes x 4
#                                      views of 4-5 objects, 320x240, 24 spp, seed 7
# Options: --out ROOT, --seed N, --scenes N, --frames N, --width W, --height H, --samples S, --force
# (replace an existing split). Blender runs with one thread at nice 19; the split is then checked with
# tools/photoreal/check_split.py. Same seed, same scene_gt.json and (on one thread) the same pixels.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out=$root/out/photoreal seed=12 scenes=10 frames=6 width=640 height=480 samples=24 per_scene=3,5 force=0
split=test_photoreal
while [[ $# -gt 0 ]]; do
  case $1 in
    --small) out=$root/tests/photoreal/data seed=7 scenes=2 frames=4 width=320 height=240 samples=24 per_scene=4,5 ;;
    --out) out=$2; shift ;;
    --seed) seed=$2; shift ;;
    --scenes) scenes=$2; shift ;;
    --frames) frames=$2; shift ;;
    --width) width=$2; shift ;;
    --height) height=$2; shift ;;
    --samples) samples=$2; shift ;;
    --force) force=1 ;;
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    *) echo "make_photoreal: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
  shift
done
if ! command -v blender >/dev/null 2>&1; then
  echo "make_photoreal: blender not found. Install Debian's Blender 3.4 with" >&2
  echo "  bash tools/install_deps.sh --with-blender   (or: sudo apt-get install -y --no-install-recommends blender)" >&2
  exit 1
fi
if [[ -d $out/$split ]]; then
  if [[ $force != 1 ]]; then echo "make_photoreal: $out/$split exists; pass --force to replace it" >&2; exit 1; fi
  rm -rf "${out:?}/$split"
fi
python=/usr/bin/python3
mkdir -p "$out"
"$python" "$root/tools/photoreal/make_objects.py" --out "$out/models" >/dev/null
start=$(date +%s)
nice -n 19 blender -b --factory-startup -noaudio -t 1 -P "$root/tools/photoreal/render_split.py" -- \
  --dataset "$out" --split "$split" --objects 1,2,3,4,5,100,101,102 --scenes "$scenes" \
  --frames "$frames" --per-scene "$per_scene" --width "$width" --height "$height" --samples "$samples" --seed "$seed" \
  | grep --line-buffered '^render_split' || { echo "make_photoreal: blender failed" >&2; exit 1; }
elapsed=$(( $(date +%s) - start ))
echo "make_photoreal: $(( scenes * frames )) frames in ${elapsed} s ($(( elapsed / (scenes * frames) )) s/frame)"
"$python" "$root/tools/photoreal/check_split.py" --dataset "$out" --split "$split"
