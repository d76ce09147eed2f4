# hairdig strands for Blender: File > Import > hairdig strands (.hair, .data, .abc).
#
# Reads Cem Yuksel .hair (units from hairdig's "hairdig units=XX" info marker, else mm),
# USC-HairSalon .data (metres, y up) and Alembic .abc curves (Ogawa container, AbcGeom Curve_v2;
# units and up axis from hairdig_units / hairdig_up in the archive metadata, else cm and y up;
# read by the small reader below, because Debian's Blender has no Alembic support) into a hair
# curves object (or, where the running Blender cannot fill one from Python, a poly-spline curve
# object with per-point radius), plus the head mesh found beside the strands (head.obj). hairdig's
# frame (millimetres, y up, face toward +z) becomes Blender's (metres, z up, face toward -y: the
# front view looks at the face).
#
# The parsing half of this file needs nothing but the Python standard library, so it can be
# tested with a plain python3 (tests/blender/test_readers.py); the Blender half is defined only
# when bpy can be imported.

bl_info = {
    "name": "hairdig strands",
    "author": "hairdig",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "File > Import > hairdig strands (.hair/.data/.abc)",
    "description": "Import hairdig strands (.hair, .data, Alembic curves) and their head mesh",
    "category": "Import-Export",
}

import array
import math
import os
import struct
import sys

UNIT_METRES = {"mm": 0.001, "cm": 0.01, "m": 1.0}


class StrandFileError(Exception):
    """A file that cannot be read: the message names the file and, where known, the byte offset."""

    def __init__(self, path, what, offset=None):
        where = "" if offset is None else " (byte offset %d)" % offset
        super().__init__("%s: %s%s" % (path, what, where))
        self.path = path


class Strands:
    """Strands as stored in a file: raw coordinates in the file's own units and axes.

    counts: points per strand (list of int); points: flat x y z (array of float, 3 per point);
    radii: one radius per point in file units, or None; units: "mm", "cm" or "m"; units_known:
    True when the file itself records the units; up: "y" or "z" (the file's up axis);
    skipped: strands left out because they have fewer than 2 points (.data uses 1-vertex strands
    for "no hair here"); info: format-specific facts (dict).
    """

    def __init__(self, counts, points, radii, units, units_known, up="y", skipped=0, info=None):
        self.counts = counts
        self.points = points
        self.radii = radii
        self.units = units
        self.units_known = units_known
        self.up = up
        self.skipped = skipped
        self.info = info or {}

    @property
    def strand_count(self):
        return len(self.counts)

    @property
    def point_count(self):
        return len(self.points) // 3


def _check_finite(path, values, what, offset):
    for i, v in enumerate(values):
        if not math.isfinite(v):
            raise StrandFileError(path, "%s %d is not finite (%r)" % (what, i, v), offset)


def _floats(data, start, count, path, what):
    """count little-endian float32 from data[start:], checked for NaN and Inf."""
    a = array.array("f")
    a.frombytes(data[start:start + 4 * count])
    if sys.byteorder != "little":
        a.byteswap()
    _check_finite(path, a, what, start)
    return a


def _find_marker(text, key):
    """The word after "hairdig KEY=" in text, or None."""
    tag = "hairdig %s=" % key
    at = text.find(tag)
    if at < 0:
        return None
    rest = text[at + len(tag):]
    word = ""
    for ch in rest:
        if not ch.isalpha():
            break
        word += ch
    return word.lower() or None


# ---- Cem Yuksel .hair -------------------------------------------------------------------------

