#include "io/PointCloudPly.h"

#include "io/AtomicFile.h"
#include "io/ByteCursor.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace hairdig {

namespace {

enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

bool parseType(const std::string& s, PlyType& t) {
  if (s == "char" || s == "int8") t = PlyType::Int8;
  else if (s == "uchar" || s == "uint8") t = PlyType::UInt8;
  else if (s == "short" || s == "int16") t = PlyType::Int16;
  else if (s == "ushort" || s == "uint16") t = PlyType::UInt16;
  else if (s == "int" || s == "int32") t = PlyType::Int32;
  else if (s == "uint" || s == "uint32") t = PlyType::UInt32;
  else if (s == "float" || s == "float32") t = PlyType::Float32;
  else if (s == "double" || s == "float64") t = PlyType::Float64;
  else return false;
  return true;
}

std::size_t typeSize(PlyType t) {
  switch (t) {
    case PlyType::Int8: case PlyType::UInt8: return 1;
    case PlyType::Int16: case PlyType::UInt16: return 2;
    case PlyType::Int32: case PlyType::UInt32: case PlyType::Float32: return 4;
    case PlyType::Float64: return 8;
  }
  return 1;
}

bool isFloatType(PlyType t) { return t == PlyType::Float32 || t == PlyType::Float64; }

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

struct Property {
  std::string name;
  PlyType type = PlyType::Float32;
  bool isList = false;
  PlyType countType = PlyType::UInt8;
  int slot = NONE;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> props;
  long long line = 0;
  bool isVertex() const { return name == "vertex"; }
  std::uint64_t minBinaryRowSize() const {
    std::uint64_t s = 0;
    for (const auto& p : props) s += p.isList ? typeSize(p.countType) : typeSize(p.type);
    return s;
  }
};

enum class Format { Ascii, BinLE, BinBE };

std::vector<std::string_view> splitWords(std::string_view line) {
  std::vector<std::string_view> w;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    std::size_t b = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > b) w.push_back(line.substr(b, i - b));
  }
  return w;
}

bool parseDouble(std::string_view s, double& v) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

double decodeValue(const char* p, PlyType t, bool be) {
  switch (t) {
    case PlyType::Int8: return ByteCursor::decode<std::int8_t>(p, be);
    case PlyType::UInt8: return ByteCursor::decode<std::uint8_t>(p, be);
    case PlyType::Int16: return ByteCursor::decode<std::int16_t>(p, be);
    case PlyType::UInt16: return ByteCursor::decode<std::uint16_t>(p, be);
    case PlyType::Int32: return ByteCursor::decode<std::int32_t>(p, be);
    case PlyType::UInt32: return ByteCursor::decode<std::uint32_t>(p, be);
    case PlyType::Float32: return ByteCursor::decode<float>(p, be);
    case PlyType::Float64: return ByteCursor::decode<double>(p, be);
  }
  return 0;
}

