# Runs inside a headless Blender (blender -b --factory-startup -noaudio --python-exit-code 1
# --python blender_check.py -- expected.json). run_blender_test.py prepares the inputs with the
# hairdig binary and writes expected.json with what an independent reading of them (hairdig's
# text outputs: .obj polylines, head.obj, strips .obj) says. This script installs and enables the
# add-on, imports every strand format and the head, the polystrips mesh and the volume, checks
# counts and bounds in Blender's frame (metres, z up, face toward -y), renders one small Cycles
# CPU image and checks it (not black, hair on the head, background around it). Exit code 1 on
# any failed check; results.json beside expected.json holds the measurements.
import array
import json
import os
import sys
import time

import math

import bpy
import mathutils
from bpy_extras.object_utils import world_to_camera_view

args = sys.argv[sys.argv.index("--") + 1:]
exp = json.load(open(args[0]))
work = os.path.dirname(os.path.abspath(args[0]))
results = {"checks": [], "failures": []}
t_start = time.time()


def check(cond, what):
    results["checks"].append(what)
    if not cond:
        results["failures"].append(what)
        print("FAIL:", what, flush=True)


def near(a, b, tol):
    return all(abs(x - y) <= tol for x, y in zip(a, b))


def to_blender_box(lo, hi, scale):
    """The Blender-frame box of a hairdig-frame (y up, face +z) box: (x, y, z) -> s * (x, -z, y)."""
    return ([scale * lo[0], -scale * hi[2], scale * lo[1]], [scale * hi[0], -scale * lo[2], scale * hi[1]])


def floats(n):
    return array.array("f", bytes(4 * n))


def box3(flat):
    """(lo, hi) of flat x y z values."""
    return ([min(flat[k::3]) for k in range(3)], [max(flat[k::3]) for k in range(3)])


def clear_scene():
    for o in list(bpy.data.objects):
        bpy.data.objects.remove(o, do_unlink=True)


# ---- the add-on, installed and enabled as a user would ----
bpy.ops.preferences.addon_install(filepath=exp["addon"], overwrite=True)
bpy.ops.preferences.addon_enable(module="hairdig_import")
check(hasattr(bpy.ops.import_curves, "hairdig"), "the add-on registers bpy.ops.import_curves.hairdig")
check(any(getattr(f, "__name__", "") == "_menu" for f in bpy.types.TOPBAR_MT_file_import._dyn_ui_initialize()),
      "File > Import lists hairdig strands")
addon = sys.modules["hairdig_import"]


def strand_object_stats(obj):
    """(curves, points, lo, hi, radii) of a hair curves or legacy curve object (object space = world)."""
    if obj.type == "CURVES":
        c = obj.data
        n = len(c.points)
        pos = floats(3 * n)
        c.position_data.foreach_get("vector", pos)
        r = floats(n)
        c.attributes["radius"].data.foreach_get("value", r)
        lo, hi = box3(pos)
        return len(c.curves), n, lo, hi, list(r)
    cu = obj.data
    pos, rad = array.array("f"), []
    for sp in cu.splines:
        co = floats(4 * len(sp.points))
        sp.points.foreach_get("co", co)
        for k in range(len(sp.points)):
            pos.extend(co[4 * k:4 * k + 3])
        r = floats(len(sp.points))
        sp.points.foreach_get("radius", r)
        rad.extend(x * cu.bevel_depth for x in r)
    lo, hi = box3(pos)
    return len(cu.splines), len(pos) // 3, lo, hi, rad


def mesh_box(obj):
    """(lo, hi, world positions as [x, y, z] lists) of a mesh object."""
    m = obj.data
    co = floats(3 * len(m.vertices))
    m.vertices.foreach_get("co", co)
    mw = obj.matrix_world
    pts = [list(mw @ mathutils.Vector(co[3 * i:3 * i + 3])) for i in range(len(m.vertices))]
    flat = [x for p in pts for x in p]
    lo, hi = box3(flat)
    return lo, hi, pts