def parse_hair(data, path="<memory>"):
    if len(data) < 128:
        raise StrandFileError(path, "file is truncated: the 128-byte header needs 128 bytes but the file has %d" % len(data), 0)
    if data[:4] != b"HAIR":
        raise StrandFileError(path, 'not a .hair file (missing "HAIR" signature)', 0)
    strands, points, flags, default_segments = struct.unpack_from("<4I", data, 4)
    default_thickness = struct.unpack_from("<f", data, 20)[0]
    if not math.isfinite(default_thickness) or default_thickness < 0:
        raise StrandFileError(path, "the default thickness is %r" % default_thickness, 20)
    info_field = data[40:128].split(b"\0", 1)[0].decode("latin-1")
    if flags & ~31:
        raise StrandFileError(path, "unknown flag bits set (%d)" % flags, 12)
    if not flags & 2:
        raise StrandFileError(path, "the points array is missing (flag bit 2 not set)", 12)
    expected = 128 + (2 * strands if flags & 1 else 0) + 12 * points + (4 * points if flags & 4 else 0) \
        + (4 * points if flags & 8 else 0) + (12 * points if flags & 16 else 0)
    if len(data) < expected:
        raise StrandFileError(path, "file is truncated: the header declares %d strands and %d points (%d bytes) but the file has %d bytes"
                              % (strands, points, expected, len(data)), len(data))
    if len(data) > expected:
        raise StrandFileError(path, "%d unexpected bytes after the last array" % (len(data) - expected), expected)
    at = 128
    if flags & 1:
        seg = array.array("H")
        seg.frombytes(data[at:at + 2 * strands])
        if sys.byteorder != "little":
            seg.byteswap()
        counts = [s + 1 for s in seg]
        at += 2 * strands
        if sum(counts) != points:
            raise StrandFileError(path, "segment counts add up to %d points but the header declares %d" % (sum(counts), points), 128)
    else:
        if (default_segments + 1) * strands != points:
            raise StrandFileError(path, "%d strands of default-segments+1 = %d points do not make the %d points declared"
                                  % (strands, default_segments + 1, points), 16)
        counts = [default_segments + 1] * strands
    pts = _floats(data, at, 3 * points, path, "point coordinate")
    at += 12 * points
    if flags & 4:
        thickness = _floats(data, at, points, path, "thickness")
        for i, t in enumerate(thickness):
            if t < 0:
                raise StrandFileError(path, "negative thickness at point %d" % i, at + 4 * i)
        radii = array.array("f", (0.5 * t for t in thickness))
    else:
        radii = array.array("f", [0.5 * default_thickness]) * points
    marker = _find_marker(info_field, "units")
    units_known = marker in UNIT_METRES
    up = _find_marker(info_field, "up")
    return _drop_short(Strands(counts, pts, radii, marker if units_known else "mm", units_known,
                               up if up in ("y", "z") else "y", info={"info": info_field}))


# ---- USC-HairSalon .data ----------------------------------------------------------------------

def parse_data(data, path="<memory>"):
    if len(data) < 4:
        raise StrandFileError(path, "file is truncated: the strand count needs 4 bytes but the file has %d" % len(data), 0)
    (strands,) = struct.unpack_from("<i", data, 0)
    if strands < 0:
        raise StrandFileError(path, "negative strand count %d" % strands, 0)
    if 4 * strands > len(data) - 4:
        raise StrandFileError(path, "the strand count %d needs at least %d bytes but the file has %d"
                              % (strands, 4 + 4 * strands, len(data)), 0)
    counts = []
    chunks = []
    at = 4
    for i in range(strands):
        if at + 4 > len(data):
            raise StrandFileError(path, "file is truncated: the point count of strand %d is missing" % i, at)
        (n,) = struct.unpack_from("<i", data, at)
        if n < 0:
            raise StrandFileError(path, "strand %d has a negative point count %d" % (i, n), at)
        rest = 4 * (strands - 1 - i)
        if at + 4 + 12 * n + rest > len(data):
            raise StrandFileError(path, "strand %d declares %d points, more than the %d bytes that remain can hold"
                                  % (i, n, len(data) - at - 4), at)
        counts.append(n)
        chunks.append((at + 4, n))
        at += 4 + 12 * n
    if at != len(data):
        raise StrandFileError(path, "%d unexpected bytes after the last strand" % (len(data) - at), at)
    pts = array.array("f")
    for start, n in chunks:
        pts.extend(_floats(data, start, 3 * n, path, "point coordinate"))
    return _drop_short(Strands(counts, pts, None, "m", False, "y"))


def _drop_short(s):
    """Leaves out strands of fewer than 2 points (no curve to draw); counts them in s.skipped."""
    if all(n >= 2 for n in s.counts):
        return s
    counts, pts = [], array.array("f")
    radii = None if s.radii is None else array.array("f")
    at = 0
    for n in s.counts:
        if n >= 2:
            counts.append(n)
            pts.extend(s.points[3 * at:3 * (at + n)])
            if radii is not None:
                radii.extend(s.radii[at:at + n])
        else:
            s.skipped += 1
        at += n
    s.counts, s.points, s.radii = counts, pts, radii
    return s


