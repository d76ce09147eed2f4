// The writer half of io/AlembicCurves.h: builds the archive bottom-up (samples, properties,
// compounds, objects, root) into one Ogawa buffer and writes it atomically.
#include "io/AlembicCurves.h"

#include "io/AlembicFormat.h"
#include "io/AtomicFile.h"
#include "io/ByteCursor.h"
#include "io/Ogawa.h"
#include "io/WriteCheck.h"
#include "model/Error.h"

#include <cmath>
#include <cstring>
#include <map>
#include <stdexcept>
#include <tuple>
#include <utility>

namespace hairdig {

namespace {

using namespace abc;

void pushHinted(std::string& out, std::uint32_t v, std::uint32_t hint) {
  if (hint == 0) out.push_back(static_cast<char>(v));
  else if (hint == 1) appendLE<std::uint16_t>(out, static_cast<std::uint16_t>(v));
  else appendLE<std::uint32_t>(out, v);
}

template <class T>
std::string_view bytesOf(const std::vector<T>& v) {
  return {reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T)};
}

// The archive being written: the Ogawa buffer, the metadata table and the sample store that
// writes identical samples once (AbcCoreOgawa's WrittenSampleMap).
struct Archive {
  ogawa::Writer ogawa;
  MetadataTable meta;
  // (digest, size, pod) -> data node; scalars share across pods (the official key masks their
  // pod to int8), arrays only within one pod.
  std::map<std::tuple<std::uint64_t, std::uint64_t, std::uint64_t, int>, std::uint64_t> written;

  std::uint64_t sample(std::string_view values, int pod) {
    if (values.empty()) return ogawa::kEmptyData;
    const auto key = alembicSampleKey(values);
    const auto id = std::make_tuple(key[0], key[1], std::uint64_t(values.size()), pod);
    if (const auto it = written.find(id); it != written.end()) return it->second;
    std::string digest;
    appendLE<std::uint64_t>(digest, key[0]);
    appendLE<std::uint64_t>(digest, key[1]);
    return written[id] = ogawa.addData({digest, values});
  }
};

// One compound property being filled: its child groups and their packed headers.
class Compound {
 public:
  explicit Compound(Archive& a) : a_(a) {}

  // A one-sample array property of `count` values of pod x extent (values.size() bytes).
  void array(const std::string& name, const std::string& meta, Pod pod, std::uint8_t extent, std::string_view values) {
    const std::size_t count = values.size() / (podBytes(pod) * extent);
    children_.push_back(a_.ogawa.addGroup({a_.sample(values, pod), ogawa::kEmptyData}));
    header(name, meta, count == 1 ? std::uint32_t(kArray) | 1u : std::uint32_t(kArray), pod, extent);
  }
  void scalar(const std::string& name, const std::string& meta, Pod pod, std::uint8_t extent, std::string_view values) {
    children_.push_back(a_.ogawa.addGroup({a_.sample(values, kInt8)}));
    header(name, meta, kScalar, pod, extent);
  }
  void compound(const std::string& name, const std::string& meta, std::uint64_t group) {
    children_.push_back(group);
    header(name, meta, kCompound, 0, 0);
  }
  std::uint64_t finish() {
    if (!headers_.empty()) children_.push_back(a_.ogawa.addData({headers_}));
    return a_.ogawa.addGroup(children_);
  }

 private:
  // WritePropertyInfo for one sample at time sampling 0: constant and homogenous.
  void header(const std::string& name, const std::string& meta, std::uint32_t type, std::uint32_t pod,
              std::uint32_t extent) {
    const std::size_t longest = std::max<std::size_t>({name.size(), meta.size(), 1});
    const std::uint32_t hint = longest < 256 ? 0 : longest < 65536 ? 1 : 2;
    const std::uint8_t index = a_.meta.index(meta);
    std::uint32_t info = (hint << kHintShift) | (std::uint32_t(index) << kMetaShift);
    if (type != kCompound)
      info |= type | (pod << kPodShift) | kConstant | kHomogenous | (extent << kExtentShift);
    appendLE<std::uint32_t>(headers_, info);
    if (type != kCompound) pushHinted(headers_, 1, hint);  // one sample
    pushHinted(headers_, static_cast<std::uint32_t>(name.size()), hint);
    headers_ += name;
    if (index == kInlineMeta) {
      pushHinted(headers_, static_cast<std::uint32_t>(meta.size()), hint);
      headers_ += meta;
    }
  }