# ---- strands: .hair (with head.obj beside it), .data, .abc ----
elo, ehi = to_blender_box(exp["strands_lo_mm"], exp["strands_hi_mm"], 0.001)
timings = {}
for key in ("hair", "data", "abc", "abc_cm", "abc_mz", "abc_foreign"):
    clear_scene()
    path = exp["strands_" + key]
    t0 = time.time()
    res = bpy.ops.import_curves.hairdig(filepath=path)
    timings["import_" + key] = round(time.time() - t0, 3)
    check(res == {"FINISHED"}, "%s: import finished (%s)" % (key, res))
    objs = [o for o in bpy.data.objects if o.type in ("CURVES", "CURVE")]
    check(len(objs) == 1, "%s: one strands object (%d)" % (key, len(objs)))
    if not objs:
        continue
    obj = objs[0]
    results["strands_type"] = obj.type
    curves, points, lo, hi, radii = strand_object_stats(obj)
    results["%s_counts" % key] = [curves, points]
    check(curves == exp["strands"], "%s: %d curves, expected %d" % (key, curves, exp["strands"]))
    check(points == exp["points"], "%s: %d points, expected %d" % (key, points, exp["points"]))
    check(near(lo, elo, 2e-6) and near(hi, ehi, 2e-6),
          "%s: bounds %s..%s m, expected %s..%s" % (key, list(lo), list(hi), elo, ehi))
    if key == "hair":
        # hairdig writes 0.07 mm thick strands: radius 0.035 mm.
        check(all(abs(x - exp["radius_m"]) <= 1e-4 * exp["radius_m"] for x in radii),
              "hair: radii %g..%g m, expected %g" % (min(radii), max(radii), exp["radius_m"]))
        heads = [o for o in bpy.data.objects if o.type == "MESH"]
        check(len(heads) == 1, "hair: head.obj beside the strands imported (%d meshes)" % len(heads))
        if heads:
            hlo, hhi, hco = mesh_box(heads[0])
            eh = to_blender_box(exp["head_lo_mm"], exp["head_hi_mm"], 0.001)
            check(near(hlo, eh[0], 2e-6) and near(hhi, eh[1], 2e-6),
                  "head: bounds %s..%s m, expected %s..%s" % (list(hlo), list(hhi), eh[0], eh[1]))
            check(len(heads[0].data.vertices) == exp["head_vertices"], "head: %d vertices, expected %d"
                  % (len(heads[0].data.vertices), exp["head_vertices"]))
            check(len(heads[0].data.polygons) == exp["head_faces"], "head: %d faces, expected %d"
                  % (len(heads[0].data.polygons), exp["head_faces"]))
            # Face toward -y: the point furthest forward (the nose) has the smallest y, and the
            # head is centred in x; z is up: hair sits above the head's centre.
            nose = min(hco, key=lambda p: p[1])
            check(abs(nose[0]) < 0.02 and nose[2] > hlo[2] + 0.3 * (hhi[2] - hlo[2]),
                  "head: the nose %s is the most -y point, centred and above the chin" % list(nose))
            check(hi[2] > hhi[2] - 0.02 and lo[1] < hhi[1], "hair: above the head's top and in front of its back")
    if key == "data":
        check(obj["hairdig_units"] == "m", "data: read as metres")
    if key == "abc":
        check(obj["hairdig_units"] == "mm", "abc: units recorded in the archive honoured")
    if key in ("abc_cm", "abc_mz", "abc_foreign"):
        # hairdig's cm / m-z-up archives (recorded) and a foreign one without units (cm): all at
        # the .hair's size and place (the bounds check above), with the recorded frame reported.
        want = {"abc_cm": "cm", "abc_mz": "m", "abc_foreign": "cm"}[key]
        check(obj["hairdig_units"] == want, "%s: read as %s (%s)" % (key, want, obj["hairdig_units"]))
results["timings"] = timings