# ---- Alembic (Ogawa container, AbcGeom Curve_v2) ------------------------------------------------
#
# Ogawa: "Ogawa", a frozen byte 0xff, version 0x00 0x01, then the u64 offset of the root group.
# A group is a u64 child count and u64 child offsets; the high bit of an offset marks a data
# node (u64 size, then the bytes); offset 0 is an empty group or data. The root group of an
# Alembic archive holds: [0] file version, [1] library version, [2] the top object, [3] archive
# metadata, [4] time samplings, [5] the indexed metadata table.
# An object group: [0] its properties (a compound), [1..n] the child objects, [last] the child
# object headers (u32 name length, name, u8 metadata index (255 = inline: u32 length + text)),
# followed by 32 bytes of hashes. A compound group: one group per property, then the property
# headers. A property header: u32 info (bits 0-1 kind: 0 compound, 1 scalar, 2/3 array; bits 2-3
# width of the following size fields: 1, 2 or 4 bytes; bits 4-7 POD type; bit 8 a time sampling
# index follows; bit 9 first/last changed sample indices follow; bits 12-19 extent; bits 20-27
# metadata index), then for non-compounds the sample count, the optional fields, the name length,
# name, and inline metadata when the index is 255. Sample data carry a 16-byte digest before the
# values; an array sample is a (data, dimensions) pair of children, the dimensions being u64s or
# empty for a flat array.

_POD = {  # POD code -> (struct letter, bytes)
    0: ("B", 1), 1: ("B", 1), 2: ("b", 1), 3: ("H", 2), 4: ("h", 2), 5: ("I", 4), 6: ("i", 4),
    7: ("Q", 8), 8: ("q", 8), 9: ("e", 2), 10: ("f", 4), 11: ("d", 8),
}
_POD_NAMES = {0: "bool", 1: "uint8", 2: "int8", 3: "uint16", 4: "int16", 5: "uint32", 6: "int32", 7: "uint64",
              8: "int64", 9: "float16", 10: "float32", 11: "float64", 12: "string", 13: "wstring"}
_DATA_BIT = 1 << 63
_MAX_DEPTH = 256
_MAX_VALUES = 1 << 28


class _Prop:
    def __init__(self, name, kind, pod, extent, samples, meta, group):
        self.name, self.kind, self.pod, self.extent = name, kind, pod, extent
        self.samples, self.meta, self.group = samples, meta, group
        self.children = None  # {name: _Prop} for compounds


class _Obj:
    def __init__(self, path, meta, props):
        self.path, self.meta, self.props = path, meta, props


def _parse_meta(text):
    out = {}
    for item in text.split(";"):
        if "=" in item:
            k, v = item.split("=", 1)
            out[k] = v
    return out


class _Ogawa:
    def __init__(self, data, path):
        self.d, self.path, self.size = data, path, len(data)
        if self.size < 16 or data[:5] != b"Ogawa":
            raise StrandFileError(path, 'not an Alembic Ogawa file (missing "Ogawa" signature)', 0)
        if data[5] != 0xFF:
            raise StrandFileError(path, "the archive was never finished (frozen byte is 0x%02x, not 0xff)" % data[5], 5)
        if data[6:8] != b"\x00\x01":
            raise StrandFileError(path, "unsupported Ogawa version %d.%d" % (data[6], data[7]), 6)
        self.root = struct.unpack_from("<Q", data, 8)[0]
        # Each group visit reads at least 8 bytes; more visits than that means offsets loop.
        self.budget = self.size // 8 + 16

    def fail(self, what, offset=None):
        raise StrandFileError(self.path, what, offset)

    def group(self, off):
        if off & _DATA_BIT:
            self.fail("expected a group but found a data node", off & ~_DATA_BIT)
        if off == 0:
            return []
        self.budget -= 1
        if self.budget < 0:
            self.fail("the hierarchy visits more groups than the file can hold (cyclic offsets?)", off)
        if off < 16 or off + 8 > self.size:
            self.fail("a group offset points outside the file", off)
        (n,) = struct.unpack_from("<Q", self.d, off)
        if n > (self.size - off - 8) // 8:
            self.fail("a group declares %d children, more than fit in the file" % n, off)
        return list(struct.unpack_from("<%dQ" % n, self.d, off + 8))

    def data(self, off):
        if not off & _DATA_BIT:
            self.fail("expected a data node but found a group", off)
        off &= ~_DATA_BIT
        if off == 0:
            return b""
        if off < 16 or off + 8 > self.size:
            self.fail("a data offset points outside the file", off)
        (n,) = struct.unpack_from("<Q", self.d, off)
        if n > self.size - off - 8:
            self.fail("a data node of %d bytes runs past the end of the file" % n, off)
        return self.d[off + 8:off + 8 + n]


class _Fields:
    def __init__(self, data, ogawa, where):
        self.d, self.at, self.o, self.where = data, 0, ogawa, where

    def done(self):
        return self.at >= len(self.d)

    def take(self, n, what):
        if self.at + n > len(self.d):
            self.o.fail("truncated %s in the headers of %s" % (what, self.where))
        b = self.d[self.at:self.at + n]
        self.at += n
        return b

    def uint(self, width, what):
        nbytes = {0: 1, 1: 2, 2: 4}.get(width)
        if nbytes is None:
            self.o.fail("invalid size-field width in a property header of %s" % self.where)
        return int.from_bytes(self.take(nbytes, what), "little")