  Archive& a_;
  std::vector<std::uint64_t> children_;
  std::string headers_;
};

std::string geomParamMeta(const char* scope, Pod pod, int extent, const char* interpretation = nullptr) {
  std::map<std::string, std::string> kv{{"arrayExtent", "1"},
                                        {"geoScope", scope},
                                        {"isGeomParam", "true"},
                                        {"podExtent", std::to_string(extent)},
                                        {"podName", podName(pod)}};
  if (interpretation) kv["interpretation"] = interpretation;
  return serializeMetadata(kv);
}

void checkInputs(const Hairstyle& hs, const GroomAttributes& g, const std::string& name) {
  hs.checkInvariants();
  if (hs.strandCount() > 0x7fffffffull || hs.pointCount() > 0x7fffffffull)
    throwInputError(name, "too many strands or points for Alembic's int32 vertex counts");
  // Non-finite data here is a failure of whatever computed it (CLI exit 1), never a file with inf.
  for (std::size_t i = 0; i < hs.pointCount(); ++i)
    if (!hs.points()[i].allFinite())
      throw std::runtime_error(name + ": point " + std::to_string(i) + " is not finite; refusing to write it");
  for (float t : hs.thickness())
    if (!std::isfinite(t) || t < 0)
      throw std::runtime_error(name + ": a thickness is negative or not finite; refusing to write it");
  const auto perStrand = [&](std::size_t n, const char* what) {
    if (n != 0 && n != hs.strandCount())
      throw std::invalid_argument(name + ": " + what + " has " + std::to_string(n) + " values for " +
                                  std::to_string(hs.strandCount()) + " strands");
  };
  perStrand(g.groupId.size(), "groom_group_id");
  perStrand(g.guide.size(), "groom_guide");
  perStrand(g.rootUV.size(), "groom_root_uv");
}

// .arbGeomParams: the Unreal groom attributes.
std::uint64_t groomParams(Archive& a, const Hairstyle& hs, const GroomAttributes& g, std::string_view widths,
                          const char* widthScope) {
  Compound arb(a);
  const std::vector<std::int32_t> major{1}, minor{5}, zero{0};
  arb.array("groom_version_major", geomParamMeta("con", kInt32, 1), kInt32, 1, bytesOf(major));
  arb.array("groom_version_minor", geomParamMeta("con", kInt32, 1), kInt32, 1, bytesOf(minor));
  arb.array("groom_width", geomParamMeta(widthScope, kFloat32, 1), kFloat32, 1, widths);
  if (g.groupId.empty()) arb.array("groom_group_id", geomParamMeta("con", kInt32, 1), kInt32, 1, bytesOf(zero));
  else arb.array("groom_group_id", geomParamMeta("uni", kInt32, 1), kInt32, 1, bytesOf(g.groupId));
  if (!g.guide.empty()) arb.array("groom_guide", geomParamMeta("uni", kInt32, 1), kInt32, 1, bytesOf(g.guide));
  if (!g.rootUV.empty()) {
    std::vector<float> uv;
    uv.reserve(2 * g.rootUV.size());
    for (const auto& t : g.rootUV) uv.insert(uv.end(), {t.x(), t.y()});
    arb.array("groom_root_uv", geomParamMeta("uni", kFloat32, 2, "vector"), kFloat32, 2, bytesOf(uv));
  }
  if (hs.hasColors()) {
    static_assert(sizeof(Vec3f) == 12);
    const std::string_view rgb(reinterpret_cast<const char*>(hs.colors().data()), 12 * hs.colors().size());
    arb.array("groom_color", geomParamMeta("vtx", kFloat32, 3, "rgb"), kFloat32, 3, rgb);
  }
  return arb.finish();
}

// The curves object's properties compound: .geom with the Curve_v2 schema.
std::uint64_t curvesProperties(Archive& a, const Hairstyle& hs, LengthUnit units, const GroomAttributes& g) {
  Compound geom(a);
  std::vector<double> box(6, 0.0);
  Vec3f lo, hi;
  if (hs.bounds(lo, hi))
    for (int k = 0; k < 3; ++k) box[k] = lo[k], box[3 + k] = hi[k];
  geom.scalar(".selfBnds", "interpretation=box", kFloat64, 6, bytesOf(box));
  static_assert(sizeof(Vec3f) == 12, "points are stored as packed float triples");
  geom.array("P", "geoScope=vtx;interpretation=point", kFloat32, 3,
             std::string_view(reinterpret_cast<const char*>(hs.points().data()), 12 * hs.pointCount()));
  std::vector<std::int32_t> counts(hs.strandCount());
  for (std::size_t i = 0; i < counts.size(); ++i) counts[i] = static_cast<std::int32_t>(hs.strandSize(i));
  geom.array("nVertices", "", kInt32, 1, bytesOf(counts));
  const std::vector<std::uint8_t> basisAndType{1, 0, 0, 0};  // linear, non-periodic, no basis
  geom.scalar("curveBasisAndType", "", kUint8, 4, bytesOf(basisAndType));
  // Per-vertex widths from the thickness; without one a single constant width (0.07 mm).
  const std::vector<float> constant{static_cast<float>(0.07 / millimetresPer(units))};
  const char* scope = hs.hasThickness() ? "vtx" : "con";
  const std::string_view widths = hs.hasThickness() ? bytesOf(hs.thickness()) : bytesOf(constant);
  geom.array("width", geomParamMeta(scope, kFloat32, 1), kFloat32, 1, widths);
  geom.compound(".arbGeomParams", "", groomParams(a, hs, g, widths, scope));
  Compound top(a);
  top.compound(".geom", "schema=AbcGeom_Curve_v2;schemaBaseType=AbcGeom_GeomBase_v1", geom.finish());
  return top.finish();
}

// Object headers of a parent's children (name, metadata) followed by the 32 hash bytes.
std::string objectHeaders(Archive& a, const std::vector<std::pair<std::string, std::string>>& children) {
  std::string out;
  for (const auto& [name, meta] : children) {
    appendLE<std::uint32_t>(out, static_cast<std::uint32_t>(name.size()));
    out += name;
    const std::uint8_t index = a.meta.index(meta);
    out.push_back(static_cast<char>(index));
    if (index == kInlineMeta) {
      appendLE<std::uint32_t>(out, static_cast<std::uint32_t>(meta.size()));
      out += meta;
    }
  }
  out.append(32, '\0');
  return out;
}

// Time sampling 0 (identity: one sample per cycle of 1 s starting at 0) with its max sample count.
std::string identityTimeSampling() {
  std::string out;
  appendLE<std::uint32_t>(out, 1);
  appendLE<double>(out, 1.0);
  appendLE<std::uint32_t>(out, 1);
  appendLE<double>(out, 0.0);
  return out;
}

}  // namespace