// Collects one vertex row's slot values and appends them to the cloud.
class VertexSink {
 public:
  VertexSink(const Element& e, const std::string& name) : name_(name) {
    for (const auto& p : e.props)
      if (p.slot != NONE) {
        has_[p.slot] = true;
        types_[p.slot] = p.type;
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

  // v: the row's values by slot; where[s]: byte offset (binary) or -1, line for ascii.
  void append(PointCloud& c, const double* v, const long long* where, bool ascii) const {
    auto fail = [&](int s, const std::string& what) {
      if (ascii) throwInputError(name_, std::string("property ") + slotName(s) + " " + what, -1, where[s]);
      throwInputError(name_, std::string("property ") + slotName(s) + " " + what, where[s]);
    };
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
          case PlyType::UInt8: case PlyType::Int8: col[k] = f / 255.f; break;
          case PlyType::UInt16: case PlyType::Int16: col[k] = f / 65535.f; break;
          case PlyType::Int32: case PlyType::UInt32: col[k] = f / 255.f; break;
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
  bool has_[kSlots] = {};
  PlyType types_[kSlots] = {};
};

struct Header {
  Format format = Format::Ascii;
  std::vector<Element> elements;
  std::size_t bodyOffset = 0;
  long long bodyLine = 0;  // 1-based line number of the first body line
};

Header parseHeader(std::string_view bytes, const std::string& name) {
  Header h;
  std::size_t pos = 0;
  long long line = 0;
  bool sawFormat = false, sawEnd = false;
  while (pos < bytes.size() && !sawEnd) {
    const std::size_t nl = bytes.find('\n', pos);
    if (nl == std::string_view::npos)
      throwInputError(name, "header is truncated (no end_header line)", static_cast<long long>(bytes.size()));
    const std::string_view text = bytes.substr(pos, nl - pos);
    pos = nl + 1;
    ++line;
    const auto w = splitWords(text);
    auto fail = [&](const std::string& why) -> void { throwInputError(name, why, -1, line); };
    if (line == 1) {
      if (w.size() != 1 || w[0] != "ply") fail("not a PLY file (first line is not \"ply\")");
      continue;
    }
    if (w.empty()) continue;
    const std::string kw(w[0]);
    if (kw == "comment" || kw == "obj_info") continue;
    if (kw == "format") {
      if (w.size() != 3) fail("malformed format line");
      if (w[1] == "ascii") h.format = Format::Ascii;
      else if (w[1] == "binary_little_endian") h.format = Format::BinLE;
      else if (w[1] == "binary_big_endian") h.format = Format::BinBE;
      else fail("unknown PLY format \"" + std::string(w[1]) + "\"");
      if (w[2] != "1.0") fail("unsupported PLY version " + std::string(w[2]));
      sawFormat = true;
    } else if (kw == "element") {
      if (w.size() != 3) fail("malformed element line");
      Element e;
      e.name = std::string(w[1]);
      e.line = line;
      if (!w[2].empty() && w[2][0] == '-') fail("negative element count");
      const auto r = std::from_chars(w[2].data(), w[2].data() + w[2].size(), e.count);
      if (r.ec != std::errc() || r.ptr != w[2].data() + w[2].size()) fail("bad element count \"" + std::string(w[2]) + "\"");
      for (const auto& o : h.elements)
        if (o.name == e.name) fail("element \"" + e.name + "\" declared twice");
      h.elements.push_back(std::move(e));
    } else if (kw == "property") {
      if (h.elements.empty()) fail("property before any element");
      Property p;
      if (w.size() == 5 && w[1] == "list") {
        p.isList = true;
        if (!parseType(std::string(w[2]), p.countType) || !parseType(std::string(w[3]), p.type))
          fail("unknown property type");
        if (isFloatType(p.countType)) fail("list count type must be an integer type");
        p.name = std::string(w[4]);
      } else if (w.size() == 3) {
        if (!parseType(std::string(w[1]), p.type)) fail("unknown property type \"" + std::string(w[1]) + "\"");
        p.name = std::string(w[2]);
      } else {
        fail("malformed property line");
      }
      Element& e = h.elements.back();
      for (const auto& o : e.props)
        if (o.name == p.name) fail("property \"" + p.name + "\" declared twice");
      if (e.isVertex()) {
        p.slot = slotOf(p.name);
        if (p.slot != NONE && p.isList) fail("vertex property " + p.name + " must be a scalar, not a list");
      }
      e.props.push_back(std::move(p));
    } else if (kw == "end_header") {
      sawEnd = true;
    } else {
      fail("unknown header keyword \"" + kw + "\"");
    }
  }
  if (!sawEnd) throwInputError(name, "header is truncated (no end_header line)", static_cast<long long>(bytes.size()));
  if (!sawFormat) throwInputError(name, "header has no format line");
  h.bodyOffset = pos;
  h.bodyLine = line + 1;
  return h;
}

void parseBinary(const Header& h, std::string_view bytes, const std::string& name, PointCloud& cloud) {
  ByteCursor c(bytes, name);
  c.skip(h.bodyOffset, "header");
  const bool be = h.format == Format::BinBE;
  for (const Element& e : h.elements) {
    const std::uint64_t rowSize = e.minBinaryRowSize();
    if (rowSize == 0) continue;  // rows without properties take no bytes
    c.checkCount(e.count, rowSize, ("element " + e.name + " count").c_str(), c.offset());
    std::optional<VertexSink> sink;
    if (e.isVertex()) {
      sink.emplace(e, name);
      sink->reserve(cloud, static_cast<std::size_t>(e.count));
    }
    double v[kSlots] = {};
    long long where[kSlots] = {};
    for (std::uint64_t row = 0; row < e.count; ++row) {
      for (const Property& p : e.props) {
        if (p.isList) {
          const std::size_t at = c.offset();
          const std::size_t cs = typeSize(p.countType);
          c.need(cs, "list count");
          const double n = decodeValue(c.data(), p.countType, be);
          if (n < 0) c.fail("negative list length in property " + p.name, at);
          c.skip(cs, "list count");
          c.checkCount(static_cast<std::uint64_t>(n), typeSize(p.type), "list length", at);
          c.skip(static_cast<std::size_t>(n) * typeSize(p.type), "list items");
          continue;
        }
        const std::size_t ts = typeSize(p.type);
        c.need(ts, ("property " + p.name).c_str());
        if (p.slot != NONE) {
          v[p.slot] = decodeValue(c.data(), p.type, be);
          where[p.slot] = static_cast<long long>(c.offset());
        }
        c.skip(ts, "property");
      }
      if (sink) sink->append(cloud, v, where, false);
    }
  }
}

void parseAscii(const Header& h, std::string_view bytes, const std::string& name, PointCloud& cloud) {
  std::size_t pos = h.bodyOffset;
  long long line = h.bodyLine - 1;
  const std::size_t bodySize = bytes.size() - h.bodyOffset;
  // Next non-empty line's words; false at the end of the file.
  auto nextLine = [&](std::vector<std::string_view>& w) {
    while (pos < bytes.size()) {
      std::size_t nl = bytes.find('\n', pos);
      if (nl == std::string_view::npos) nl = bytes.size();
      const std::string_view text = bytes.substr(pos, nl - pos);
      pos = nl + 1;
      ++line;
      w = splitWords(text);
      if (!w.empty()) return true;
    }
    return false;
  };
  std::vector<std::string_view> w;
  for (const Element& e : h.elements) {
    if (e.props.empty()) continue;
    // Every row is a line of at least one character per property plus separators.
    if (e.count > (bodySize + 1) / (2 * e.props.size()))
      throwInputError(name, "element " + e.name + " count " + std::to_string(e.count) +
                                " cannot fit into the file's remaining " + std::to_string(bodySize) + " bytes",
                      -1, e.line);
    std::optional<VertexSink> sink;
    if (e.isVertex()) {
      sink.emplace(e, name);
      sink->reserve(cloud, static_cast<std::size_t>(e.count));
    }
    double v[kSlots] = {};
    long long where[kSlots] = {};
    for (std::uint64_t row = 0; row < e.count; ++row) {
      if (!nextLine(w))
        throwInputError(name, "file is truncated: element " + e.name + " declares " + std::to_string(e.count) +
                                  " rows but only " + std::to_string(row) + " are present", -1, line);
      std::size_t k = 0;
      auto take = [&](const std::string& prop) {
        if (k >= w.size()) throwInputError(name, "too few values on the line (missing " + prop + ")", -1, line);
        double d;
        if (!parseDouble(w[k], d)) {
          std::string msg = "\"";
          msg.append(w[k]).append("\" is not a number (property ").append(prop).append(")");
          throwInputError(name, msg, -1, line);
        }
        ++k;
        return d;
      };
      for (const Property& p : e.props) {
        if (p.isList) {
          const double n = take(p.name);
          if (n < 0 || n != std::floor(n) || n > double(w.size()))
            throwInputError(name, "bad list length in property " + p.name, -1, line);
          for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i) take(p.name);
          continue;
        }
        const double d = take(p.name);
        if (p.slot != NONE) {
          v[p.slot] = d;
          where[p.slot] = line;
        }
      }
      if (k != w.size())
        throwInputError(name, "line has " + std::to_string(w.size()) + " values, element " + e.name +
                                  " declares " + std::to_string(k), -1, line);
      if (sink) sink->append(cloud, v, where, true);
    }
  }
}

void appendFloatText(std::string& out, float f) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof(buf), f);
  out.append(buf, r.ptr);
}

}  // namespace

PointCloud parsePointCloudPly(std::string_view bytes, const std::string& name) {
  const Header h = parseHeader(bytes, name);
  if (std::none_of(h.elements.begin(), h.elements.end(), [](const Element& e) { return e.isVertex(); }))
    throwInputError(name, "no vertex element in the header");
  PointCloud cloud;
  if (h.format == Format::Ascii) parseAscii(h, bytes, name, cloud);
  else parseBinary(h, bytes, name, cloud);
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
  writeFileAtomically(path, serializePointCloudPly(cloud, encoding, colors));
}

}  // namespace hairdig
