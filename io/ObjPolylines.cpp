#include "io/ObjPolylines.h"

#include "io/AtomicFile.h"
#include "io/WriteCheck.h"
#include "model/Error.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <vector>

namespace hairdig {

namespace {

std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> w;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t b = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > b) w.push_back(line.substr(b, i - b));
  }
  return w;
}

void appendFloat(std::string& out, float f) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof(buf), f);
  out.append(buf, r.ptr);
}

}  // namespace

StrandFile parseObjPolylines(std::string_view text, const std::string& name) {
  StrandFile out;
  out.units = LengthUnit::Millimetre;
  std::vector<Vec3f> verts;
  struct Ref {
    long long index;  // resolved 0-based, or >= verts.size() when it refers forward
    long long line;
  };
  std::vector<std::vector<Ref>> strands;
  bool sawFaces = false;
  std::size_t pos = 0;
  long long line = 0;
  while (pos < text.size()) {
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string_view::npos) nl = text.size();
    const std::string_view ln = text.substr(pos, nl - pos);
    pos = nl + 1;
    ++line;
    if (!ln.empty() && ln.front() == '#') {
      LengthUnit u;
      if (!out.unitsKnown && findUnitsMarker(ln, u)) {
        out.units = u;
        out.unitsKnown = true;
      }
      continue;
    }
    const auto w = words(ln);
    if (w.empty()) continue;
    if (w[0] == "v") {
      if (w.size() < 4) throwInputError(name, "vertex needs three coordinates", -1, line);
      Vec3f p;
      for (int k = 0; k < 3; ++k) {
        std::string_view s = w[k + 1];
        if (!s.empty() && s.front() == '+') s.remove_prefix(1);
        float f;
        const auto r = std::from_chars(s.data(), s.data() + s.size(), f);
        if (r.ec != std::errc() || r.ptr != s.data() + s.size())
          throwInputError(name, "\"" + std::string(w[k + 1]) + "\" is not a number", -1, line);
        if (!std::isfinite(f)) throwInputError(name, "vertex coordinate is not a finite number", -1, line);
        p[k] = f;
      }
      if (verts.size() >= std::numeric_limits<std::uint32_t>::max()) throwInputError(name, "too many vertices", -1, line);
      verts.push_back(p);
    } else if (w[0] == "l") {
      if (w.size() < 2) throwInputError(name, "polyline element without vertex indices", -1, line);
      std::vector<Ref> refs;
      for (std::size_t k = 1; k < w.size(); ++k) {
        const std::string_view s = w[k].substr(0, w[k].find('/'));
        long long idx = 0;
        const auto r = std::from_chars(s.data(), s.data() + s.size(), idx);
        if (r.ec != std::errc() || r.ptr != s.data() + s.size() || idx == 0)
          throwInputError(name, "bad vertex index \"" + std::string(w[k]) + "\"", -1, line);
        if (idx < 0) {
          if (-idx > static_cast<long long>(verts.size()))
            throwInputError(name, "relative vertex index " + std::to_string(idx) + " points before the first vertex", -1, line);
          idx = static_cast<long long>(verts.size()) + idx;
        } else {
          idx -= 1;
        }
        refs.push_back({idx, line});
      }
      if (!strands.empty() && !strands.back().empty() && strands.back().back().index == refs.front().index &&
          refs.size() > 1)
        strands.back().insert(strands.back().end(), refs.begin() + 1, refs.end());
      else
        strands.push_back(std::move(refs));
    } else if (w[0] == "f") {
      sawFaces = true;
    }
  }
  if (strands.empty() && sawFaces)
    throwInputError(name, "contains faces but no polyline (l) elements; it is a mesh, not strands");
  std::size_t total = 0;
  for (const auto& s : strands) total += s.size();
  if (total > std::numeric_limits<std::uint32_t>::max()) throwInputError(name, "too many strand points");
  std::vector<Vec3f> pts;
  pts.reserve(total);
  std::vector<std::uint32_t> offsets{0};
  offsets.reserve(strands.size() + 1);
  for (const auto& s : strands) {
    for (const Ref& r : s) {
      if (r.index < 0 || r.index >= static_cast<long long>(verts.size()))
        throwInputError(name, "vertex index " + std::to_string(r.index + 1) + " is out of range (" +
                                  std::to_string(verts.size()) + " vertices)", -1, r.line);
      pts.push_back(verts[static_cast<std::size_t>(r.index)]);
    }
    offsets.push_back(static_cast<std::uint32_t>(pts.size()));
  }
  out.hairstyle.assign(std::move(pts), std::move(offsets));
  return out;
}

StrandFile readObjPolylines(const std::string& path) { return parseObjPolylines(readWholeFile(path), path); }

std::string serializeObjPolylines(const Hairstyle& hs, LengthUnit units) {
  hs.checkInvariants();
  std::string out = "# hairdig strands: one polyline (l) per strand, root first\n# " + unitsMarker(units) + "\n";
  out.reserve(out.size() + hs.pointCount() * 40);
  for (const auto& p : hs.points()) {
    out += "v ";
    appendFloat(out, p.x());
    out += ' ';
    appendFloat(out, p.y());
    out += ' ';
    appendFloat(out, p.z());
    out += '\n';
  }
  for (std::size_t i = 0; i < hs.strandCount(); ++i) {
    if (hs.strandSize(i) == 0) continue;
    out += 'l';
    for (std::size_t k = hs.strandBegin(i); k < hs.strandEnd(i); ++k) {
      out += ' ';
      out += std::to_string(k + 1);
    }
    out += '\n';
  }
  return out;
}

void writeObjPolylines(const std::string& path, const Hairstyle& hs, LengthUnit units) {
  checkWritableHairstyle(path, hs, millimetresPer(units));
  writeFileAtomically(path, serializeObjPolylines(hs, units));
}

}  // namespace hairdig