# The poly-spline alternative: a curve object beveled by each point's radius, no head.
clear_scene()
res = bpy.ops.import_curves.hairdig(filepath=exp["strands_hair"], curve_type="POLY", import_head=False)
objs = list(bpy.data.objects)
check(res == {"FINISHED"} and len(objs) == 1 and objs[0].type == "CURVE", "poly: one curve object, no head")
if objs and objs[0].type == "CURVE":
    curves, points, lo, hi, radii = strand_object_stats(objs[0])
    check(curves == exp["strands"] and points == exp["points"], "poly: %d curves, %d points" % (curves, points))
    check(near(lo, elo, 2e-6) and near(hi, ehi, 2e-6), "poly: bounds %s..%s m" % (lo, hi))
    check(all(abs(x - exp["radius_m"]) <= 1e-4 * exp["radius_m"] for x in radii), "poly: beveled by the radii")

# ---- bad input: a Blender error naming the file, no traceback ----
clear_scene()
bad = os.path.join(work, "bad.hair")
with open(bad, "wb") as f:
    f.write(b"HAIR" + b"\0" * 20)
try:
    r = bpy.ops.import_curves.hairdig(filepath=bad)
    check(False, "a truncated .hair is refused (returned %s)" % r)
except RuntimeError as e:
    msg = str(e)
    check("bad.hair" in msg and "truncated" in msg and "Traceback" not in msg,
          "a truncated .hair gives an error naming the file: %r" % msg)
check(not [o for o in bpy.data.objects], "nothing half-imported from a bad file")
try:
    r = bpy.ops.import_curves.hairdig(filepath=exp["abc_mesh"])
    check(False, "an Alembic mesh is refused (returned %s)" % r)
except RuntimeError as e:
    msg = str(e)
    check("cube.abc" in msg and "no AbcGeom_Curve_v2" in msg and "AbcGeom_PolyMesh_v1" in msg,
          "an Alembic file without curves gives an error naming the file and its schemas: %r" % msg)
check(not [o for o in bpy.data.objects], "nothing imported from an Alembic mesh")

