#include "io/PointCloudPly.h"

#include "io/AtomicFile.h"
#include "io/ByteCursor.h"
#include "io/PlyParser.h"
#include "io/WriteCheck.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <vector>

namespace hairdig {

namespace {

using ply::Type;

// Attribute slots the vertex element can fill.
enum Slot { X, Y, Z, NX, NY, NZ, OX, OY, OZ, R, G, B, CONF, LABEL, kSlots, NONE = -1 };

int slotOf(const std::string& n) {
  static const std::array<std::pair<const char*, int>, 17> names = {{{"x", X}, {"y", Y}, {"z", Z},
      {"nx", NX}, {"ny", NY}, {"nz", NZ}, {"ox", OX}, {"oy", OY}, {"oz", OZ}, {"red", R}, {"green", G},
      {"blue", B}, {"diffuse_red", R}, {"diffuse_green", G}, {"diffuse_blue", B}, {"confidence", CONF},
      {"label", LABEL}}};
  for (const auto& [s, slot] : names)
    if (n == s) return slot;
  return NONE;
}

const char* slotName(int s) {
  static const char* names[kSlots] = {"x", "y", "z", "nx", "ny", "nz", "ox", "oy", "oz",
                                      "red", "green", "blue", "confidence", "label"};
  return names[s];
}

// Collects one vertex row's slot values and appends them to the cloud.
class VertexSink {
 public:
  VertexSink(const ply::Element& e, const std::string& name) : name_(name), slotOfProp_(e.props.size(), NONE) {
    for (std::size_t k = 0; k < e.props.size(); ++k) {
      const ply::Property& p = e.props[k];
      const int s = slotOf(p.name);
      if (s == NONE) continue;
      if (p.isList) throwInputError(name, "vertex property " + p.name + " must be a scalar, not a list", -1, p.line);
      slotOfProp_[k] = s;
      has_[s] = true;
      types_[s] = p.type;
    }
    for (int s : {X, Y, Z})
      if (!has_[s]) throwInputError(name, std::string("vertex element lacks the required property ") + slotName(s), -1, e.line);
    for (int base : {NX, OX, R})
      if (has_[base] || has_[base + 1] || has_[base + 2])
        for (int s = base; s < base + 3; ++s)
          if (!has_[s])
            throwInputError(name, std::string("vertex element has ") + slotName(has_[base] ? base : base + 1) +
                                      " but lacks " + slotName(s), -1, e.line);
  }

  void reserve(PointCloud& c, std::size_t n) const {
    c.positions.reserve(n);
    if (has_[NX]) c.normals.reserve(n);
    if (has_[OX]) c.orientations.reserve(n);
    if (has_[R]) c.colors.reserve(n);
    if (has_[CONF]) c.confidence.reserve(n);
    if (has_[LABEL]) c.labels.reserve(n);
  }

  // values / where: the row's values by property index (ply::forEachRow).
  void append(PointCloud& c, const double* values, const ply::Where* where) const {
    double v[kSlots] = {};
    ply::Where at[kSlots] = {};
    for (std::size_t k = 0; k < slotOfProp_.size(); ++k)
      if (slotOfProp_[k] != NONE) {
        v[slotOfProp_[k]] = values[k];
        at[slotOfProp_[k]] = where[k];
      }
    auto fail = [&](int s, const std::string& what) { ply::failAt(name_, std::string("property ") + slotName(s) + " " + what, at[s]); };
    auto toFloat = [&](int s) {
      if (!std::isfinite(v[s])) fail(s, "is not a finite number");
      // Values up to the midpoint between FLT_MAX and 2^128 round to FLT_MAX (the shortest
      // decimal of FLT_MAX, "3.4028235e+38", lies above it); beyond that they would be infinite.
      constexpr double kFltMax = std::numeric_limits<float>::max(), kRoundsToInf = 0x1.ffffffp127;
      const double a = std::abs(v[s]);
      if (a >= kRoundsToInf) fail(s, "is out of float range");
      if (a > kFltMax) return std::copysign(std::numeric_limits<float>::max(), static_cast<float>(v[s] > 0 ? 1 : -1));
      return static_cast<float>(v[s]);
    };
    auto vec = [&](int base) { return Eigen::Vector3f(toFloat(base), toFloat(base + 1), toFloat(base + 2)); };
    c.positions.push_back(vec(X));
    if (has_[NX]) c.normals.push_back(vec(NX));
    if (has_[OX]) c.orientations.push_back(vec(OX));
    if (has_[R]) {
      Eigen::Vector3f col;
      for (int k = 0; k < 3; ++k) {
        const float f = toFloat(R + k);
        switch (types_[R + k]) {
          case Type::UInt8: case Type::Int8: col[k] = f / 255.f; break;
          case Type::UInt16: case Type::Int16: col[k] = f / 65535.f; break;
          case Type::Int32: case Type::UInt32: col[k] = f / 255.f; break;
          default: col[k] = f; break;
        }
      }
      c.colors.push_back(col);
    }
    if (has_[CONF]) c.confidence.push_back(toFloat(CONF));
    if (has_[LABEL]) {
      const double l = v[LABEL];
      if (!std::isfinite(l) || l != std::floor(l) || l < double(std::numeric_limits<std::int32_t>::min()) ||
          l > double(std::numeric_limits<std::int32_t>::max()))
        fail(LABEL, "is not a 32-bit integer");
      c.labels.push_back(static_cast<std::int32_t>(l));
    }
  }

