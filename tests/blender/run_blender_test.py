#!/usr/bin/env python3
# Blender as a real client of hairdig's outputs (issue 28, items 2 and 5). Generates small inputs
# with the hairdig binary (the demo's head.obj and strands, .data and .obj conversions, a volume,
# polystrips), derives the expected counts and bounds from hairdig's own text outputs (the .obj
# polylines, head.obj and the strips .obj, read here independently of the add-on), writes an
# Alembic copy of the strands with tests/blender/abc_writer.py, and runs blender_check.py in a
# headless Blender. Exit 77 (skipped) only when no blender is installed.
# Usage: run_blender_test.py --hairdig BIN --source SRC --work DIR [--blender BLENDER] [--strands N]
import sys
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
import argparse
import json
import os
import shutil
import subprocess
import time

ap = argparse.ArgumentParser()
ap.add_argument("--hairdig", required=True)
ap.add_argument("--source", required=True)
ap.add_argument("--work", required=True)
ap.add_argument("--blender", default=shutil.which("blender"))
ap.add_argument("--strands", type=int, default=2000)
a = ap.parse_args()

if a.blender and not os.path.isabs(a.blender):
    a.blender = shutil.which(a.blender)
if not a.blender or not os.path.exists(a.blender):
    print("SKIPPED: blender is not installed (Debian 12: apt-get install blender; .ci/setup installs it)")
    sys.exit(77)

t_start = time.time()
here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
import abc_writer  # noqa: E402

work = os.path.abspath(a.work)
shutil.rmtree(work, ignore_errors=True)
demo = os.path.join(work, "demo")
os.makedirs(demo)


def run(*cmd):
    t0 = time.time()
    p = subprocess.run([a.hairdig, "--quiet", *cmd], capture_output=True, text=True)
    if p.returncode != 0:
        print("FAIL: hairdig %s exited %d\n%s%s" % (" ".join(cmd), p.returncode, p.stdout, p.stderr))
        sys.exit(1)
    return time.time() - t0


timings = {}
# The demo's head and strands: its synthesis part only (no chapter runs).
timings["demo"] = run("demo", "--out", demo, "--strands", str(a.strands), "--cases", "none")
hair = os.path.join(demo, "truth.hair")
timings["convert"] = run("convert", hair, os.path.join(demo, "truth.obj"))
run("convert", hair, os.path.join(demo, "truth.data"))
timings["volume"] = run("volume", "--in", hair, "--out", os.path.join(work, "hair.vdb"))
strips = os.path.join(work, "strips.obj")
# With the scalp-coverage patching (the patched strips are what a TD imports).
timings["polystrips"] = run("polystrips", "--in", hair, "--out", strips)


def read_obj(path):
    """v, vt, f and l records of an OBJ file, and the units comment hairdig writes."""
    v, vt, faces, lines = [], 0, 0, []
    for line in open(path):
        w = line.split()
        if not w:
            continue
        if w[0] == "v":
            v.append([float(x) for x in w[1:4]])
        elif w[0] == "vt":
            vt += 1
        elif w[0] == "f":
            faces += 1
        elif w[0] == "l":
            lines.append([int(x.split("/")[0]) for x in w[1:]])
    return v, vt, faces, lines


def box(points):
    return [min(p[k] for p in points) for k in range(3)], [max(p[k] for p in points) for k in range(3)]


sv, _, _, sl = read_obj(os.path.join(demo, "truth.obj"))
curves = [c for c in sl if len(c) >= 2]
used = [sv[i - 1] for c in curves for i in c]
slo, shi = box(used)
hv, _, hf, _ = read_obj(os.path.join(demo, "head.obj"))
hlo, hhi = box(hv)
tv, tvt, tf, _ = read_obj(strips)
tlo, thi = box(tv)
# Alembic: the same strands in millimetres, recorded as such, 0.07 mm wide.
abc = os.path.join(work, "abc", "truth.abc")
os.makedirs(os.path.dirname(abc))
abc_writer.write_curves(abc, [len(c) for c in curves], [x for c in curves for i in c for x in sv[i - 1]],
                        [0.07] * len(used), {"_ai_Description": "hairdig units=mm"})
# The same strands as a foreign archive without recorded units, in centimetres (Maya's default):
# both readers take such files as cm, so it must land at the same size.
abc_foreign = os.path.join(work, "abc_foreign", "truth.abc")
os.makedirs(os.path.dirname(abc_foreign))
abc_writer.write_curves(abc_foreign, [len(c) for c in curves],
                        [x / 10.0 for c in curves for i in c for x in sv[i - 1]], [0.007] * len(used),
                        {"_ai_Application": "Maya"})
