#!/usr/bin/env python3
# The add-on's pure-Python readers (resources/blender/hairdig_import.py) under plain python3:
#  - the Alembic files written by the Alembic library's own tests (tests/data/alembic/) read with
#    the facts the bytes hold, and the other schemas are refused by name;
#  - damaged archives (every truncation, seeded byte mutations, cyclic and absurd offsets) give a
#    StrandFileError naming the file, never another exception or a hang;
#  - .hair and .data files as hairdig writes them (units marker, thickness) read back exactly,
#    and bad ones are refused with the byte offset;
#  - the frame conversion to Blender (metres, z up, face toward -y).
# Usage: test_readers.py [SOURCE_DIR]
import sys
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
import array
import os
import random
import struct
import tempfile
import time

SRC = os.path.abspath(sys.argv[1]) if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "..")
sys.path.insert(0, os.path.join(SRC, "resources", "blender"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import hairdig_import as H  # noqa: E402
import abc_writer  # noqa: E402

ABC = os.path.join(SRC, "tests", "data", "alembic")
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def close(a, b, tol=1e-6):
    return len(a) == len(b) and all(abs(x - y) <= tol * max(1.0, abs(y)) for x, y in zip(a, b))


def expect_error(fn, what, *needles):
    try:
        fn()
    except H.StrandFileError as e:
        msg = str(e)
        for n in needles:
            check(n in msg, "%s: message %r lacks %r" % (what, msg, n))
        return msg
    except Exception as e:  # noqa: BLE001 - any other exception is the failure being tested
        check(False, "%s: %s instead of StrandFileError: %s" % (what, type(e).__name__, e))
        return None
    check(False, "%s: no error" % what)
    return None


# ---- curves1.abc (AbcGeom_Curve_v2, written by PyAlembic's testCurves) ----
path = os.path.join(ABC, "curves1.abc")
s = H.read_strands(path)
check(s.info["objects"] == ["/really_long_curves_name"], "curves1: object path %r" % s.info["objects"])
check(s.strand_count == 2 and s.counts == [8, 4], "curves1: nVertices %r" % s.counts)
check(s.point_count == 12, "curves1: %d positions" % s.point_count)
check(s.info["curve_type"] == "cubic" and s.info["periodic"] is False, "curves1: cubic non-periodic")
check(s.info["samples"] == 5, "curves1: 5 time samples of P, got %r" % s.info["samples"])
check(s.info["widths_scope"] == "vtx", "curves1: per-vertex widths")
widths = [0.2, 0.4, 0.6, 0.8, 1.0, 1.2, 1.4, 1.6, 0.25, 0.5, 0.75, 1.0]
check(close(s.info["widths"], widths), "curves1: widths %r" % s.info["widths"])
check(close(list(s.radii), [w / 2 for w in widths]), "curves1: radii are half the widths")
check(s.units == "cm" and not s.units_known, "curves1: no recorded units -> centimetres (as the C++ reader)")
check(s.info["archive_metadata"].get("_ai_AlembicVersion", "").startswith("Alembic 1.8.1"), "curves1: archive metadata")
# The stored P and .selfBnds samples are not the script's (-1,-1,-1)..(1,1,1): each sample's
# MurmurHash3 digest matches the stored bytes, so the writer was handed other memory (see
# docs/blender.md). What the bytes hold is finite garbage in the first sample.
check(not close(list(s.points[:3]), [-1.0, -1.0, -1.0]), "curves1: first position is the stored one, not the script's")
r = H._AbcReader(open(path, "rb").read(), path)
g = r.objects[0].props[".geom"].children
check(r.first_sample(g[".knots"], "k") == [0.0, 1.0, 2.0, 3.0], "curves1: knots 0 1 2 3")
check(r.first_sample(g[".orders"], "o") == [0, 1, 2], "curves1: orders 0 1 2")
check(r.first_sample(g["curveBasisAndType"], "b")[:3] == [0, 0, 1], "curves1: cubic, non-periodic, bezier basis")

# cube.abc: the library's cube under a transform; positions read exactly, but it is no curves file.
r = H._AbcReader(open(os.path.join(ABC, "cube.abc"), "rb").read(), "cube.abc")
paths = [o.path for o in r.objects]
check(paths == ["/cube1", "/cube1/cube1Shape"], "cube: object paths %r" % paths)
p = r.first_sample(r.objects[1].props[".geom"].children["P"], "cube")
check(len(p) == 24 and set(p) == {-1.0, 1.0}, "cube: 8 corners of (+-1, +-1, +-1)")

for name, schema in (("cube", "AbcGeom_PolyMesh_v1"), ("polyMesh1", "AbcGeom_PolyMesh_v1"),
                     ("particlesOut2", "AbcGeom_Points_v1"), ("xform1", "AbcGeom_Xform_v3"),
                     ("nurbs1", "AbcGeom_NuPatch_v2")):
    f = os.path.join(ABC, name + ".abc")
    expect_error(lambda: H.read_strands(f), name, f, "no AbcGeom_Curve_v2", schema)

# ---- damaged archives ----
t0 = time.time()
data = open(path, "rb").read()
for n in range(len(data)):
    try:
        H.parse_abc(data[:n], "cut.abc")
        check(False, "truncated to %d bytes: read without error" % n)
    except H.StrandFileError as e:
        if "cut.abc" not in str(e):
            check(False, "truncation %d: message does not name the file" % n)
    except Exception as e:  # noqa: BLE001
        check(False, "truncated to %d bytes: %s: %s" % (n, type(e).__name__, e))
rng = random.Random(28)
for i in range(3000):
    m = bytearray(data)
    for _ in range(rng.randint(1, 4)):
        at = rng.randrange(len(m))
        m[at] = rng.randrange(256) if rng.random() < 0.7 else m[at] ^ (1 << rng.randrange(8))
    try:
        H.parse_abc(bytes(m), "mut.abc")
    except H.StrandFileError:
        pass
    except Exception as e:  # noqa: BLE001
        check(False, "mutant %d: %s: %s" % (i, type(e).__name__, e))
# The root group made its own child (a cycle), a child count of 2^60, a data size past the end.
root = struct.unpack_from("<Q", data, 8)[0]
cyc = bytearray(data)
struct.pack_into("<Q", cyc, root + 8 + 16, root)
expect_error(lambda: H.parse_abc(bytes(cyc), "cycle.abc"), "cyclic root", "cycle.abc")
top = struct.unpack_from("<Q", data, root + 8 + 16)[0]
cyc2 = bytearray(data)
struct.pack_into("<Q", cyc2, top + 8 + 8, top)  # the top object's first child object is the top object
expect_error(lambda: H.parse_abc(bytes(cyc2), "cycle2.abc"), "cyclic object", "cycle2.abc")
big = bytearray(data)
struct.pack_into("<Q", big, root, 1 << 60)
expect_error(lambda: H.parse_abc(bytes(big), "count.abc"), "absurd child count", "count.abc", "children")
big = bytearray(data)
struct.pack_into("<Q", big, struct.unpack_from("<Q", data, root + 8 + 24)[0] & ~(1 << 63), 1 << 62)
expect_error(lambda: H.parse_abc(bytes(big), "size.abc"), "absurd data size", "size.abc", "past the end")
expect_error(lambda: H.parse_abc(b"Ogawa\x00\x00\x01" + data[8:], "open.abc"), "unfrozen", "never finished")
expect_error(lambda: H.parse_abc(b"HAIR" + data[4:], "sig.abc"), "signature", "Ogawa")
elapsed = time.time() - t0
check(elapsed < 60, "damaged archives took %.1f s" % elapsed)
print("damaged archives: %d truncations + 3000 mutants in %.1f s" % (len(data), elapsed))

# ---- our own writer's curves (the tests' stand-in for hairdig's) read back exactly ----
with tempfile.TemporaryDirectory() as tmp:
    counts = [3, 2, 1, 4]
    pts = [float(i) * 0.5 - 3.0 for i in range(3 * sum(counts))]
    widths = [0.07] * sum(counts)
    f = os.path.join(tmp, "s.abc")
    abc_writer.write_curves(f, counts, pts, widths, {"_ai_Description": "hairdig units=mm hairdig up=y"})
    s = H.read_strands(f)
    check(s.counts == [3, 2, 4] and s.skipped == 1, "writer abc: counts %r skipped %d" % (s.counts, s.skipped))
    keep = pts[:15] + pts[18:]
    check(close(list(s.points), keep), "writer abc: positions")
    check(s.units == "mm" and s.units_known and s.up == "y", "writer abc: recorded units %s %s" % (s.units, s.up))
    check(s.info["curve_type"] == "linear", "writer abc: linear")
    # The root group's first two children are the AbcCoreOgawa file version (int32 0) and the
    # library version, as in the official files.
    def root_versions(b):
        root = struct.unpack_from("<Q", b, 8)[0]
        kids = struct.unpack_from("<2Q", b, root + 8)
        return [struct.unpack_from("<i", b, (k & ~(1 << 63)) + 8)[0] for k in kids]
    mine = open(f, "rb").read()
    check(root_versions(mine) == [0, 10801], "writer abc: versions %r" % root_versions(mine))
    check(root_versions(data) == [0, 10801], "curves1: versions %r" % root_versions(data))
    # The add-on reads the version-1 files the old writer made, too (it never checked the version).
    old = bytearray(mine)
    root = struct.unpack_from("<Q", mine, 8)[0]
    struct.pack_into("<i", old, (struct.unpack_from("<Q", mine, root + 8)[0] & ~(1 << 63)) + 8, 1)
    check(H.parse_abc(bytes(old), "v1.abc").counts == [3, 2, 4], "version-1 archive still reads")
    # Without recorded units a foreign archive is centimetres: 1 stored unit = 10 mm.
    abc_writer.write_curves(f, [2], [0, 0, 0, 0, 17, 0], [0.01, 0.01], {"_ai_Application": "Maya"})
    s = H.read_strands(f)
    check(s.units == "cm" and not s.units_known, "foreign abc: cm (%s)" % s.units)
    out, _ = H.to_blender(s)
    check(close(list(out), [0, 0, 0, 0, 0, 0.17]), "foreign abc: 17 cm up is 0.17 m in Blender: %r" % list(out))
    abc_writer.write_curves(f, [2], [0, 0, 0, 1, float("nan"), 0], [0.1, 0.1], {})
    expect_error(lambda: H.read_strands(f), "NaN position", "not finite")

# ---- .hair as hairdig writes it ----
def hair_bytes(counts, pts, thickness=None, info=b"hairdig units=mm", default_thickness=0.07, extra=b""):
    flags = 1 | 2 | (4 if thickness is not None else 0)
    out = b"HAIR" + struct.pack("<IIII", len(counts), sum(counts), flags, 0)
    out += struct.pack("<5f", default_thickness, 0, 0.3, 0.2, 0.1) + info.ljust(88, b"\0")
    out += struct.pack("<%dH" % len(counts), *[c - 1 for c in counts])
    out += struct.pack("<%df" % len(pts), *pts)
    if thickness is not None:
        out += struct.pack("<%df" % len(thickness), *thickness)
    return out + extra


counts = [3, 2]
pts = [0, 170, 0, 1, 180, 2, 2, 190, 5, -50, 100, 90, -60, 80, 100]
s = H.parse_hair(hair_bytes(counts, pts, info=b"hairdig units=cm"), "a.hair")
check(s.counts == counts and close(list(s.points), pts), ".hair: strands and points")
check(s.units == "cm" and s.units_known, ".hair: units marker honoured (%s)" % s.units)
check(close(list(s.radii), [0.035] * 5), ".hair: default thickness -> radius")
s = H.parse_hair(hair_bytes(counts, pts, thickness=[0.1, 0.2, 0.3, 0.4, 0.5], info=b"no marker"), "b.hair")
check(s.units == "mm" and not s.units_known, ".hair: no marker -> mm")
check(close(list(s.radii), [0.05, 0.1, 0.15, 0.2, 0.25]), ".hair: per-point thickness -> radius")
good = hair_bytes(counts, pts)
expect_error(lambda: H.parse_hair(good[:-3], "t.hair"), "truncated .hair", "t.hair", "truncated", "byte offset")
expect_error(lambda: H.parse_hair(good + b"x", "t.hair"), "trailing .hair", "unexpected bytes")
expect_error(lambda: H.parse_hair(b"HAIX" + good[4:], "t.hair"), "signature .hair", "HAIR")
expect_error(lambda: H.parse_hair(hair_bytes(counts, pts[:-1] + [float("inf")]), "t.hair"), "inf .hair",
             "not finite")
bad = bytearray(good)
struct.pack_into("<I", bad, 4, 0xFFFFFFFF)
expect_error(lambda: H.parse_hair(bytes(bad), "t.hair"), "absurd count .hair", "truncated")
for n in range(len(good)):
    try:
        H.parse_hair(good[:n], "cut.hair")
        check(False, ".hair truncated to %d: no error" % n)
    except H.StrandFileError:
        pass

# ---- .data (metres, y up; 1-vertex strands mean no hair) ----
def data_bytes(strands):
    out = struct.pack("<i", len(strands))
    for st in strands:
        out += struct.pack("<i", len(st) // 3) + struct.pack("<%df" % len(st), *st)
    return out


d = data_bytes([[0, 0.17, 0, 0.001, 0.18, 0.002], [0.5, 0.5, 0.5], [1, 2, 3, 4, 5, 6, 7, 8, 9]])
s = H.parse_data(d, "a.data")
check(s.counts == [2, 3] and s.skipped == 1, ".data: 1-vertex strand left out")
check(s.units == "m" and s.up == "y", ".data: metres, y up")
expect_error(lambda: H.parse_data(d[:-1], "t.data"), "truncated .data", "t.data", "byte offset")
expect_error(lambda: H.parse_data(struct.pack("<i", -1), "t.data"), "negative .data", "negative strand count")
expect_error(lambda: H.parse_data(struct.pack("<ii", 1, 1 << 30), "t.data"), "absurd .data", "more than")
expect_error(lambda: H.read_strands("/nonexistent/x.data"), "missing file", "/nonexistent/x.data", "cannot read")
expect_error(lambda: H.read_strands("x.ply"), "unknown extension", "x.ply", "unknown strand format")

# ---- frame conversion: hairdig mm, y up, face +z -> Blender m, z up, face -y ----
s = H.Strands([2], array.array("f", [1, 2, 3, -4, 5, 60]), array.array("f", [0.5, 1.0]), "mm", True)
out, radii = H.to_blender(s)
check(close(list(out), [0.001, -0.003, 0.002, -0.004, -0.06, 0.005]), "to_blender y up: %r" % list(out))
check(close(list(radii), [0.0005, 0.001]), "to_blender radii in metres")
out, _ = H.to_blender(s, units="m", up="z")
check(close(list(out), [1, 2, 3, -4, 5, 60]), "to_blender z up metres is the identity")

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all reader checks passed")
