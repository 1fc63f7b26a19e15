#!/usr/bin/env python3
"""Recall (5cm/5deg and reproj-5px, plain and symmetry-aware -s) of a BOP results CSV against a
BOP split, in pure Python (no numpy): used to report the oracle figures of `ppc_eval refine
--critics oracle` (issue 6) before `ppc_eval score` exists.
Usage: oracle_recall.py DATASET SPLIT RESULTS.csv"""
import csv, json, math, os, struct, sys

def read_ply_vertices(path, max_points=500):
    with open(path, 'rb') as f:
        header, props, n = [], [], 0
        while True:
            line = f.readline().decode('ascii').strip()
            header.append(line)
            if line.startswith('element vertex'): n = int(line.split()[2]); cur = 'v'
            elif line.startswith('element'): cur = 'other'
            elif line.startswith('property') and cur == 'v': props.append(line.split()[1])
            if line == 'end_header': break
        fmt = {'float': 'f', 'float32': 'f', 'double': 'd', 'uchar': 'B', 'uint8': 'B', 'int': 'i', 'uint': 'I', 'short': 'h', 'ushort': 'H'}
        rec = '<' + ''.join(fmt[p] for p in props)
        size = struct.calcsize(rec)
        data = f.read(size * n)
    pts = [struct.unpack_from(rec, data, i * size)[:3] for i in range(n)]
    step = max(1, n // max_points)
    return pts[::step]

def mat(r): return [[r[0], r[1], r[2]], [r[3], r[4], r[5]], [r[6], r[7], r[8]]]
def mul(a, p): return [sum(a[i][j] * p[j] for j in range(3)) for i in range(3)]
def angle_deg(ra, rb):
    tr = sum(ra[i][j] * rb[i][j] for i in range(3) for j in range(3))
    return math.degrees(math.acos(max(-1.0, min(1.0, (tr - 1) / 2))))

def reproj(k, pts, re, te, rg, tg):
    s = 0.0
    for p in pts:
        a = [x + y for x, y in zip(mul(re, p), te)]; b = [x + y for x, y in zip(mul(rg, p), tg)]
        ua = (k[0] * a[0] / a[2] + k[2], k[4] * a[1] / a[2] + k[5])
        ub = (k[0] * b[0] / b[2] + k[2], k[4] * b[1] / b[2] + k[5])
        s += math.hypot(ua[0] - ub[0], ua[1] - ub[1])
    return s / len(pts)

def main(root, split, results):
    info = json.load(open(os.path.join(root, 'models', 'models_info.json')))
    models = {}
    rows = list(csv.DictReader(open(results)))
    tot = {'cm5_deg5': 0, 'reproj_5px': 0, 'cm5_deg5_s': 0, 'reproj_s_5px': 0}
    for r in rows:
        sid, im, obj = int(r['scene_id']), int(r['im_id']), int(r['obj_id'])
        if obj not in models: models[obj] = read_ply_vertices(os.path.join(root, 'models', 'obj_%06d.ply' % obj))
        scene = os.path.join(root, split, '%06d' % sid)
        gt_all = json.load(open(os.path.join(scene, 'scene_gt.json')))[str(im)]
        k = json.load(open(os.path.join(scene, 'scene_camera.json')))[str(im)]['cam_K']
        re = mat([float(x) for x in r['R'].split()]); te = [float(x) for x in r['t'].split()]
        gts = [g for g in gt_all if g['obj_id'] == obj]
        g = min(gts, key=lambda g: sum((a - b) ** 2 for a, b in zip(g['cam_t_m2c'], te)))
        rg, tg = mat(g['cam_R_m2c']), g['cam_t_m2c']
        syms = [[[1, 0, 0], [0, 1, 0], [0, 0, 1]], [0, 0, 0]]
        sym_list = [syms] + [[mat([s[0], s[1], s[2], s[4], s[5], s[6], s[8], s[9], s[10]]), [s[3], s[7], s[11]]]
                             for s in info[str(obj)].get('symmetries_discrete', [])]
        best_cm, best_px = False, 1e9
        for i, (rs, ts) in enumerate(sym_list):
            rgs = [[sum(rg[a][c] * rs[c][b] for c in range(3)) for b in range(3)] for a in range(3)]
            tgs = [x + y for x, y in zip(mul(rg, ts), tg)]
            cm = angle_deg(re, rgs) <= 5 and math.dist(te, tgs) <= 50
            px = reproj(k, models[obj], re, te, rgs, tgs)
            if i == 0: tot['cm5_deg5'] += cm; tot['reproj_5px'] += px < 5
            best_cm = best_cm or cm; best_px = min(best_px, px)
        tot['cm5_deg5_s'] += best_cm; tot['reproj_s_5px'] += best_px < 5
    print(json.dumps({k: round(100.0 * v / len(rows), 2) for k, v in tot.items()} | {'instances': len(rows)}))

if __name__ == '__main__':
    main(*sys.argv[1:4])
