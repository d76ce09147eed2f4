# A minimal Alembic (Ogawa) curves writer for the Blender tests only: one AbcGeom_Curve_v2 object,
# linear, non-periodic, P, nVertices, per-vertex width, self bounds, archive metadata. It lets the
# tests give the add-on's .abc reader real strands without the C++ writer. The layout follows the
# description at the top of the reader in resources/blender/hairdig_import.py; the reader itself
# is checked against files written by the Alembic library (tests/data/alembic/).
import struct

DATA_BIT = 1 << 63


class _Ogawa:
    def __init__(self):
        self.buf = bytearray(b"Ogawa\xff\x00\x01" + b"\0" * 8)

    def data(self, payload):
        if not payload:
            return DATA_BIT
        at = len(self.buf)
        self.buf += struct.pack("<Q", len(payload)) + payload
        return DATA_BIT | at

    def group(self, children):
        if not children:
            return 0
        at = len(self.buf)
        self.buf += struct.pack("<Q", len(children)) + b"".join(struct.pack("<Q", c) for c in children)
        return at

    def finish(self, root):
        self.buf[8:16] = struct.pack("<Q", root)
        return bytes(self.buf)


def _property_header(name, kind, pod, extent, meta, samples=1):
    info = kind | (2 << 2) | (pod << 4) | (extent << 12) | (255 << 20)
    if kind != 0:
        info |= (1 << 10) | (1 << 11)  # homogeneous, constant
    out = struct.pack("<I", info)
    if kind != 0:
        out += struct.pack("<I", samples)
    out += struct.pack("<I", len(name)) + name.encode()
    out += struct.pack("<I", len(meta)) + meta.encode()
    return out


def write_curves(path, counts, points, widths, archive_metadata, name="hairdig_strands"):
    """counts: points per curve; points: flat x y z; widths: one per point (diameters)."""
    o = _Ogawa()
    digest = b"\0" * 16

    def array_prop(fmt, values):
        return o.group([o.data(digest + struct.pack("<%d%s" % (len(values), fmt), *values)), o.data(b"")])

    xs, ys, zs = points[0::3], points[1::3], points[2::3]
    bounds = [min(xs), min(ys), min(zs), max(xs), max(ys), max(zs)]
    props = [
        (".selfBnds", 1, 11, 6, "interpretation=box", o.group([o.data(digest + struct.pack("<6d", *bounds))])),
        ("P", 2, 10, 3, "geoScope=vtx;interpretation=point", array_prop("f", points)),
        ("nVertices", 2, 6, 1, "", array_prop("i", counts)),
        ("curveBasisAndType", 1, 1, 4, "", o.group([o.data(digest + bytes([1, 0, 0, 0]))])),
        ("width", 2, 10, 1, "geoScope=vtx;isGeomParam=true;podExtent=1;podName=float32_t", array_prop("f", widths)),
    ]
    headers = b"".join(_property_header(n, k, p, e, m) for n, k, p, e, m, _ in props)
    geom = o.group([g for *_, g in props] + [o.data(headers)])
    schema = "schema=AbcGeom_Curve_v2;schemaBaseType=AbcGeom_GeomBase_v1"
    obj_props = o.group([geom, o.data(_property_header(".geom", 0, 0, 0, schema))])
    obj = o.group([obj_props, o.data(b"\0" * 32)])
    obj_header = struct.pack("<I", len(name)) + name.encode() + b"\xff" + struct.pack("<I", len(schema)) + schema.encode()
    top = o.group([0, obj, o.data(obj_header + b"\0" * 32)])
    meta = ";".join("%s=%s" % kv for kv in archive_metadata.items())
    # AbcCoreOgawa file version 0 and library version 10801, as the official library writes them.
    root = o.group([o.data(struct.pack("<i", 0)), o.data(struct.pack("<i", 10801)), top, o.data(meta.encode()),
                    o.data(struct.pack("<IdI", 1, 1.0, 1) + struct.pack("<d", 0.0)), o.data(b"")])
    with open(path, "wb") as f:
        f.write(o.finish(root))
