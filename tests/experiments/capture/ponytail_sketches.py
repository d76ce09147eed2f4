#!/usr/bin/env python3
"""Ponytail curves "drawn" on a back photo of a groom: every Nth truth strand whose root faces the
camera, projected into a pinhole camera behind the head, written as example strokes
(hairdig-strokes) with the camera (hairdig-cameras). Stands in for a TD tracing the ponytail's
flow on a rendered photo (issue 27 item 5). Usage:
  ponytail_sketches.py TRUTH.hair OUT_DIR [--strokes 12] [--size 800]"""
import argparse, json, math, struct, sys
import numpy as np

def read_hair(path):
    b = open(path, 'rb').read()
    if b[:4] != b'HAIR':
        sys.exit(f"{path}: not a .hair file")
    ns, npts, flags, dseg = struct.unpack_from('<IIII', b, 4)
    off = 128
    seg = np.frombuffer(b, '<u2', ns, off) if flags & 1 else np.full(ns, dseg)
    off += 2 * ns if flags & 1 else 0
    pts = np.frombuffer(b, '<f4', 3 * npts, off).reshape(npts, 3)
    out, o = [], 0
    for s in seg:
        out.append(pts[o:o + s + 1]); o += s + 1
    return out

ap = argparse.ArgumentParser()
ap.add_argument('truth'); ap.add_argument('out')
ap.add_argument('--strokes', type=int, default=12); ap.add_argument('--size', type=int, default=800)
a = ap.parse_args()
strands = read_hair(a.truth)
allp = np.concatenate(strands)
lo, hi = allp.min(0), allp.max(0)
centre = (lo + hi) / 2
# Camera behind the hair (-z), looking at the hair's centre, framing its height.
fov = math.radians(40)
dist = 1.3 * max(hi[1] - lo[1], hi[0] - lo[0]) / (2 * math.tan(fov / 2)) + (hi[2] - lo[2])
eye = centre - np.array([0, 0, dist])
fwd = (centre - eye) / np.linalg.norm(centre - eye)
up = np.array([0, 1.0, 0])
right = np.cross(fwd, up); right /= np.linalg.norm(right)
down = np.cross(fwd, right)
R = np.stack([right, down, fwd])   # camera x right, y down, z forward (OpenCV)
t = -R @ eye
f = a.size / (2 * math.tan(fov / 2))
cam = {"width": a.size, "height": a.size, "fx": f, "fy": f, "cx": a.size / 2, "cy": a.size / 2,
       "R": R.flatten().tolist(), "t": t.tolist()}
json.dump({"format": "hairdig-cameras", "version": 1, "cameras": [cam]}, open(f"{a.out}/sketch_camera.json", "w"))
# The longest strands rooted on the back half: the ponytail's flow.
back = [s for s in strands if len(s) >= 2 and s[0][2] < centre[2]]
back.sort(key=lambda s: -np.linalg.norm(np.diff(s, axis=0), axis=1).sum())
chosen = back[:max(1, len(back) // 4)][::max(1, len(back) // 4 // a.strokes)][:a.strokes]
strokes = []
for s in chosen:
    c = (R @ s.T.astype(float)).T + t
    px = [[float(f * x / z + a.size / 2), float(f * y / z + a.size / 2)] for x, y, z in c if z > 1]
    if len(px) >= 2:
        strokes.append({"kind": "example", "photo": 0, "points": px})
json.dump({"format": "hairdig-strokes", "version": 1, "image_width": a.size, "image_height": a.size,
           "strokes": strokes}, open(f"{a.out}/sketch_strokes.json", "w"))
print(f"{len(strokes)} strokes from {len(back)} back strands -> {a.out}/sketch_strokes.json, sketch_camera.json")
