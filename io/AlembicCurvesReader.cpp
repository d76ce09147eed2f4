// The reader half of io/AlembicCurves.h: validates the AbcCoreOgawa structure while walking the
// object hierarchy and collects every curves object's first sample.
#include "io/AlembicCurves.h"

#include "io/AlembicFormat.h"
#include "io/AtomicFile.h"
#include "io/ByteCursor.h"
#include "io/Ogawa.h"
#include "model/Error.h"
#include "model/Log.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <map>
#include <optional>

namespace hairdig {

namespace {

using namespace abc;

constexpr int kMaxObjectDepth = 64;

struct Property {
  std::string name, meta;
  std::uint32_t type = kCompound;  // kCompound, kScalar or kArray
  std::uint8_t pod = 0, extent = 0;
  std::uint32_t samples = 0;
  std::uint64_t ref = 0;     // the property's group
  std::uint64_t offset = 0;  // where its header starts (for messages)
};

// Little-endian fields of 1, 2 or 4 bytes inside one data node, with file offsets for errors.
class Fields {
 public:
  Fields(const ogawa::Reader& r, std::string_view bytes, std::uint64_t base) : r_(r), s_(bytes), base_(base) {}
  bool done() const { return pos_ == s_.size(); }
  std::uint64_t offset() const { return base_ + pos_; }
  std::uint32_t hinted(std::uint32_t hint, const char* what) {
    const std::size_t n = hint == 0 ? 1 : hint == 1 ? 2 : 4;
    const std::string_view b = take(n, what);
    std::uint32_t v = 0;
    for (std::size_t i = n; i > 0; --i) v = (v << 8) | static_cast<unsigned char>(b[i - 1]);
    return v;
  }
  std::string_view take(std::size_t n, const char* what) {
    if (n > s_.size() - pos_)
      r_.fail(std::string("truncated ") + what + ": needs " + std::to_string(n) + " bytes, " +
                  std::to_string(s_.size() - pos_) + " remain in the header block",
              offset());
    const std::string_view v = s_.substr(pos_, n);
    pos_ += n;
    return v;
  }

