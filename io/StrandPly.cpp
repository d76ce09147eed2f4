#include "io/StrandPly.h"

#include "io/AtomicFile.h"
#include "io/PlyParser.h"
#include "model/Error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

namespace hairdig {

namespace {

std::string indexNames() {
  std::string s;
  for (const char* n : kStrandIndexProperties) s += (s.empty() ? "" : ", ") + std::string(n);
  return s;
}

// The first scalar vertex property named like a strand index, or -1.
int strandIndexProperty(const ply::Element& v) {
  for (const char* n : kStrandIndexProperties) {
    const int k = v.find(n);
    if (k >= 0 && !v.props[std::size_t(k)].isList) return k;
  }
  return -1;
}

// The edge element's (vertex1, vertex2) property indices when it has rows; else {-1, -1}.
std::pair<int, int> edgeProperties(const ply::Header& h, int& element) {
  element = h.find("edge");
  if (element < 0 || h.elements[std::size_t(element)].count == 0) return {-1, -1};
  const ply::Element& e = h.elements[std::size_t(element)];
  return {e.find("vertex1"), e.find("vertex2")};
}

PlyStrandLayout layoutOf(const ply::Header& h, int vertex) {
  if (vertex >= 0 && strandIndexProperty(h.elements[std::size_t(vertex)]) >= 0) return PlyStrandLayout::IndexProperty;
  int edge = -1;
  const auto [a, b] = edgeProperties(h, edge);
  return a >= 0 && b >= 0 ? PlyStrandLayout::Edges : PlyStrandLayout::None;
}

// An integer value in [0, limit) or an InputError naming the property and where it was read.
std::uint32_t indexValue(double v, double limit, const char* what, const std::string& prop, const std::string& name,
                         const ply::Where& w) {
  if (!std::isfinite(v) || v != std::floor(v) || v < 0 || v >= limit)
    ply::failAt(name, std::string(what) + " " + prop + " = " + (std::isfinite(v) ? std::to_string(v) : "not finite") +
                          " is not " + (limit < 4e9 ? "a vertex index below " + std::to_string(std::uint64_t(limit))
                                                    : std::string("a non-negative 32-bit integer")),
                w);
  return std::uint32_t(v);
}

// Chains the edges into open polylines (root = the end with the lower vertex index).
Hairstyle chainEdges(const std::vector<Vec3f>& pts, const std::vector<std::array<std::uint32_t, 2>>& edges,
                     const std::vector<ply::Where>& edgeWhere, const std::string& name) {
  constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::array<std::uint32_t, 2>> adj(pts.size(), {kNone, kNone});
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const auto [a, b] = edges[e];
    if (a == b) ply::failAt(name, "edge " + std::to_string(e) + " joins vertex " + std::to_string(a) + " to itself", edgeWhere[e]);
    for (const auto& [u, v] : {std::pair{a, b}, std::pair{b, a}}) {
      auto& s = adj[u];
      if (s[0] == v || s[1] == v)
        ply::failAt(name, "edge " + std::to_string(e) + " repeats the edge " + std::to_string(a) + "-" + std::to_string(b), edgeWhere[e]);
      if (s[1] != kNone)
        ply::failAt(name, "vertex " + std::to_string(u) + " has more than two edges (edge " + std::to_string(e) +
                              "): the edges do not form polylines", edgeWhere[e]);
      (s[0] == kNone ? s[0] : s[1]) = v;
    }
  }
  std::vector<char> used(pts.size(), 0);
  std::vector<Vec3f> out;
  std::vector<std::uint32_t> offsets{0};
  out.reserve(pts.size());
  for (std::uint32_t v = 0; v < pts.size(); ++v) {
    const bool end = (adj[v][0] == kNone) != (adj[v][1] == kNone);
    if (!end || used[v]) continue;
    std::uint32_t prev = kNone, cur = v;
    while (cur != kNone) {
      used[cur] = 1;
      out.push_back(pts[cur]);
      const std::uint32_t next = adj[cur][0] != prev ? adj[cur][0] : adj[cur][1];
      prev = cur;
      cur = next;
    }
    offsets.push_back(std::uint32_t(out.size()));
  }
  for (std::uint32_t v = 0; v < pts.size(); ++v)
    if (!used[v] && adj[v][0] != kNone)
      throwInputError(name, "the edges through vertex " + std::to_string(v) + " form a closed loop; strands are open polylines");
  Hairstyle hs;
  hs.assign(std::move(out), std::move(offsets));
  return hs;
}

// Points grouped by strand index (stable: file order within a strand), strands by ascending index.
Hairstyle groupByIndex(std::vector<Vec3f> pts, const std::vector<std::uint32_t>& index) {
  std::vector<std::uint32_t> order(pts.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return index[a] < index[b]; });
  std::vector<Vec3f> out(pts.size());
  std::vector<std::uint32_t> offsets{0};
  for (std::size_t i = 0; i < order.size(); ++i) {
    out[i] = pts[order[i]];
    if (i + 1 == order.size() || index[order[i + 1]] != index[order[i]]) offsets.push_back(std::uint32_t(i + 1));
  }
  Hairstyle hs;
  hs.assign(std::move(out), std::move(offsets));
  return hs;
}

}  // namespace

PlyStrandLayout plyStrandLayout(std::string_view bytes, const std::string& name) {
  const ply::Header h = ply::parseHeader(bytes, name);
  return layoutOf(h, h.find("vertex"));
}