 private:
  std::string name_;
  std::vector<int> slotOfProp_;
  bool has_[kSlots] = {};
  Type types_[kSlots] = {};
};

void appendFloatText(std::string& out, float f) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof(buf), f);
  out.append(buf, r.ptr);
}

}  // namespace

PointCloud parsePointCloudPly(std::string_view bytes, const std::string& name) {
  const ply::Header h = ply::parseHeader(bytes, name);
  const int vi = h.find("vertex");
  if (vi < 0) throwInputError(name, "no vertex element in the header");
  const VertexSink sink(h.elements[std::size_t(vi)], name);
  PointCloud cloud;
  ply::RowVisitor visit;
  visit.begin = [&](std::size_t e) {
    if (int(e) == vi) sink.reserve(cloud, static_cast<std::size_t>(h.elements[e].count));
  };
  visit.row = [&](std::size_t e, std::uint64_t, const double* v, const ply::Where* w) {
    if (int(e) == vi) sink.append(cloud, v, w);
  };
  ply::forEachRow(h, bytes, name, visit);
  cloud.checkInvariants();
  return cloud;
}

PointCloud readPointCloudPly(const std::string& path) { return parsePointCloudPly(readWholeFile(path), path); }

std::string serializePointCloudPly(const PointCloud& cloud, PlyEncoding encoding, PlyColors colors) {
  cloud.checkInvariants();
  const bool ascii = encoding == PlyEncoding::Ascii;
  std::string out = "ply\n";
  out += ascii ? "format ascii 1.0\n" : "format binary_little_endian 1.0\n";
  out += "comment hairdig point cloud (millimetres, y up)\n";
  out += "element vertex " + std::to_string(cloud.size()) + "\n";
  auto props = [&](const char* type, std::initializer_list<const char*> names) {
    for (const char* n : names) out += std::string("property ") + type + " " + n + "\n";
  };
  props("float", {"x", "y", "z"});
  if (cloud.hasNormals()) props("float", {"nx", "ny", "nz"});
  if (cloud.hasOrientations()) props("float", {"ox", "oy", "oz"});
  const bool floatColors = colors == PlyColors::Float;
  if (cloud.hasColors()) props(floatColors ? "float" : "uchar", {"red", "green", "blue"});
  if (cloud.hasConfidence()) props("float", {"confidence"});
  if (cloud.hasLabels()) props("int", {"label"});
  out += "end_header\n";

  std::vector<float> floats;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    floats.clear();
    for (int k = 0; k < 3; ++k) floats.push_back(cloud.positions[i][k]);
    if (cloud.hasNormals())
      for (int k = 0; k < 3; ++k) floats.push_back(cloud.normals[i][k]);
    if (cloud.hasOrientations())
      for (int k = 0; k < 3; ++k) floats.push_back(cloud.orientations[i][k]);
    if (cloud.hasColors() && floatColors)
      for (int k = 0; k < 3; ++k) floats.push_back(cloud.colors[i][k]);
    std::uint8_t rgb[3] = {};
    if (cloud.hasColors() && !floatColors)
      for (int k = 0; k < 3; ++k) {
        const float c = cloud.colors[i][k];
        rgb[k] = static_cast<std::uint8_t>(std::lround(std::isfinite(c) ? std::clamp(c, 0.f, 1.f) * 255.f : 0.f));
      }
    if (ascii) {
      bool first = true;
      auto sep = [&] {
        if (!first) out += ' ';
        first = false;
      };
      for (float f : floats) {
        sep();
        appendFloatText(out, f);
      }
      if (cloud.hasColors() && !floatColors)
        for (int k = 0; k < 3; ++k) {
          sep();
          out += std::to_string(rgb[k]);
        }
      if (cloud.hasConfidence()) {
        sep();
        appendFloatText(out, cloud.confidence[i]);
      }
      if (cloud.hasLabels()) {
        sep();
        out += std::to_string(cloud.labels[i]);
      }
      out += '\n';
    } else {
      for (float f : floats) appendLE<float>(out, f);
      if (cloud.hasColors() && !floatColors)
        for (int k = 0; k < 3; ++k) appendLE<std::uint8_t>(out, rgb[k]);
      if (cloud.hasConfidence()) appendLE<float>(out, cloud.confidence[i]);
      if (cloud.hasLabels()) appendLE<std::int32_t>(out, cloud.labels[i]);
    }
  }
  return out;
}

void writePointCloudPly(const std::string& path, const PointCloud& cloud, PlyEncoding encoding, PlyColors colors) {
  checkWritableCoordinates(path, cloud.positions);
  for (const auto* v : {&cloud.normals, &cloud.orientations, &cloud.colors})
    checkWritableFinite(path, v->empty() ? nullptr : (*v)[0].data(), v->size(), 3, v == &cloud.colors ? "colour" : "direction");
  checkWritableFinite(path, cloud.confidence.data(), cloud.confidence.size(), 1, "confidence");
  writeFileAtomically(path, serializePointCloudPly(cloud, encoding, colors));
}

}  // namespace hairdig