class _AbcReader:
    def __init__(self, data, path):
        self.o = _Ogawa(data, path)
        self.path = path
        root = self.o.group(self.o.root)
        if len(root) < 6 or root[2] & _DATA_BIT or not all(root[i] & _DATA_BIT for i in (0, 1, 3, 4, 5)):
            self.o.fail("the root group is not an Alembic archive root (%d children)" % len(root), self.o.root)
        self.archive_meta = _parse_meta(self.o.data(root[3]).decode("utf-8", "replace"))
        self.dictionary = [""]
        table = self.o.data(root[5])
        at = 0
        while at < len(table):
            n = table[at]
            if at + 1 + n > len(table):
                self.o.fail("the indexed metadata table is truncated")
            self.dictionary.append(table[at + 1:at + 1 + n].decode("utf-8", "replace"))
            at += 1 + n
        self.objects = []
        self._walk_object(root[2], "", 0)

    def _meta(self, index, fields, width, four_bytes):
        if index == 255:
            n = fields.uint(2 if four_bytes else width, "metadata length")
            return _parse_meta(fields.take(n, "metadata").decode("utf-8", "replace"))
        if index >= len(self.dictionary):
            self.o.fail("metadata index %d is not in the archive's metadata table (%d entries)" % (index, len(self.dictionary)))
        return _parse_meta(self.dictionary[index])

    def _walk_object(self, off, path, depth):
        if depth > _MAX_DEPTH:
            self.o.fail("the object hierarchy is nested too deeply")
        kids = self.o.group(off)
        props = {}
        if kids and not kids[0] & _DATA_BIT:
            props = self._walk_compound(kids[0], path or "/", depth + 1)
        if len(kids) < 2 or not kids[-1] & _DATA_BIT:
            return props
        raw = self.o.data(kids[-1])
        headers = _Fields(raw[:max(0, len(raw) - 32)], self.o, path or "/")
        index = 0
        while not headers.done():
            n = headers.uint(2, "object name length")
            name = headers.take(n, "object name").decode("utf-8", "replace")
            meta = self._meta(headers.take(1, "object metadata index")[0], headers, 2, True)
            index += 1
            if index >= len(kids) - 1 or kids[index] & _DATA_BIT:
                self.o.fail("object %s/%s has no group of its own" % (path, name))
            child_path = path + "/" + name
            obj = _Obj(child_path, meta, None)
            self.objects.append(obj)
            obj.props = self._walk_object(kids[index], child_path, depth + 1)
        return props

    def _walk_compound(self, off, where, depth):
        if depth > _MAX_DEPTH:
            self.o.fail("the property hierarchy is nested too deeply")
        kids = self.o.group(off)
        if not kids:
            return {}
        if not kids[-1] & _DATA_BIT:
            self.o.fail("a property compound of %s has no headers" % where)
        f = _Fields(self.o.data(kids[-1]), self.o, where)
        props = {}
        i = 0
        while not f.done():
            (info,) = struct.unpack("<I", f.take(4, "property info"))
            kind = info & 3
            width = (info >> 2) & 3
            pod = (info >> 4) & 15
            extent = (info >> 12) & 255
            samples = 0
            if kind != 0:
                samples = f.uint(width, "sample count")
                if info & (1 << 9):
                    f.uint(width, "first changed sample")
                    f.uint(width, "last changed sample")
                if info & (1 << 8):
                    f.uint(width, "time sampling index")
            n = f.uint(width, "property name length")
            name = f.take(n, "property name").decode("utf-8", "replace")
            meta = self._meta((info >> 20) & 255, f, width, False)
            if i >= len(kids) - 1 or kids[i] & _DATA_BIT:
                self.o.fail("property %s of %s has no group of its own" % (name, where))
            p = _Prop(name, ("compound", "scalar", "array", "array")[kind], pod, extent, samples, meta, kids[i])
            if kind == 0:
                p.children = self._walk_compound(kids[i], where + "/" + name, depth + 1)
            props[name] = p
            i += 1
        return props

    def first_sample(self, prop, where):
        """The values of prop's first sample as a flat list (array or scalar property)."""
        if prop.kind == "compound":
            self.o.fail("%s: %s is a compound, not a value" % (where, prop.name))
        if prop.pod not in _POD or prop.extent == 0:
            self.o.fail("%s: %s has POD type %s, not a number" % (where, prop.name, _POD_NAMES.get(prop.pod, prop.pod)))
        if prop.samples == 0:
            return []
        kids = self.o.group(prop.group)
        if not kids:
            self.o.fail("%s: %s declares %d samples but stores none" % (where, prop.name, prop.samples))
        raw = self.o.data(kids[0])
        letter, size = _POD[prop.pod]
        if not raw:
            return []
        if len(raw) < 16:
            self.o.fail("%s: the first sample of %s is shorter than its 16-byte digest" % (where, prop.name))
        body = raw[16:]
        if len(body) % (size * prop.extent):
            self.o.fail("%s: %s holds %d bytes, not a whole number of %s[%d] values"
                        % (where, prop.name, len(body), _POD_NAMES[prop.pod], prop.extent))
        count = len(body) // size
        if count > _MAX_VALUES:
            self.o.fail("%s: %s holds an absurd %d values" % (where, prop.name, count))
        if prop.kind == "array" and len(kids) > 1:
            dims = self.o.data(kids[1])
            if dims:
                if len(dims) % 8:
                    self.o.fail("%s: the dimensions of %s are not u64 values" % (where, prop.name))
                total = 1
                for d in struct.unpack("<%dQ" % (len(dims) // 8), dims):
                    total *= d
                if total * prop.extent != count:
                    self.o.fail("%s: %s declares %d elements but holds %d values of extent %d"
                                % (where, prop.name, total, count, prop.extent))
        return list(struct.unpack("<%d%s" % (count, letter), body))

    def geom_param(self, props, name, where):
        """A geometry parameter: a plain array, or an indexed compound (.vals, .indices)."""
        p = props.get(name)
        if p is None:
            return None, None
        if p.kind != "compound":
            return self.first_sample(p, where), p.meta.get("geoScope")
        vals = p.children.get(".vals")
        if vals is None:
            self.o.fail("%s: the indexed parameter %s has no .vals" % (where, name))
        v = self.first_sample(vals, where)
        idx = p.children.get(".indices")
        if idx is not None:
            ii = self.first_sample(idx, where)
            if any(i < 0 or i >= len(v) for i in ii):
                self.o.fail("%s: an index of %s is outside its %d values" % (where, name, len(v)))
            v = [v[i] for i in ii]
        return v, p.meta.get("geoScope") or vals.meta.get("geoScope")


def _recorded_frame(meta):
    """(units, up) recorded in archive metadata: a "hairdig units=XX" / "hairdig up=Y" marker in
    any value, or keys such as units / hairdig_units and up / upAxis / up_axis / hairdig_up."""
    units = up = None
    for key in ("hairdig_units", "hairdig:units", "units", "_ai_Units"):
        if key in meta and units is None:
            units = meta[key].strip().lower()
    for key in ("hairdig_up", "hairdig:up", "up", "upAxis", "up_axis", "_ai_UpAxis"):
        if key in meta and up is None:
            up = meta[key].strip().lower()
    text = " ".join(meta.values())
    units = _find_marker(text, "units") or units
    up = _find_marker(text, "up") or up
    if up in ("+y", "y_up", "yup"):
        up = "y"
    if up in ("+z", "z_up", "zup"):
        up = "z"
    return units, up


def parse_abc(data, path="<memory>"):
    """Every AbcGeom_Curve_v2 object of an Ogawa archive, first time sample, joined into one Strands.

    info holds: objects (list of object paths), curve_type ("linear", "cubic", "variable"),
    periodic (bool), basis (int), widths_scope, self_bounds (6 floats or None, of the first object),
    archive_metadata (dict), samples (time samples of P of the first object).
    """
    r = _AbcReader(data, path)
    curves = [o for o in r.objects if o.meta.get("schema") == "AbcGeom_Curve_v2"]
    if not curves:
        schemas = sorted({o.meta.get("schema", "") for o in r.objects} - {""})
        raise StrandFileError(path, "no AbcGeom_Curve_v2 (curves) object in the archive; it holds %s"
                              % (", ".join(schemas) if schemas else "no geometry"))
    counts, pts, radii = [], array.array("f"), array.array("f")
    info = {"objects": [], "archive_metadata": r.archive_meta}
    for obj in curves:
        where = obj.path
        geom = obj.props.get(".geom")
        if geom is None or geom.children is None:
            r.o.fail("%s: the curves object has no .geom compound" % where)
        g = geom.children
        for required in ("P", "nVertices"):
            if required not in g:
                r.o.fail("%s: the curves object has no %s property" % (where, required))
        if g["P"].pod not in (10, 11) or g["P"].extent != 3:
            r.o.fail("%s: P is %s[%d], not 3 floats per point" % (where, _POD_NAMES.get(g["P"].pod), g["P"].extent))
        p = r.first_sample(g["P"], where)
        if g["nVertices"].pod not in (2, 3, 4, 5, 6, 7, 8):
            r.o.fail("%s: nVertices is %s, not integers" % (where, _POD_NAMES.get(g["nVertices"].pod)))
        nv = r.first_sample(g["nVertices"], where)
        if any(n < 0 for n in nv):
            r.o.fail("%s: negative vertex count in nVertices" % where)
        if sum(nv) * 3 != len(p):
            r.o.fail("%s: nVertices add up to %d points but P holds %d" % (where, sum(nv), len(p) // 3))
        _check_finite(path, p, where + ": P value", None)
        basis = g.get("curveBasisAndType")
        kind, periodic, basis_id = "linear", False, 0
        if basis is not None:
            bt = r.first_sample(basis, where)
            if len(bt) >= 3:
                kind = {0: "cubic", 1: "linear", 2: "variable"}.get(bt[0], "unknown")
                periodic, basis_id = bt[1] == 1, bt[2]
        widths, scope = r.geom_param(g, "width", where)
        npts = len(p) // 3
        if widths:
            _check_finite(path, widths, where + ": width", None)
            if len(widths) == npts:
                w = widths
            elif len(widths) == len(nv):
                w = [x for x, n in zip(widths, nv) for _ in range(n)]
            elif len(widths) == 1:
                w = widths * npts
            else:
                r.o.fail("%s: %d widths for %d curves of %d points" % (where, len(widths), len(nv), npts))
            if any(x < 0 for x in w):
                r.o.fail("%s: negative width" % where)
            radii.extend(0.5 * x for x in w)
        else:
            radii.extend([0.0] * npts)
        counts.extend(nv)
        pts.extend(p)
        bounds = None
        if ".selfBnds" in g:
            b = r.first_sample(g[".selfBnds"], where)
            bounds = b if len(b) == 6 else None
        info["objects"].append(where)
        info.setdefault("curve_type", kind)
        info.setdefault("periodic", periodic)
        info.setdefault("basis", basis_id)
        info.setdefault("widths_scope", scope)
        info.setdefault("self_bounds", bounds)
        info.setdefault("samples", g["P"].samples)
        info.setdefault("nVertices", list(nv))
        info.setdefault("widths", list(widths or []))
    units, up = _recorded_frame(r.archive_meta)
    units_known = units in UNIT_METRES
    # No recorded units: centimetres, as Unreal's groom importer and Maya (scene default) assume
    # and as hairdig's own reader does (docs/formats.md).
    return _drop_short(Strands(counts, pts, radii, units if units_known else "cm", units_known,
                               up if up in ("y", "z") else "y", info=info))


# ---- dispatch and frame conversion --------------------------------------------------------------

READERS = {".hair": parse_hair, ".data": parse_data, ".abc": parse_abc}


def read_strands(path):
    ext = os.path.splitext(path)[1].lower()
    parse = READERS.get(ext)
    if parse is None:
        raise StrandFileError(path, 'unknown strand format "%s" (readable: .hair, .data, .abc)' % ext)
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError as e:
        raise StrandFileError(path, "cannot read the file (%s)" % e.strerror)
    return parse(data, path)


def to_blender(strands, units=None, up=None):
    """Flat x y z in Blender's metres and z up (face toward -y), and the radii in metres.

    units/up override what the file records (None: the file's own or its format's preset).
    A y-up file maps (x, y, z) -> (x, -z, y): hairdig's +z (the face) becomes Blender's -y.
    """
    s = UNIT_METRES[units or strands.units]
    src = strands.points
    out = array.array("f", bytes(4 * len(src)))
    if (up or strands.up) == "y":
        out[0::3] = array.array("f", (s * v for v in src[0::3]))
        out[1::3] = array.array("f", (-s * v for v in src[2::3]))
        out[2::3] = array.array("f", (s * v for v in src[1::3]))
    else:
        out[:] = array.array("f", (s * v for v in src))
    radii = None if strands.radii is None else array.array("f", (s * r for r in strands.radii))
    return out, radii


def find_head(strands_path):
    """The head mesh hairdig writes beside strands: STEM_head.obj, STEM.head.obj, then head.obj."""
    folder = os.path.dirname(os.path.abspath(strands_path))
    stem = os.path.splitext(os.path.basename(strands_path))[0]
    for name in (stem + "_head.obj", stem + ".head.obj", "head.obj"):
        candidate = os.path.join(folder, name)
        if os.path.isfile(candidate):
            return candidate
    return None


# ---- Blender ----------------------------------------------------------------------------------

try:
    import bpy
    from bpy.props import BoolProperty, EnumProperty, FloatProperty, StringProperty
    from bpy_extras.io_utils import ImportHelper
except ImportError:  # plain python3: the readers above are all there is
    bpy = None


if bpy is not None:
    import mathutils

    def _frame_matrix(scale, up):
        """A 4x4 matrix taking the file's frame to Blender's (metres, z up)."""
        if up == "y":
            m = mathutils.Matrix(((1, 0, 0, 0), (0, 0, -1, 0), (0, 1, 0, 0), (0, 0, 0, 1)))
        else:
            m = mathutils.Matrix.Identity(4)
        return m @ mathutils.Matrix.Scale(scale, 4)

    def _new_hair_curves(context, name, counts, points, radii):
        """A hair curves (Curves) object, or None where the running Blender cannot make one.

        Blender 4.0 and later fill one directly (Curves.add_curves). Blender 3.4 has the type but no
        Python API to add curves, so a poly-spline curve object is built and converted
        (Object > Convert > Curves), which keeps every point and the radius attribute.
        """
        if not hasattr(bpy.data, "hair_curves"):
            return None
        probe = bpy.data.hair_curves.new(name)
        direct = hasattr(probe, "add_curves")
        if direct:
            probe.add_curves(counts)
            probe.position_data.foreach_set("vector", points)
            if radii is not None:
                attr = probe.attributes.get("radius") or probe.attributes.new("radius", "FLOAT", "POINT")
                attr.data.foreach_set("value", radii)
            obj = bpy.data.objects.new(name, probe)
            context.collection.objects.link(obj)
            return obj
        bpy.data.hair_curves.remove(probe)
        targets = bpy.ops.object.convert.get_rna_type().properties["target"].enum_items.keys()
        if "CURVES" not in targets:
            return None
        legacy = _new_poly_curves(name, counts, points, radii, bevel=False)
        obj = bpy.data.objects.new(name, legacy)
        context.collection.objects.link(obj)
        for o in context.view_layer.objects:
            o.select_set(False)
        obj.select_set(True)
        context.view_layer.objects.active = obj
        if context.object is not None and context.object.mode != "OBJECT":
            bpy.ops.object.mode_set(mode="OBJECT")
        bpy.ops.object.convert(target="CURVES")
        if obj.type != "CURVES" or len(obj.data.points) != len(points) // 3:
            bpy.data.objects.remove(obj, do_unlink=True)
            if legacy.users == 0:
                bpy.data.curves.remove(legacy)
            return None
        if legacy.users == 0:
            bpy.data.curves.remove(legacy)
        return obj

    def _new_poly_curves(name, counts, points, radii, bevel=True):
        """A legacy curve data-block with one poly spline per strand and per-point radius."""
        cu = bpy.data.curves.new(name, type="CURVE")
        cu.dimensions = "3D"
        at = 0
        for n in counts:
            sp = cu.splines.new("POLY")
            sp.points.add(n - 1)
            co = array.array("f", bytes(16 * n))
            co[0::4] = points[3 * at:3 * (at + n):3]
            co[1::4] = points[3 * at + 1:3 * (at + n):3]
            co[2::4] = points[3 * at + 2:3 * (at + n):3]
            co[3::4] = array.array("f", [1.0]) * n
            sp.points.foreach_set("co", co)
            if radii is not None:
                sp.points.foreach_set("radius", radii[at:at + n])
            at += n
        if bevel:
            # The radius is absolute: a bevel of 1 m scaled by each point's radius (in metres).
            cu.bevel_mode = "ROUND"
            cu.bevel_depth = 1.0 if radii is not None else 0.0
            cu.bevel_resolution = 0
            cu.use_fill_caps = False
        return cu

    def import_strands(context, filepath, units="AUTO", up_axis="AUTO", import_head=True, head_units="MM",
                       head_up_axis="Y", curve_type="HAIR"):
        """Imports strands (and the head beside them); returns (strands object, head object or None, Strands).

        curve_type: "HAIR" for a hair curves object where this Blender can make one, "POLY" for a
        poly-spline curve object with a round bevel of the strands' radii.
        """
        s = read_strands(filepath)
        u = None if units == "AUTO" else units.lower()
        a = None if up_axis == "AUTO" else up_axis.lower()
        pts, radii = to_blender(s, u, a)
        name = os.path.splitext(os.path.basename(filepath))[0]
        obj = _new_hair_curves(context, name, s.counts, pts, radii) if curve_type == "HAIR" else None
        if obj is None:
            obj = bpy.data.objects.new(name, _new_poly_curves(name, s.counts, pts, radii))
            context.collection.objects.link(obj)
        obj["hairdig_source"] = filepath
        obj["hairdig_units"] = u or s.units
        obj["hairdig_strands"] = s.strand_count
        obj["hairdig_points"] = s.point_count
        obj["hairdig_skipped_strands"] = s.skipped
        head = None
        s.info["head_error"] = None
        if import_head:
            head_path = find_head(filepath)
            if head_path:
                try:
                    head = import_head_mesh(context, head_path, UNIT_METRES[head_units.lower()], head_up_axis.lower())
                except StrandFileError as e:  # the strands stay; the operator warns about the head
                    s.info["head_error"] = str(e)
        return obj, head, s

    def import_head_mesh(context, path, scale, up):
        """Imports an OBJ head mesh in the file's own axes, then moves it into Blender's frame."""
        before = set(bpy.data.objects)
        try:
            bpy.ops.wm.obj_import(filepath=path, forward_axis="Y", up_axis="Z")
        except RuntimeError as e:
            raise StrandFileError(path, "Blender's OBJ importer failed (%s)" % str(e).strip())
        new = [o for o in bpy.data.objects if o not in before and o.type == "MESH"]
        if not new:
            raise StrandFileError(path, "the OBJ file holds no mesh")
        m = _frame_matrix(scale, up)
        for o in new:
            o.data.transform(m)
            o.data.update()
        return new[0]

    class IMPORT_CURVES_OT_hairdig(bpy.types.Operator, ImportHelper):
        """Import hairdig strands (.hair, .data, .abc) and the head mesh beside them"""

        bl_idname = "import_curves.hairdig"
        bl_label = "Import hairdig strands"
        bl_options = {"REGISTER", "UNDO"}

        filename_ext = ".hair"
        filter_glob: StringProperty(default="*.hair;*.data;*.abc", options={"HIDDEN"})
        units: EnumProperty(
            name="Units",
            items=(("AUTO", "Recorded", "The units the file records, else its format's (.hair mm, .data m, .abc m)"),
                   ("MM", "Millimetres", ""), ("CM", "Centimetres", ""), ("M", "Metres", "")),
            default="AUTO")
        up_axis: EnumProperty(
            name="Up",
            items=(("AUTO", "Recorded", "The up axis the file records, else y"), ("Y", "Y up", ""), ("Z", "Z up", "")),
            default="AUTO")
        import_head: BoolProperty(name="Head mesh", description="Also import head.obj found beside the strands",
                                  default=True)
        head_units: EnumProperty(name="Head units", items=(("MM", "Millimetres", ""), ("CM", "Centimetres", ""),
                                                           ("M", "Metres", "")), default="MM")
        head_up_axis: EnumProperty(name="Head up", items=(("Y", "Y up", ""), ("Z", "Z up", "")), default="Y")
        curve_type: EnumProperty(
            name="Curves",
            items=(("HAIR", "Hair curves", "A hair curves object (sculpt mode, Cycles hair)"),
                   ("POLY", "Poly splines", "A curve object of poly splines, beveled by each point's radius")),
            default="HAIR")

        def execute(self, context):
            try:
                obj, head, s = import_strands(context, self.filepath, self.units, self.up_axis, self.import_head,
                                              self.head_units, self.head_up_axis, self.curve_type)
            except StrandFileError as e:
                self.report({"ERROR"}, str(e))
                return {"CANCELLED"}
            except (OSError, MemoryError, ValueError) as e:
                self.report({"ERROR"}, "%s: %s" % (self.filepath, e))
                return {"CANCELLED"}
            for o in context.selected_objects:
                o.select_set(False)
            obj.select_set(True)
            context.view_layer.objects.active = obj
            msg = "%s: %d strands, %d points (%s)" % (os.path.basename(self.filepath), s.strand_count, s.point_count,
                                                       obj["hairdig_units"])
            if s.skipped:
                msg += ", %d strands of fewer than 2 points left out" % s.skipped
            if head is not None:
                msg += ", head %s" % head.name
            self.report({"INFO"}, msg)
            if s.info.get("head_error"):
                self.report({"WARNING"}, "head not imported: %s" % s.info["head_error"])
            return {"FINISHED"}

    def _menu(self, context):
        self.layout.operator(IMPORT_CURVES_OT_hairdig.bl_idname, text="hairdig strands (.hair/.data/.abc)")

    def register():
        bpy.utils.register_class(IMPORT_CURVES_OT_hairdig)
        bpy.types.TOPBAR_MT_file_import.append(_menu)

    def unregister():
        bpy.types.TOPBAR_MT_file_import.remove(_menu)
        bpy.utils.unregister_class(IMPORT_CURVES_OT_hairdig)