std::array<std::uint64_t, 2> alembicSampleKey(std::string_view bytes) {
  std::uint64_t h[2];
  murmur3x64_128(bytes.data(), bytes.size(), h);
  return {h[0], h[1]};
}

std::string serializeAlembicCurves(const Hairstyle& hs, LengthUnit units, const std::string& name,
                                   const GroomAttributes& groom, UpAxis up) {
  checkInputs(hs, groom, name);
  Archive a;
  a.ogawa.reserve(1024 + hs.pointCount() * (hs.hasThickness() ? 20 : 12) + hs.colors().size() * 12 +
                  hs.strandCount() * 16);
  std::string version, library;
  appendLE<std::int32_t>(version, kOgawaFileVersion);
  appendLE<std::int32_t>(library, kLibraryVersion);
  const std::uint64_t versionRef = a.ogawa.addData({version});
  const std::uint64_t libraryRef = a.ogawa.addData({library});

  const std::uint64_t curveProps = curvesProperties(a, hs, units, groom);
  const std::string curveMeta =
      "schema=AbcGeom_Curve_v2;schemaBaseType=AbcGeom_GeomBase_v1;schemaObjTitle=AbcGeom_Curve_v2:.geom";
  const std::uint64_t curveObject = a.ogawa.addGroup({curveProps, a.ogawa.addData({objectHeaders(a, {})})});
  const std::uint64_t top =
      a.ogawa.addGroup({ogawa::kEmptyGroup, curveObject, a.ogawa.addData({objectHeaders(a, {{"hair", curveMeta}})})});

  const std::string archiveMeta = serializeMetadata({
      {"_ai_AlembicVersion", "Alembic 1.8.1 (layout written by hairdig)"},
      {"_ai_Application", "hairdig"},
      {"_ai_UserDescription",
       std::string("hairdig strands, units ") + lengthUnitName(units) + ", " + upAxisName(up) + " up"},
      {"hairdig_units", lengthUnitName(units)},
      {"hairdig_up", upAxisName(up)},
  });
  const std::uint64_t metaRef = a.ogawa.addData({archiveMeta});
  const std::uint64_t timeRef = a.ogawa.addData({identityTimeSampling()});
  const std::string table = a.meta.encode();
  const std::uint64_t tableRef = a.ogawa.addData({table});
  return a.ogawa.finish(a.ogawa.addGroup({versionRef, libraryRef, top, metaRef, timeRef, tableRef}));
}

void writeAlembicCurves(const std::string& path, const Hairstyle& hs, LengthUnit units, const GroomAttributes& groom,
                        UpAxis up) {
  checkWritableHairstyle(path, hs, millimetresPer(units));
  writeFileAtomically(path, serializeAlembicCurves(hs, units, path, groom, up));
}

}  // namespace hairdig
