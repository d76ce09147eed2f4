#include "io/PlyParser.h"

#include "io/ByteCursor.h"
#include "model/Error.h"

#include <charconv>
#include <cmath>
#include <limits>

namespace hairdig::ply {

namespace {

bool parseType(std::string_view s, Type& t) {
  if (s == "char" || s == "int8") t = Type::Int8;
  else if (s == "uchar" || s == "uint8") t = Type::UInt8;
  else if (s == "short" || s == "int16") t = Type::Int16;
  else if (s == "ushort" || s == "uint16") t = Type::UInt16;
  else if (s == "int" || s == "int32") t = Type::Int32;
  else if (s == "uint" || s == "uint32") t = Type::UInt32;
  else if (s == "float" || s == "float32") t = Type::Float32;
  else if (s == "double" || s == "float64") t = Type::Float64;
  else return false;
  return true;
}

std::size_t typeSize(Type t) {
  switch (t) {
    case Type::Int8: case Type::UInt8: return 1;
    case Type::Int16: case Type::UInt16: return 2;
    case Type::Int32: case Type::UInt32: case Type::Float32: return 4;
    case Type::Float64: return 8;
  }
  return 1;
}

std::uint64_t minBinaryRowSize(const Element& e) {
  std::uint64_t s = 0;
  for (const auto& p : e.props) s += p.isList ? typeSize(p.countType) : typeSize(p.type);
  return s;
}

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

double decodeValue(const char* p, Type t, bool be) {
  switch (t) {
    case Type::Int8: return ByteCursor::decode<std::int8_t>(p, be);
    case Type::UInt8: return ByteCursor::decode<std::uint8_t>(p, be);
    case Type::Int16: return ByteCursor::decode<std::int16_t>(p, be);
    case Type::UInt16: return ByteCursor::decode<std::uint16_t>(p, be);
    case Type::Int32: return ByteCursor::decode<std::int32_t>(p, be);
    case Type::UInt32: return ByteCursor::decode<std::uint32_t>(p, be);
    case Type::Float32: return ByteCursor::decode<float>(p, be);
    case Type::Float64: return ByteCursor::decode<double>(p, be);
  }
  return 0;
}

// One "property ..." header line into the last element.
void parsePropertyLine(const std::vector<std::string_view>& w, Header& h, long long line, const std::string& name) {
  auto fail = [&](const std::string& why) { throwInputError(name, why, -1, line); };
  if (h.elements.empty()) fail("property before any element");
  Property p;
  p.line = line;
  if (w.size() == 5 && w[1] == "list") {
    p.isList = true;
    if (!parseType(w[2], p.countType) || !parseType(w[3], p.type)) fail("unknown property type");
    if (isFloatType(p.countType)) fail("list count type must be an integer type");
    p.name = std::string(w[4]);
  } else if (w.size() == 3) {
    if (!parseType(w[1], p.type)) fail("unknown property type \"" + std::string(w[1]) + "\"");
    p.name = std::string(w[2]);
  } else {
    fail("malformed property line");
  }
  Element& e = h.elements.back();
  if (e.find(p.name) >= 0) fail("property \"" + p.name + "\" declared twice");
  e.props.push_back(std::move(p));
}

void readBinary(const Header& h, std::string_view bytes, const std::string& name, const RowVisitor& visit) {
  ByteCursor c(bytes, name);
  c.skip(h.bodyOffset, "header");
  const bool be = h.format == Format::BinBE;
  std::vector<double> v;
  std::vector<Where> where;
  for (std::size_t ei = 0; ei < h.elements.size(); ++ei) {
    const Element& e = h.elements[ei];
    const std::uint64_t rowSize = minBinaryRowSize(e);
    if (rowSize == 0) continue;  // rows without properties take no bytes
    c.checkCount(e.count, rowSize, ("element " + e.name + " count").c_str(), c.offset());
    if (visit.begin) visit.begin(ei);
    v.assign(e.props.size(), std::numeric_limits<double>::quiet_NaN());
    where.assign(e.props.size(), Where{});
    for (std::uint64_t row = 0; row < e.count; ++row) {
      for (std::size_t k = 0; k < e.props.size(); ++k) {
        const Property& p = e.props[k];
        where[k].offset = static_cast<long long>(c.offset());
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
        v[k] = decodeValue(c.data(), p.type, be);
        c.skip(ts, "property");
      }
      if (visit.row) visit.row(ei, row, v.data(), where.data());
    }
  }
}

void readAscii(const Header& h, std::string_view bytes, const std::string& name, const RowVisitor& visit) {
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
  std::vector<double> v;
  std::vector<Where> where;
  for (std::size_t ei = 0; ei < h.elements.size(); ++ei) {
    const Element& e = h.elements[ei];
    if (e.props.empty()) continue;
    // Every row is a line of at least one character per property plus separators.
    if (e.count > (bodySize + 1) / (2 * e.props.size()))
      throwInputError(name, "element " + e.name + " count " + std::to_string(e.count) +
                                " cannot fit into the file's remaining " + std::to_string(bodySize) + " bytes",
                      -1, e.line);
    if (visit.begin) visit.begin(ei);
    v.assign(e.props.size(), std::numeric_limits<double>::quiet_NaN());
    where.assign(e.props.size(), Where{});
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
      for (std::size_t pi = 0; pi < e.props.size(); ++pi) {
        const Property& p = e.props[pi];
        where[pi].line = line;
        if (p.isList) {
          const double n = take(p.name);
          if (n < 0 || n != std::floor(n) || n > double(w.size()))
            throwInputError(name, "bad list length in property " + p.name, -1, line);
          for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i) take(p.name);
          continue;
        }
        v[pi] = take(p.name);
      }
      if (k != w.size())
        throwInputError(name, "line has " + std::to_string(w.size()) + " values, element " + e.name +
                                  " declares " + std::to_string(k), -1, line);
      if (visit.row) visit.row(ei, row, v.data(), where.data());
    }
  }
}

}  // namespace

bool isFloatType(Type t) { return t == Type::Float32 || t == Type::Float64; }

int Element::find(std::string_view n) const {
  for (std::size_t i = 0; i < props.size(); ++i)
    if (props[i].name == n) return int(i);
  return -1;
}

int Header::find(std::string_view n) const {
  for (std::size_t i = 0; i < elements.size(); ++i)
    if (elements[i].name == n) return int(i);
  return -1;
}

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
    const std::string_view kw = w[0];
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
      if (h.find(e.name) >= 0) fail("element \"" + e.name + "\" declared twice");
      h.elements.push_back(std::move(e));
    } else if (kw == "property") {
      parsePropertyLine(w, h, line, name);
    } else if (kw == "end_header") {
      sawEnd = true;
    } else {
      fail("unknown header keyword \"" + std::string(kw) + "\"");
    }
  }
  if (!sawEnd) throwInputError(name, "header is truncated (no end_header line)", static_cast<long long>(bytes.size()));
  if (!sawFormat) throwInputError(name, "header has no format line");
  h.bodyOffset = pos;
  h.bodyLine = line + 1;
  return h;
}

void forEachRow(const Header& h, std::string_view bytes, const std::string& name, const RowVisitor& visitor) {
  if (h.format == Format::Ascii) readAscii(h, bytes, name, visitor);
  else readBinary(h, bytes, name, visitor);
}

void failAt(const std::string& name, const std::string& reason, const Where& w) {
  if (w.line >= 0) throwInputError(name, reason, -1, w.line);
  throwInputError(name, reason, w.offset);
}

}  // namespace hairdig::ply