# ---- polystrips .obj: faces, UVs, bounds ----
clear_scene()
bpy.ops.wm.obj_import(filepath=exp["strips"], forward_axis="Y", up_axis="Z")
meshes = [o for o in bpy.data.objects if o.type == "MESH"]
check(len(meshes) >= 1, "strips: imported %d mesh objects" % len(meshes))
if meshes:
    faces = sum(len(o.data.polygons) for o in meshes)
    verts = sum(len(o.data.vertices) for o in meshes)
    results["strips"] = {"faces": faces, "vertices": verts}
    check(faces == exp["strips_faces"], "strips: %d faces, expected %d" % (faces, exp["strips_faces"]))
    check(verts == exp["strips_vertices"], "strips: %d vertices, expected %d" % (verts, exp["strips_vertices"]))
    uv_ok = all(len(o.data.uv_layers) >= 1 for o in meshes)
    check(uv_ok, "strips: every mesh has a UV map")
    if uv_ok:
        uv = array.array("f")
        for o in meshes:
            layer = o.data.uv_layers[0].data
            part = floats(2 * len(layer))
            layer.foreach_get("uv", part)
            uv.extend(part)
        loops = sum(len(o.data.loops) for o in meshes)
        check(len(uv) == 2 * loops, "strips: a UV per face corner (%d for %d)" % (len(uv) // 2, loops))
        check(all(math.isfinite(x) for x in uv) and min(uv) >= -1e-6 and max(uv) <= 1 + 1e-6,
              "strips: UVs in [0, 1] (%g..%g)" % (min(uv), max(uv)))
        check(len({(round(uv[i], 5), round(uv[i + 1], 5)) for i in range(0, len(uv), 2)}) > 4,
              "strips: UVs are not all the same")
    boxes = [mesh_box(o) for o in meshes]
    lo = [min(b[0][k] for b in boxes) for k in range(3)]
    hi = [max(b[1][k] for b in boxes) for k in range(3)]
    check(near(lo, exp["strips_lo"], 1e-3) and near(hi, exp["strips_hi"], 1e-3) and all(map(math.isfinite, lo + hi)),
          "strips: bounds %s..%s, expected %s..%s (file units)" % (lo, hi, exp["strips_lo"], exp["strips_hi"]))
    check(max(abs(x) for x in lo + hi) < 1000.0, "strips: within 1 m of the head (mm)")

# ---- the volume: occupancy and flow grids ----
clear_scene()
vdb = exp["vdb"]
bpy.ops.object.volume_import(filepath=vdb, directory=os.path.dirname(vdb), files=[{"name": os.path.basename(vdb)}])
vols = [o for o in bpy.data.objects if o.type == "VOLUME"]
check(len(vols) == 1, "vdb: one volume object (%d)" % len(vols))
if vols:
    grids = vols[0].data.grids
    check(grids.load(), "vdb: grids load (%s)" % grids.error_message)
    names = {g.name: g.data_type for g in grids}
    results["vdb_grids"] = names
    check(names.get("occupancy") == "FLOAT", "vdb: occupancy float grid (%s)" % names)
    check(names.get("flow") == "VECTOR_FLOAT", "vdb: flow vector grid (%s)" % names)

# ---- render: the .hair strands on the head, front view, Cycles CPU ----
clear_scene()
bpy.ops.import_curves.hairdig(filepath=exp["strands_hair"])
hair = [o for o in bpy.data.objects if o.type in ("CURVES", "CURVE")][0]
head = [o for o in bpy.data.objects if o.type == "MESH"][0]
# At 160 pixels a real 0.07 mm strand covers a fiftieth of a pixel; for a readable test image the
# rendered strands are made 25 times thicker (the import itself was checked with the real radii).
if hair.type == "CURVES":
    r = hair.data.attributes["radius"].data
    v = floats(len(r))
    r.foreach_get("value", v)
    r.foreach_set("value", array.array("f", (25 * x for x in v)))
else:
    hair.data.bevel_depth *= 25


def material(name, rgb):
    m = bpy.data.materials.new(name)
    m.use_nodes = True
    bsdf = m.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = (*rgb, 1)
    bsdf.inputs["Roughness"].default_value = 0.6
    return m


hair.data.materials.append(material("hair", (0.8, 0.05, 0.02)))
head.data.materials.append(material("skin", (0.55, 0.55, 0.55)))
hlo, hhi, _ = mesh_box(head)
centre = [(a + b) / 2 for a, b in zip(hlo, hhi)]
cam_data = bpy.data.cameras.new("front")
cam_data.type = "ORTHO"
cam_data.ortho_scale = 1.1 * max(hhi[0] - hlo[0], hhi[2] - hlo[2])
cam = bpy.data.objects.new("front", cam_data)
cam.location = (centre[0], hlo[1] - 1.0, centre[2])
cam.rotation_euler = (1.5707963, 0, 0)  # looking along +y at the face
bpy.context.collection.objects.link(cam)
sun_data = bpy.data.lights.new("sun", "SUN")
sun_data.energy = 4
sun = bpy.data.objects.new("sun", sun_data)
sun.rotation_euler = (1.1, 0, 0.3)
bpy.context.collection.objects.link(sun)
scene = bpy.context.scene
scene.camera = cam
scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.samples = 8
scene.cycles.use_denoising = False
scene.render.resolution_x = scene.render.resolution_y = 160
scene.render.resolution_percentage = 100
scene.render.film_transparent = True
scene.render.threads_mode = "FIXED"
scene.render.threads = 2
scene.render.image_settings.file_format = "PNG"
scene.render.image_settings.color_mode = "RGBA"
png = os.path.join(work, "render.png")
scene.render.filepath = png
t0 = time.time()
bpy.ops.render.render(write_still=True)
results["timings"]["render"] = round(time.time() - t0, 3)
img = bpy.data.images.load(png)
W = H = 160
raw = floats(4 * W * H)
img.pixels.foreach_get(raw)


def pixel(row, col):
    """(r, g, b, a) with row 0 at the top (Blender's pixels start at the bottom)."""
    i = 4 * ((H - 1 - row) * W + col)
    return raw[i:i + 4]


def covered(row, col):
    return pixel(row, col)[3] > 0.5


def is_hair(row, col):
    r, g, b, a = pixel(row, col)
    return a > 0.5 and r > 1.6 * g and r > 0.03


def fraction(pred, rows, cols):
    cells = [(r, c) for r in rows for c in cols]
    return sum(1 for r, c in cells if pred(r, c)) / max(1, len(cells))


everything = [(r, c) for r in range(H) for c in range(W)]
cov = [p for p in everything if covered(*p)]
hairpx = [p for p in everything if is_hair(*p)]
mean_lum = sum(sum(pixel(*p)[:3]) / 3 for p in cov) / max(1, len(cov))
results["render"] = {"covered": len(cov) / len(everything), "hair": len(hairpx) / len(everything),
                     "mean_luminance": mean_lum}
check(mean_lum > 0.03, "render: not black (mean %.3f over %d covered pixels)" % (mean_lum, len(cov)))
# Where the head is in the image: boxes of head vertices projected by the orthographic front
# camera. The crown: vertices within 40 mm of the top; the face: within 25 mm of the front-most
# point and above the chin.
_, _, hpts = mesh_box(head)


def image_box(points):
    """(row0, col0, row1, col1) of the points' projection, clamped to the image (empty: all 0)."""
    if not points:
        return 0, 0, 0, 0
    uv = [world_to_camera_view(scene, cam, mathutils.Vector(p)) for p in points]
    c0 = max(0, min(W, int(min(q.x for q in uv) * W)))
    c1 = max(0, min(W, int(math.ceil(max(q.x for q in uv) * W))))
    r0 = max(0, min(H, int((1 - max(q.y for q in uv)) * H)))
    r1 = max(0, min(H, int(math.ceil((1 - min(q.y for q in uv)) * H))))
    return r0, c0, r1, c1


crown_pts = [p for p in hpts if p[2] > hhi[2] - 0.04]
front = min(p[1] for p in hpts)
face_pts = [p for p in hpts if p[1] < front + 0.025 and p[2] > hhi[2] - 0.25]
whole = image_box(hpts)
crown_box = image_box(crown_pts)
face_box = image_box(face_pts)
results["head_box_px"], results["crown_box_px"], results["face_box_px"] = whole, crown_box, face_box
check(whole[2] - whole[0] > 80 and whole[3] - whole[1] > 60, "render: the head fills the image %s" % (whole,))
check(crown_box[2] > crown_box[0] and crown_box[3] > crown_box[1] and face_box[2] > face_box[0],
      "render: crown %s and face %s are in the image" % (crown_box, face_box))
crown = fraction(is_hair, range(crown_box[0], crown_box[2]), range(crown_box[1], crown_box[3]))
face = fraction(covered, range(face_box[0], face_box[2]), range(face_box[1], face_box[3]))
edge = list(range(3)) + list(range(H - 3, H))
corners = fraction(covered, edge, list(range(3)) + list(range(W - 3, W)))
outside = sum(1 for r, c in hairpx if c < whole[1] or c >= whole[3] or r < whole[0] - 8)
results["render"].update({"crown_hair": crown, "face_covered": face, "hair_outside_head_box": outside})
check(crown > 0.5, "render: hair covers the crown (%.2f of its pixels)" % crown)
check(face > 0.95, "render: the face is there (%.2f of its pixels covered)" % face)
check(corners == 0, "render: background in the corners (%.2f covered)" % corners)
check(len(hairpx) > 0.05 * W * H, "render: hair pixels (%d)" % len(hairpx))
check(outside < 0.05 * max(1, len(hairpx)), "render: hair stays on the head (%d of %d pixels outside its box)"
      % (outside, len(hairpx)))

results["total_seconds"] = round(time.time() - t_start, 2)
json.dump(results, open(os.path.join(work, "results.json"), "w"), indent=1)
print("blender_check: %d checks, %d failed, %.1f s" % (len(results["checks"]), len(results["failures"]),
                                                       results["total_seconds"]), flush=True)
sys.exit(1 if results["failures"] else 0)