# hairdig's own Alembic writer: centimetres y up (Unreal, Maya) and metres z up (Blender's frame).
abc_cm = os.path.join(work, "abc_cm", "truth.abc")
abc_mz = os.path.join(work, "abc_mz", "truth.abc")
for path, extra in ((abc_cm, ["--out-units", "cm"]), (abc_mz, ["--out-units", "m", "--out-up", "z"])):
    os.makedirs(os.path.dirname(path))
    timings["convert_" + os.path.basename(os.path.dirname(path))] = run("convert", hair, path, *extra)
# The C++ reader reads the tests' writer's archives (AbcCoreOgawa version 0, as the official
# files) and the foreign one as cm: back to the .hair's millimetres.
run("convert", abc, os.path.join(work, "abc", "back.obj"))
run("convert", abc_foreign, os.path.join(work, "abc_foreign", "back.obj"), "--out-units", "mm")
for back in (os.path.join(work, "abc", "back.obj"), os.path.join(work, "abc_foreign", "back.obj")):
    bv, _, _, bl = read_obj(back)
    blo, bhi = box([bv[i - 1] for c in bl if len(c) >= 2 for i in c])
    if max(abs(x - y) for x, y in zip(blo + bhi, slo + shi)) > 1e-3:
        print("FAIL: %s: bounds %s..%s mm, expected %s..%s" % (back, blo, bhi, slo, shi))
        sys.exit(1)

expected = {
    "addon": os.path.join(os.path.abspath(a.source), "resources", "blender", "hairdig_import.py"),
    "strands_hair": hair,
    "strands_data": os.path.join(demo, "truth.data"),
    "strands_abc": abc,
    "strands_abc_cm": abc_cm,
    "strands_abc_mz": abc_mz,
    "strands_abc_foreign": abc_foreign,
    "strands": len(curves),
    "points": len(used),
    "strands_lo_mm": slo, "strands_hi_mm": shi,
    "radius_m": 0.035e-3,
    "head_lo_mm": hlo, "head_hi_mm": hhi, "head_vertices": len(hv), "head_faces": hf,
    "strips": strips, "strips_faces": tf, "strips_vertices": len(tv), "strips_uvs": tvt,
    "strips_lo": tlo, "strips_hi": thi,
    "vdb": os.path.join(work, "hair.vdb"),
    "abc_mesh": os.path.join(os.path.abspath(a.source), "tests", "data", "alembic", "cube.abc"),
}
exp_path = os.path.join(work, "expected.json")
json.dump(expected, open(exp_path, "w"), indent=1)
timings["inputs"] = round(time.time() - t_start, 2)

env = dict(os.environ)
# Keep the add-on install and Blender's config inside the work folder, not in $HOME.
env["BLENDER_USER_SCRIPTS"] = os.path.join(work, "blender-scripts")
env["BLENDER_USER_CONFIG"] = os.path.join(work, "blender-config")
t0 = time.time()
p = subprocess.run([a.blender, "-b", "--factory-startup", "-noaudio", "--python-exit-code", "1",
                    "--python", os.path.join(here, "blender_check.py"), "--", exp_path],
                   capture_output=True, text=True, env=env, timeout=600)
timings["blender"] = round(time.time() - t0, 2)
out = p.stdout + p.stderr
res_path = os.path.join(work, "results.json")
results = json.load(open(res_path)) if os.path.exists(res_path) else {}
if p.returncode != 0 or not results or results.get("failures"):
    print(out[-6000:])
    print("FAIL: blender exited %d; failed checks: %s" % (p.returncode, results.get("failures")))
    sys.exit(1)
if "Traceback" in out:
    print(out[-6000:])
    print("FAIL: a Python traceback in Blender's output")
    sys.exit(1)
timings["total"] = round(time.time() - t_start, 2)
print("inputs: %d strands, %d points; head %d vertices; strips %d faces; blender object type %s"
      % (len(curves), len(used), len(hv), tf, results.get("strands_type")))
print("render:", json.dumps(results.get("render")), "image:", os.path.join(work, "render.png"))
print("timings (s):", json.dumps(timings), "in blender:", json.dumps(results.get("timings")))
print("blender test: %d checks passed" % len(results["checks"]))
if timings["total"] > 120:
    print("FAIL: the Blender test took %.0f s (budget 120 s)" % timings["total"])
    sys.exit(1)