StrandFile parseStrandPly(std::string_view bytes, const std::string& name, const StrandPlyOptions& o) {
  const ply::Header h = ply::parseHeader(bytes, name);
  const int vi = h.find("vertex");
  if (vi < 0) throwInputError(name, "no vertex element in the header");
  const ply::Element& ve = h.elements[std::size_t(vi)];
  const int fi = h.find("face");
  if (fi >= 0 && h.elements[std::size_t(fi)].count > 0)
    throwInputError(name, "the PLY has " + std::to_string(h.elements[std::size_t(fi)].count) +
                              " faces: it is a mesh, not strands", -1, h.elements[std::size_t(fi)].line);
  int xyz[3];
  for (int k = 0; k < 3; ++k) {
    const char* n = k == 0 ? "x" : (k == 1 ? "y" : "z");
    xyz[k] = ve.find(n);
    if (xyz[k] < 0) throwInputError(name, std::string("vertex element lacks the required property ") + n, -1, ve.line);
    if (ve.props[std::size_t(xyz[k])].isList)
      throwInputError(name, std::string("vertex property ") + n + " must be a scalar, not a list", -1, ve.line);
  }
  if (ve.count > std::numeric_limits<std::uint32_t>::max())
    throwInputError(name, "vertex count " + std::to_string(ve.count) + " exceeds 2^32 - 1", -1, ve.line);
  const PlyStrandLayout layout = o.pointsPerStrand > 0 ? PlyStrandLayout::None : layoutOf(h, vi);
  if (o.pointsPerStrand == 1) throwInputError(name, "--points-per-strand must be at least 2");
  if (o.pointsPerStrand == 0 && layout == PlyStrandLayout::None)
    throwInputError(name, "a PLY of " + std::to_string(ve.count) + " points with neither a strand index property (" +
                              indexNames() + ") nor an edge element (vertex1 vertex2): pass --points-per-strand N " +
                              "for strands of N points each (GaussianHaircut and HAAR write 100), or open it as a point cloud");
  if (o.pointsPerStrand > 0 && ve.count % o.pointsPerStrand != 0)
    throwInputError(name, std::to_string(ve.count) + " vertices do not divide into strands of " +
                              std::to_string(o.pointsPerStrand) + " points (" + std::to_string(ve.count % o.pointsPerStrand) +
                              " left over); check --points-per-strand", -1, ve.line);
  const int sid = layout == PlyStrandLayout::IndexProperty ? strandIndexProperty(ve) : -1;
  int ei = -1;
  const std::pair<int, int> ep = layout == PlyStrandLayout::Edges ? edgeProperties(h, ei) : std::pair{-1, -1};
  const int e1 = ep.first, e2 = ep.second;

  std::vector<Vec3f> pts;
  std::vector<std::uint32_t> index;
  std::vector<std::array<std::uint32_t, 2>> edges;
  std::vector<ply::Where> edgeWhere;
  ply::RowVisitor visit;
  visit.begin = [&](std::size_t e) {
    if (int(e) == vi) {
      pts.reserve(std::size_t(ve.count));
      if (sid >= 0) index.reserve(std::size_t(ve.count));
    } else if (int(e) == ei) {
      edges.reserve(std::size_t(h.elements[e].count));
      edgeWhere.reserve(std::size_t(h.elements[e].count));
    }
  };
  visit.row = [&](std::size_t e, std::uint64_t, const double* v, const ply::Where* w) {
    if (int(e) == vi) {
      Vec3f p;
      for (int k = 0; k < 3; ++k) {
        const double d = v[xyz[k]];
        if (!std::isfinite(d) || std::abs(d) > double(std::numeric_limits<float>::max()))
          ply::failAt(name, "vertex " + std::to_string(pts.size()) + ": property " + ve.props[std::size_t(xyz[k])].name +
                                " is not a finite number", w[xyz[k]]);
        p[k] = float(d);
      }
      pts.push_back(p);
      if (sid >= 0) index.push_back(indexValue(v[sid], 4294967296.0, "strand index", ve.props[std::size_t(sid)].name, name, w[sid]));
    } else if (int(e) == ei) {
      const double limit = double(ve.count);
      edges.push_back({indexValue(v[e1], limit, "edge", "vertex1", name, w[e1]),
                       indexValue(v[e2], limit, "edge", "vertex2", name, w[e2])});
      edgeWhere.push_back(w[e1]);
    }
  };
  ply::forEachRow(h, bytes, name, visit);

  StrandFile f;
  if (o.pointsPerStrand > 0) {
    std::vector<std::uint32_t> offsets(pts.size() / o.pointsPerStrand + 1);
    for (std::size_t i = 0; i < offsets.size(); ++i) offsets[i] = std::uint32_t(i * o.pointsPerStrand);
    f.hairstyle.assign(std::move(pts), std::move(offsets));
  } else if (sid >= 0) {
    f.hairstyle = groupByIndex(std::move(pts), index);
  } else {
    f.hairstyle = chainEdges(pts, edges, edgeWhere, name);
  }
  f.unitsKnown = findUnitsMarker(bytes.substr(0, h.bodyOffset), f.units);
  return f;
}

StrandFile readStrandPly(const std::string& path, const StrandPlyOptions& options) {
  return parseStrandPly(readWholeFile(path), path, options);
}

}  // namespace hairdig