 private:
  const ogawa::Reader& r_;
  std::string_view s_;
  std::uint64_t base_;
  std::size_t pos_ = 0;
};

struct Context {
  ogawa::Reader r;
  const char* base = nullptr;          // the file's first byte (views into it give offsets)
  std::vector<std::string> table{""};  // indexed metadata, 0 = empty
  std::uint64_t copyBudget = 0;        // bytes of sample data still allowed to be copied
};

std::string resolveMeta(Context& c, Fields& f, std::uint32_t index, std::uint32_t lenHint) {
  if (index == kInlineMeta) {
    const std::uint32_t len = f.hinted(lenHint, "metadata length");
    return std::string(f.take(len, "metadata"));
  }
  if (index >= c.table.size())
    c.r.fail("metadata index " + std::to_string(index) + " is not in the table of " +
                 std::to_string(c.table.size() - 1) + " entries",
             f.offset());
  return c.table[index];
}

// The properties of a compound group: [child groups..., packed headers].
std::vector<Property> readCompound(Context& c, std::uint64_t ref) {
  const std::vector<std::uint64_t> children = c.r.group(ref);
  std::vector<Property> props;
  if (children.empty()) return props;
  if (!ogawa::Reader::isData(children.back()))
    c.r.fail("a property compound lacks its header block", ogawa::Reader::offsetOf(ref));
  const std::string_view hd = c.r.data(children.back());
  Fields f(c.r, hd, ogawa::Reader::offsetOf(children.back()) + 8);
  while (!f.done()) {
    Property p;
    p.offset = f.offset();
    const std::uint32_t info = f.hinted(2, "property info");
    const std::uint32_t hint = (info >> kHintShift) & kHintMask;
    if (hint == 3) c.r.fail("property header has an invalid size hint", p.offset);
    p.type = (info & kTypeMask) == 3 ? std::uint32_t(kArray) : (info & kTypeMask);
    if (p.type != kCompound) {
      p.pod = static_cast<std::uint8_t>((info >> kPodShift) & kPodMask);
      p.extent = static_cast<std::uint8_t>((info >> kExtentShift) & kExtentMask);
      if (p.pod >= kNumPods) c.r.fail("property has an unknown data type " + std::to_string(p.pod), p.offset);
      p.samples = f.hinted(hint, "sample count");
      if (info & kHasFirstLast) {
        f.hinted(hint, "first changed sample");
        f.hinted(hint, "last changed sample");
      }
      if (info & kHasTimeSampling) f.hinted(hint, "time sampling index");
    }
    const std::uint32_t nameLen = f.hinted(hint, "property name length");
    if (nameLen == 0) c.r.fail("property has an empty name", p.offset);
    p.name = std::string(f.take(nameLen, "property name"));
    p.meta = resolveMeta(c, f, (info >> kMetaShift) & kMetaMask, hint);
    if (props.size() + 1 >= children.size())
      c.r.fail("the compound holds more property headers than property groups", p.offset);
    p.ref = children[props.size()];
    props.push_back(std::move(p));
  }
  if (props.size() + 1 != children.size())
    c.r.fail("the compound has " + std::to_string(children.size() - 1) + " property groups but " +
                 std::to_string(props.size()) + " headers",
             ogawa::Reader::offsetOf(ref));
  return props;
}

const Property* find(const std::vector<Property>& props, std::string_view name) {
  for (const auto& p : props)
    if (p.name == name) return &p;
  return nullptr;
}

// Sample 0 of an array (or scalar) property: the values after the 16-byte key, checked for
// type, extent and dimensions. Empty when the property has no sample.
std::string_view sampleValues(Context& c, const Property& p, std::initializer_list<std::uint8_t> pods, int extent,
                              const std::string& what) {
  if (p.type == kCompound) c.r.fail(what + " is a compound, expected values", p.offset);
  bool podOk = false;
  for (auto q : pods) podOk |= q == p.pod;
  if (!podOk || (extent > 0 && p.extent != extent))
    c.r.fail(what + " holds " + podName(p.pod) + " x" + std::to_string(p.extent) + " values, not the expected " +
                 podName(*pods.begin()) + " x" + std::to_string(extent),
             p.offset);
  if (p.samples == 0) return {};
  const std::vector<std::uint64_t> children = c.r.group(p.ref);
  const std::size_t needed = p.type == kArray ? 2 : 1;
  if (children.size() < needed)
    c.r.fail(what + " declares samples but its group holds none", ogawa::Reader::offsetOf(p.ref));
  const std::string_view d = c.r.data(children[0]);
  if (d.empty()) return {};
  const std::size_t item = podBytes(p.pod) * p.extent;
  const std::uint64_t at = ogawa::Reader::offsetOf(children[0]);
  if (item == 0 || d.size() < 16 || (d.size() - 16) % item != 0)
    c.r.fail(what + " sample of " + std::to_string(d.size()) + " bytes is not a 16-byte key plus whole " +
                 std::to_string(item) + "-byte values",
             at);
  if (p.type == kArray) {
    const std::string_view dims = c.r.data(children[1]);
    if (dims.size() % 8 != 0) c.r.fail(what + " dimensions are not whole u64 values", ogawa::Reader::offsetOf(children[1]));
    unsigned __int128 product = 1;
    for (std::size_t i = 0; i < dims.size(); i += 8) {
      product *= ByteCursor::decode<std::uint64_t>(dims.data() + i, false);
      if (product > d.size()) break;
    }
    if (!dims.empty() && product != (d.size() - 16) / item)
      c.r.fail(what + " dimensions do not match its " + std::to_string((d.size() - 16) / item) + " values",
               ogawa::Reader::offsetOf(children[1]));
  }
  if (d.size() - 16 > c.copyBudget)
    c.r.fail("the curves' samples add up to far more than the file holds (shared samples)", at);
  c.copyBudget -= d.size() - 16;
  return d.substr(16);
}

template <class T>
std::vector<T> decodeAll(std::string_view v) {
  std::vector<T> out(v.size() / sizeof(T));
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = ByteCursor::decode<T>(v.data() + i * sizeof(T), false);
  return out;
}

// Integer values of any integral pod as int32 (clamped), for groom_group_id / groom_guide.
std::vector<std::int32_t> decodeInts(std::string_view v, std::uint8_t pod) {
  std::vector<std::int32_t> out;
  const std::size_t n = podBytes(pod);
  out.reserve(v.size() / n);
  for (std::size_t i = 0; i + n <= v.size(); i += n) {
    long long x = 0;
    const char* p = v.data() + i;
    switch (pod) {
      case kBool: case kUint8: x = static_cast<unsigned char>(*p); break;
      case kInt8: x = static_cast<signed char>(*p); break;
      case kUint16: x = ByteCursor::decode<std::uint16_t>(p, false); break;
      case kInt16: x = ByteCursor::decode<std::int16_t>(p, false); break;
      case kUint32: x = ByteCursor::decode<std::uint32_t>(p, false); break;
      case kInt32: x = ByteCursor::decode<std::int32_t>(p, false); break;
      case kUint64: x = static_cast<long long>(std::min<std::uint64_t>(ByteCursor::decode<std::uint64_t>(p, false), 1ull << 40)); break;
      default: x = ByteCursor::decode<std::int64_t>(p, false); break;
    }
    out.push_back(static_cast<std::int32_t>(std::clamp<long long>(x, INT32_MIN, INT32_MAX)));
  }
  return out;
}

// Everything collected so far over all curve objects.
struct Collected {
  std::vector<Vec3f> points;
  std::vector<std::uint32_t> offsets{0};
  std::vector<float> thickness;
  std::vector<Vec3f> colors;
  GroomAttributes groom;
  bool allThickness = true, allColors = true, allGroup = true, allGuide = true, allUV = true;
  std::vector<AlembicCurveObject> objects;
  std::map<std::string, std::pair<std::string, int>> otherSchemas;  // schema -> first path, count
};

// Per-strand values expanded to one per vertex, or kept per strand: `count` values for a curve
// object with `curves` curves and `vertices` vertices. Returns false for a single constant value.
enum class Scope { Vertex, Curve, Constant };
Scope scopeOf(Context& c, const Property& p, std::size_t count, std::size_t curves, std::size_t vertices,
              const std::string& what) {
  const std::string scope = metadataValue(p.meta, "geoScope");
  if (scope == "con" && count == 1) return Scope::Constant;
  if (count == vertices) return Scope::Vertex;
  if (count == curves) return Scope::Curve;
  if (count == 1) return Scope::Constant;
  c.r.fail(what + " has " + std::to_string(count) + " values for " + std::to_string(curves) + " curves and " +
               std::to_string(vertices) + " vertices",
           p.offset);
}

// width (plain or indexed: .vals + .indices) -> one value per vertex, or empty.
std::vector<float> readWidths(Context& c, const Property& w, const std::vector<std::int32_t>& counts,
                              std::size_t vertices, AlembicCurveObject& info) {
  std::vector<float> vals;
  const Property* scopeProp = &w;
  std::vector<std::uint32_t> indices;
  if (w.type == kCompound) {
    const auto sub = readCompound(c, w.ref);
    const Property* v = find(sub, ".vals");
    const Property* ix = find(sub, ".indices");
    if (!v) return {};
    vals = decodeAll<float>(sampleValues(c, *v, {kFloat32}, 1, "width .vals"));
    if (ix) indices = decodeAll<std::uint32_t>(sampleValues(c, *ix, {kUint32}, 1, "width .indices"));
    for (auto i : indices)
      if (i >= vals.size()) c.r.fail("width index " + std::to_string(i) + " is out of range", ix->offset);
    if (ix) {
      std::vector<float> expanded(indices.size());
      for (std::size_t i = 0; i < indices.size(); ++i) expanded[i] = vals[indices[i]];
      vals.swap(expanded);
    }
  } else {
    vals = decodeAll<float>(sampleValues(c, w, {kFloat32}, 1, "width"));
  }
  for (float t : vals)
    if (!std::isfinite(t) || t < 0) c.r.fail("a width is negative or not finite", scopeProp->offset);
  info.widthScope = metadataValue(w.meta, "geoScope");
  if (vals.empty()) return {};
  switch (scopeOf(c, *scopeProp, vals.size(), counts.size(), vertices, "width")) {
    case Scope::Vertex: return vals;
    case Scope::Constant: info.widthScope = "con"; return {};
    case Scope::Curve: {
      std::vector<float> out;
      out.reserve(vertices);
      for (std::size_t i = 0; i < counts.size(); ++i) out.insert(out.end(), std::size_t(counts[i]), vals[i]);
      return out;
    }
  }
  return {};
}

// The Unreal groom attributes of one curves object (colours per vertex; ids, guides, UVs per curve).
void readGroomParams(Context& c, const Property& arb, std::size_t curves, std::size_t vertices,
                     std::vector<Vec3f>& colors, GroomAttributes& g) {
  for (const auto& p : readCompound(c, arb.ref)) {
    if (p.type == kCompound) continue;
    if (p.name == "groom_color" && p.pod == kFloat32 && p.extent == 3) {
      const auto v = decodeAll<float>(sampleValues(c, p, {kFloat32}, 3, "groom_color"));
      if (v.size() == 3 * vertices) {
        colors.resize(vertices);
        for (std::size_t i = 0; i < vertices; ++i) colors[i] = Vec3f(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
        if (!std::all_of(colors.begin(), colors.end(), [](const Vec3f& x) { return x.allFinite(); }))
          c.r.fail("groom_color holds a non-finite value", p.offset);
      }
    } else if ((p.name == "groom_group_id" || p.name == "groom_guide") && podBytes(p.pod) > 0 && p.pod <= kInt64 &&
               p.extent == 1) {
      const auto v = decodeInts(sampleValues(c, p, {p.pod}, 1, p.name), p.pod);
      auto& dst = p.name == "groom_guide" ? g.guide : g.groupId;
      if (v.size() == curves) dst = v;
      else if (v.size() == 1) dst.assign(curves, v[0]);
    } else if (p.name == "groom_root_uv" && p.pod == kFloat32 && p.extent == 2) {
      const auto v = decodeAll<float>(sampleValues(c, p, {kFloat32}, 2, "groom_root_uv"));
      if (v.size() == 2 * curves)
        for (std::size_t i = 0; i < curves; ++i) g.rootUV.emplace_back(v[2 * i], v[2 * i + 1]);
    }
  }
}

void readCurves(Context& c, std::uint64_t propsRef, const std::string& path, Collected& out) {
  const auto top = readCompound(c, propsRef);
  const Property* geomProp = find(top, ".geom");
  if (!geomProp || geomProp->type != kCompound)
    c.r.fail(path + ": the curves object has no .geom compound", ogawa::Reader::offsetOf(propsRef));
  const auto geom = readCompound(c, geomProp->ref);
  const Property* P = find(geom, "P");
  const Property* nv = find(geom, "nVertices");
  if (!P || !nv) c.r.fail(path + ": the curves lack " + std::string(P ? "nVertices" : "P"), geomProp->offset);
  AlembicCurveObject info;
  info.path = path;
  const std::string_view pos = sampleValues(c, *P, {kFloat32}, 3, path + " P");
  const std::vector<std::int32_t> counts = decodeAll<std::int32_t>(sampleValues(c, *nv, {kInt32}, 1, path + " nVertices"));
  const std::size_t vertices = pos.size() / 12;
  std::uint64_t sum = 0;
  for (auto n : counts) {
    if (n < 0) c.r.fail(path + ": negative vertex count " + std::to_string(n), nv->offset);
    sum += std::uint64_t(n);
  }
  if (sum != vertices)
    c.r.fail(path + ": nVertices add up to " + std::to_string(sum) + " but P holds " + std::to_string(vertices) +
                 " positions",
             nv->offset);
  if (out.points.size() + vertices > 0xffffffffull) c.r.fail(path + ": too many vertices", P->offset);
  info.curves = counts.size();
  info.vertices = vertices;
  if (const Property* bt = find(geom, "curveBasisAndType")) {
    const std::string_view b = sampleValues(c, *bt, {kUint8}, 4, path + " curveBasisAndType");
    if (b.size() == 4) info.type = b[0], info.wrap = b[1], info.basis = b[2];
  }
  if (const Property* sb = find(geom, ".selfBnds")) {
    const auto box = decodeAll<double>(sampleValues(c, *sb, {kFloat64}, 6, path + " .selfBnds"));
    if (box.size() == 6) {
      info.hasSelfBounds = true;
      std::copy(box.begin(), box.end(), info.selfBounds.begin());
    }
  }
  std::vector<float> widths;
  if (const Property* w = find(geom, "width")) widths = readWidths(c, *w, counts, vertices, info);
  std::vector<Vec3f> colors;
  GroomAttributes g;
  if (const Property* arb = find(geom, ".arbGeomParams"); arb && arb->type == kCompound)
    readGroomParams(c, *arb, counts.size(), vertices, colors, g);

  const std::size_t first = out.points.size();
  out.points.resize(first + vertices);
  static_assert(sizeof(Vec3f) == 12, "points are packed float triples");
  if constexpr (std::endian::native == std::endian::little) {
    if (vertices) std::memcpy(static_cast<void*>(out.points.data() + first), pos.data(), pos.size());
  } else {
    for (std::size_t i = 0; i < vertices; ++i)
      for (int k = 0; k < 3; ++k) out.points[first + i][k] = ByteCursor::decode<float>(pos.data() + 12 * i + 4 * k, false);
  }
  for (std::size_t i = 0; i < vertices; ++i)
    if (!out.points[first + i].allFinite())
      for (int k = 0; k < 3; ++k)
        if (!std::isfinite(out.points[first + i][k]))
          c.r.fail(path + ": position " + std::to_string(i) + " is not finite",
                   std::uint64_t(pos.data() - c.base) + 12 * i + 4 * k);
  for (auto n : counts) out.offsets.push_back(out.offsets.back() + std::uint32_t(n));
  const auto merge = [&](auto& dst, auto& src, bool& all, std::size_t size) {
    all = all && src.size() == size;
    if (all) dst.insert(dst.end(), src.begin(), src.end());
    else dst.clear();
  };
  merge(out.thickness, widths, out.allThickness, vertices);
  merge(out.colors, colors, out.allColors, vertices);
  merge(out.groom.groupId, g.groupId, out.allGroup, counts.size());
  merge(out.groom.guide, g.guide, out.allGuide, counts.size());
  merge(out.groom.rootUV, g.rootUV, out.allUV, counts.size());
  if (info.type != 1) logWarning(c.r.name(), ": ", path, " holds ", info.type == 0 ? "cubic" : "variable-order",
                                 " curves; read as their control points");
  if (info.wrap == 1) logWarning(c.r.name(), ": ", path, " holds periodic curves; read open (no closing segment)");
  out.objects.push_back(std::move(info));
}

struct Walk {
  std::string path;         // this object's full name
  int depth = 0;
  std::string transformed;  // the nearest ancestor Xform with values ("" when all are identity)
};

void walkObject(Context& c, std::uint64_t ref, const Walk& w, Collected& out);

// True when an Xform object's .xform compound stores values (.vals), i.e. it is not the identity.
bool xformHasValues(Context& c, const std::vector<std::uint64_t>& objectChildren) {
  if (objectChildren.empty() || ogawa::Reader::isData(objectChildren[0])) return false;
  const auto props = readCompound(c, objectChildren[0]);
  const Property* x = find(props, ".xform");
  if (!x || x->type != kCompound) return false;
  return find(readCompound(c, x->ref), ".vals") != nullptr;
}

// The child objects of an object group already read: [properties, child objects..., child
// headers + 32 hash bytes]. Curves objects are collected, every other object is walked.
void walkChildren(Context& c, const std::vector<std::uint64_t>& children, const Walk& w, Collected& out) {
  const std::string& path = w.path;
  if (w.depth > kMaxObjectDepth)
    c.r.fail("the object hierarchy is deeper than " + std::to_string(kMaxObjectDepth) + " levels (cyclic?) at " +
                 (path.size() > 60 ? path.substr(0, 60) + "..." : path),
             children.empty() ? 0 : ogawa::Reader::offsetOf(children.back()));
  if (children.size() < 2 || !ogawa::Reader::isData(children.back())) return;
  const std::string_view hd = c.r.data(children.back());
  const std::uint64_t at = ogawa::Reader::offsetOf(children.back()) + 8;
  if (hd.size() < 32) c.r.fail("object headers lack their 32 hash bytes", at);
  Fields f(c.r, hd.substr(0, hd.size() - 32), at);
  std::size_t index = 1;
  while (!f.done()) {
    const std::uint32_t nameLen = f.hinted(2, "object name length");
    if (nameLen == 0) c.r.fail("object has an empty name", f.offset());
    const std::string name(f.take(nameLen, "object name"));
    const std::uint32_t metaIndex = f.hinted(0, "object metadata index");
    const std::string meta = resolveMeta(c, f, metaIndex, 2);
    if (index + 1 >= children.size()) c.r.fail("more object headers than child objects under " + path, f.offset());
    const std::uint64_t child = children[index++];
    const std::string childPath = (path == "/" ? "/" : path + "/") + name;
    const std::string schema = metadataValue(meta, "schema");
    if (schema.rfind("AbcGeom_Curve_v", 0) == 0) {
      const auto grand = c.r.group(child);
      if (grand.empty() || ogawa::Reader::isData(grand[0]) || grand[0] == ogawa::kEmptyGroup)
        c.r.fail(childPath + ": the curves object has no properties", ogawa::Reader::offsetOf(child));
      readCurves(c, grand[0], childPath, out);
      if (!w.transformed.empty())
        logWarning(c.r.name(), ": ", childPath, " is read in its own frame; the transform of ", w.transformed,
                   " is not applied");
      walkChildren(c, grand, {childPath, w.depth + 1, w.transformed}, out);
      continue;
    }
    if (!schema.empty()) {
      auto& e = out.otherSchemas[schema];
      if (e.second++ == 0) e.first = childPath;
    }
    const auto grand = c.r.group(child);
    Walk next{childPath, w.depth + 1, w.transformed};
    if (next.transformed.empty() && schema.rfind("AbcGeom_Xform_v", 0) == 0 && xformHasValues(c, grand))
      next.transformed = childPath;
    walkChildren(c, grand, next, out);
  }
  if (index + 1 != children.size())
    c.r.fail(path + " has " + std::to_string(children.size() - 2) + " child objects but " + std::to_string(index - 1) +
                 " headers",
             at);
}

void walkObject(Context& c, std::uint64_t ref, const Walk& w, Collected& out) {
  if (ogawa::Reader::isData(ref)) c.r.fail(w.path + " is a data node, not an object", ogawa::Reader::offsetOf(ref));
  walkChildren(c, c.r.group(ref), w, out);
}

std::string foundList(const Collected& out) {
  std::string s;
  for (const auto& [schema, e] : out.otherSchemas) {
    if (!s.empty()) s += ", ";
    s += schema + " at " + e.first;
    if (e.second > 1) s += " and " + std::to_string(e.second - 1) + " more";
  }
  return s.empty() ? "no schema objects" : s;
}

}  // namespace

AlembicCurvesFile parseAlembicCurves(std::string_view bytes, const std::string& name) {
  Context c{ogawa::Reader(bytes, name), bytes.data()};
  c.copyBudget = 8 * std::uint64_t(bytes.size()) + (1u << 20);
  const std::vector<std::uint64_t> root = c.r.group(c.r.root());
  if (root.size() < 6)
    c.r.fail("not an Alembic archive: the root group has " + std::to_string(root.size()) + " children, expected 6",
             c.r.root());
  const std::string_view version = c.r.data(root[0]);
  if (version.size() != 4 || ByteCursor::decode<std::int32_t>(version.data(), false) != kOgawaFileVersion)
    c.r.fail("unsupported AbcCoreOgawa file version", ogawa::Reader::offsetOf(root[0]));
  AlembicCurvesFile file;
  file.archiveMetadata = std::string(c.r.data(root[3]));
  const std::string_view table = c.r.data(root[5]);
  for (std::size_t i = 0; i < table.size();) {
    const std::size_t len = static_cast<unsigned char>(table[i]);
    if (len > table.size() - i - 1)
      c.r.fail("the metadata table is truncated", ogawa::Reader::offsetOf(root[5]) + 8 + i);
    c.table.emplace_back(table.substr(i + 1, len));
    i += 1 + len;
  }
  Collected out;
  walkObject(c, root[2], {"/", 0, ""}, out);
  if (out.objects.empty())
    throwInputError(name, "no curves object (found " + foundList(out) + "); hairdig reads AbcGeom_Curve_v2 strands");

  file.strands.hairstyle.assign(std::move(out.points), std::move(out.offsets));
  if (out.allThickness) file.strands.hairstyle.thickness() = std::move(out.thickness);
  if (out.allColors) file.strands.hairstyle.colors() = std::move(out.colors);
  file.groom = std::move(out.groom);
  file.objects = std::move(out.objects);
  // hairdig_units=cm, else a "hairdig units=cm" marker inside any value (as other tools put it).
  const std::string units = metadataValue(file.archiveMetadata, "hairdig_units");
  file.strands.unitsKnown = parseLengthUnit(units, file.strands.units) ||
                            findUnitsMarker(file.archiveMetadata, file.strands.units);
  if (!file.strands.unitsKnown) file.strands.units = LengthUnit::Centimetre;
  file.strands.upKnown = parseUpAxis(metadataValue(file.archiveMetadata, "hairdig_up"), file.strands.up);
  return file;
}

StrandFile readAlembicCurves(const std::string& path) {
  return parseAlembicCurves(readWholeFile(path), path).strands;
}

}  // namespace hairdig
