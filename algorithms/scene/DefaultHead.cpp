#include "algorithms/scene/DefaultHead.h"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Decimater/McDecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace hairdig {

namespace {

using V3 = Eigen::Vector3f;

float clamp01(float x) { return x < 0.f ? 0.f : (x > 1.f ? 1.f : x); }
float smoothstep(float a, float b, float x) {
  const float t = clamp01((x - a) / (b - a));
  return t * t * (3.f - 2.f * t);
}

// Polynomial smooth minimum / maximum with blend radius k (mm).
float smin(float a, float b, float k) {
  const float h = std::max(k - std::abs(a - b), 0.f) / k;
  return std::min(a, b) - h * h * k * 0.25f;
}
float smax(float a, float b, float k) { return -smin(-a, -b, k); }

// Ellipsoid distance bound (Quilez): exact on the surface, good near it.
float ellipsoid(const V3& p, const V3& c, const V3& r) {
  const V3 q = p - c;
  const float k0 = q.cwiseQuotient(r).norm();
  const float k1 = q.cwiseQuotient(r.cwiseProduct(r)).norm();
  return k1 > 0.f ? k0 * (k0 - 1.f) / k1 : -r.minCoeff();
}
// Capsule whose radius goes linearly from ra (at a) to rb (at b).
float cone(const V3& p, const V3& a, const V3& b, float ra, float rb) {
  const V3 pa = p - a, ba = b - a;
  const float h = clamp01(pa.dot(ba) / ba.squaredNorm());
  return (pa - ba * h).norm() - (ra + (rb - ra) * h);
}
float capsule(const V3& p, const V3& a, const V3& b, float r) { return cone(p, a, b, r, r); }

// Mirror helper: evaluates a left/right symmetric primitive pair through |x|.
V3 mirrorX(const V3& p) { return V3(std::abs(p.x()), p.y(), p.z()); }

float earSdf(const V3& m) {
  const float ear = ellipsoid(m, V3(76.f, -10.f, -9.f), V3(8.f, 30.f, 17.f));
  const float bowl = ellipsoid(m, V3(84.f, -6.f, -7.f), V3(4.f, 18.f, 10.f));
  return smax(ear, -bowl, 5.f);
}

float headOnly(const V3& p) {
  const V3 m = mirrorX(p);
  // Cranium with a fuller back/top (parietal and occipital).
  float d = ellipsoid(p, V3(0.f, 12.f, -8.f), V3(74.f, 98.f, 96.f));
  d = smin(d, ellipsoid(p, V3(0.f, 22.f, -30.f), V3(73.f, 84.f, 78.f)), 10.f);
  // Face: upper face, cheekbones, cheeks, muzzle, jaw, chin.
  float face = ellipsoid(p, V3(0.f, -22.f, 40.f), V3(61.f, 38.f, 50.f));
  face = smin(face, ellipsoid(m, V3(48.f, -20.f, 54.f), V3(17.f, 12.f, 18.f)), 12.f);
  face = smin(face, ellipsoid(m, V3(33.f, -48.f, 55.f), V3(20.f, 22.f, 24.f)), 18.f);
  face = smin(face, ellipsoid(p, V3(0.f, -66.f, 62.f), V3(28.f, 22.f, 25.f)), 14.f);
  face = smin(face, ellipsoid(p, V3(0.f, -80.f, 22.f), V3(53.f, 34.f, 56.f)), 18.f);
  face = smin(face, ellipsoid(p, V3(0.f, -104.f, 66.f), V3(20.f, 16.f, 17.f)), 16.f);
  d = smin(d, face, 18.f);
  // Brow ridge.
  d = smin(d, ellipsoid(p, V3(0.f, 14.f, 74.f), V3(52.f, 10.f, 16.f)), 10.f);
  // Eye sockets, then the eyeballs inside them.
  d = smax(d, -ellipsoid(m, V3(32.f, -4.f, 90.f), V3(17.f, 11.f, 14.f)), 8.f);
  d = smin(d, (m - V3(32.f, -4.f, 74.f)).norm() - 12.f, 6.f);
  // Nose: bridge to tip, nostril wings.
  float nose = cone(p, V3(0.f, 4.f, 86.f), V3(0.f, -38.f, 106.f), 5.f, 9.f);
  nose = smin(nose, ellipsoid(m, V3(11.f, -42.f, 97.f), V3(8.f, 6.f, 7.f)), 4.f);
  d = smin(d, nose, 6.f);
  // Lips.
  float lips = ellipsoid(p, V3(0.f, -65.f, 85.f), V3(20.f, 5.f, 6.f));
  lips = smin(lips, ellipsoid(p, V3(0.f, -77.f, 83.f), V3(18.f, 5.5f, 6.f)), 2.f);
  d = smin(d, lips, 4.f);
  // Ears.
  d = smin(d, earSdf(m), 4.f);
  return d;
}

float bodyOnly(const V3& p) {
  const V3 m = mirrorX(p);
  const float neck = cone(p, V3(0.f, -60.f, -20.f), V3(0.f, -250.f, -12.f), 50.f, 58.f);
  // Trapezius slope from the base of the neck to the shoulder tips.
  float torso = capsule(m, V3(30.f, -205.f, -24.f), V3(158.f, -266.f, -18.f), 36.f);
  torso = smin(torso, capsule(p, V3(-150.f, -284.f, -16.f), V3(150.f, -284.f, -16.f), 42.f), 25.f);
  torso = smin(torso, ellipsoid(p, V3(0.f, -352.f, -6.f), V3(172.f, 100.f, 104.f)), 30.f);
  // Chest and back continue below the shoulders so long hair lies on the body, not below it.
  // The chest is wide enough that the upper arms overlap it along their whole length: a gap
  // between arm and chest would close into a loop (a handle) and break the genus-0 surface.
  torso = smin(torso, ellipsoid(p, V3(0.f, -450.f, -6.f), V3(184.f, 150.f, 100.f)), 30.f);
  torso = smin(torso, capsule(m, V3(176.f, -292.f, -16.f), V3(186.f, -480.f, -16.f), 44.f), 15.f);
  return smin(neck, torso, 40.f);
}

constexpr float kCutY = -470.f;
constexpr float kGridAnchorY = -346.f;

// Piecewise-smooth hairline height over the azimuth |atan2(x, z)| in degrees.
float hairlineHeight(float azimuthDeg) {
  static const std::array<std::array<float, 2>, 16> knots = {{{0.f, 81.f},
                                                              {20.f, 80.f},
                                                              {35.f, 76.f},
                                                              {50.f, 66.f},
                                                              {60.f, 52.f},
                                                              {68.f, 30.f},
                                                              {74.f, -4.f},
                                                              {79.f, -10.f},
                                                              {83.f, 16.f},
                                                              {90.f, 27.f},
                                                              {105.f, 28.f},
                                                              {113.f, 18.f},
                                                              {125.f, -20.f},
                                                              {140.f, -56.f},
                                                              {160.f, -80.f},
                                                              {180.f, -88.f}}};
  const float a = std::clamp(azimuthDeg, 0.f, 180.f);
  for (std::size_t i = 1; i < knots.size(); ++i) {
    if (a <= knots[i][0]) {
      const float t = smoothstep(knots[i - 1][0], knots[i][0], a);
      return knots[i - 1][1] + (knots[i][1] - knots[i - 1][1]) * t;
    }
  }
  return knots.back()[1];
}

using OMesh = OpenMesh::TriMesh_ArrayKernelT<>;

struct SampledGrid {
  V3 lo;
  float h = 1.f;
  int nx = 0, ny = 0, nz = 0;
  std::vector<float> val;
  std::size_t idx(int i, int j, int k) const { return (std::size_t(k) * ny + j) * nx + i; }
  V3 pos(int i, int j, int k) const { return lo + h * V3(float(i), float(j), float(k)); }
};

// Samples defaultHeadSdf on a regular grid; only F^3 blocks near the surface (by a coarse pass)
// are evaluated exactly, the others get +-1e3 with the sign of their block centre.
SampledGrid sampleSdf(float h) {
  SampledGrid g;
  // The grid's y origin is anchored at the head (kGridAnchorY), extended down by whole cells to
  // below the torso cut, so the head is always sampled at the same positions whatever the
  // torso length (surface nets are manifold there; a shifted lattice made the nose wings
  // ambiguous).
  const float below = std::ceil((kGridAnchorY - (kCutY - 6.f)) / h);
  g.lo = V3(-236.f, kGridAnchorY - 0.37f * h - below * h, -132.f);
  const V3 hi(236.f, 122.f, 136.f);
  g.h = h;
  const int F = 4;
  g.nx = int(std::ceil((hi.x() - g.lo.x()) / h)) + 1;
  g.ny = int(std::ceil((hi.y() - g.lo.y()) / h)) + 1;
  g.nz = int(std::ceil((hi.z() - g.lo.z()) / h)) + 1;
  const int nx = g.nx, ny = g.ny, nz = g.nz;
  const int cx = (nx - 1 + F - 1) / F, cy = (ny - 1 + F - 1) / F, cz = (nz - 1 + F - 1) / F;
  std::vector<float> coarse(std::size_t(cx) * cy * cz);
  const float band = 0.5f * F * h * std::sqrt(3.f) * 1.5f + 2.f * h;
  tbb::parallel_for(0, cz, [&](int k) {
    for (int j = 0; j < cy; ++j)
      for (int i = 0; i < cx; ++i) {
        const V3 c = g.lo + h * F * V3(i + 0.5f, j + 0.5f, k + 0.5f);
        coarse[(std::size_t(k) * cy + j) * cx + i] = defaultHeadSdf(c);
      }
  });
  std::vector<std::uint8_t> need(std::size_t(nx) * ny * nz, 0);
  for (int k = 0; k < cz; ++k)
    for (int j = 0; j < cy; ++j)
      for (int i = 0; i < cx; ++i) {
        if (std::abs(coarse[(std::size_t(k) * cy + j) * cx + i]) > band) continue;
        for (int kk = k * F; kk <= std::min(nz - 1, (k + 1) * F); ++kk)
          for (int jj = j * F; jj <= std::min(ny - 1, (j + 1) * F); ++jj)
            for (int ii = i * F; ii <= std::min(nx - 1, (i + 1) * F); ++ii) need[g.idx(ii, jj, kk)] = 1;
      }
  g.val.resize(need.size());
  tbb::parallel_for(0, nz, [&](int k) {
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::size_t id = g.idx(i, j, k);
        float v;
        if (need[id]) {
          v = defaultHeadSdf(g.pos(i, j, k));
        } else {
          const int ci = std::min(i / F, cx - 1), cj = std::min(j / F, cy - 1), ck = std::min(k / F, cz - 1);
          v = coarse[(std::size_t(ck) * cy + cj) * cx + ci] < 0.f ? -1e3f : 1e3f;
        }
        if (v == 0.f) v = 1e-6f;
        g.val[id] = v;
      }
  });
  return g;
}

// Naive surface nets (dual contouring with mass-point vertices projected onto the SDF): one quad
// per sign-changing grid edge. Manifold except in ambiguous cells, which the caller checks.
TriangleMesh surfaceNets(const SampledGrid& g) {
  const int nx = g.nx, ny = g.ny, nz = g.nz;
  std::vector<int> cellVertex(std::size_t(nx) * ny * nz, -1);
  TriangleMesh out;
  for (int k = 0; k + 1 < nz; ++k)
    for (int j = 0; j + 1 < ny; ++j)
      for (int i = 0; i + 1 < nx; ++i) {
        float cv[8];
        int neg = 0;
        for (int c = 0; c < 8; ++c) {
          cv[c] = g.val[g.idx(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1))];
          neg += cv[c] < 0.f;
        }
        if (neg == 0 || neg == 8) continue;
        V3 sum = V3::Zero();
        int cnt = 0;
        for (int a = 0; a < 8; ++a)
          for (int axis = 0; axis < 3; ++axis) {
            const int b = a | (1 << axis);
            if (b == a || (cv[a] < 0.f) == (cv[b] < 0.f)) continue;
            const float t = cv[a] / (cv[a] - cv[b]);
            const V3 pa(float(a & 1), float((a >> 1) & 1), float((a >> 2) & 1));
            V3 pb = pa;
            pb[axis] = 1.f;
            sum += pa + t * (pb - pa);
            ++cnt;
          }
        cellVertex[g.idx(i, j, k)] = int(out.vertices.size());
        out.vertices.push_back(g.pos(i, j, k) + g.h * sum / float(cnt));
      }
  // Project the vertices onto the zero level (two Newton steps, bounded to half a cell).
  tbb::parallel_for(std::size_t(0), out.vertices.size(), [&](std::size_t v) {
    V3 p = out.vertices[v];
    const V3 start = p;
    for (int it = 0; it < 2; ++it) {
      const float d = defaultHeadSdf(p);
      p -= d * defaultHeadSdfNormal(p);
    }
    const V3 delta = p - start;
    const float lim = 0.5f * g.h;
    out.vertices[v] = delta.norm() > lim ? V3(start + delta.normalized() * lim) : p;
  });
  auto quad = [&](int a, int b, int c, int d, bool flip) {
    if (flip) std::swap(b, d);
    // Split along the shorter diagonal.
    if ((out.vertices[a] - out.vertices[c]).squaredNorm() <= (out.vertices[b] - out.vertices[d]).squaredNorm()) {
      out.faces.emplace_back(a, b, c);
      out.faces.emplace_back(a, c, d);
    } else {
      out.faces.emplace_back(a, b, d);
      out.faces.emplace_back(b, c, d);
    }
  };
  auto cell = [&](int i, int j, int k) { return cellVertex[g.idx(i, j, k)]; };
  for (int k = 1; k + 1 < nz; ++k)
    for (int j = 1; j + 1 < ny; ++j)
      for (int i = 1; i + 1 < nx; ++i) {
        const bool inside = g.val[g.idx(i, j, k)] < 0.f;
        // Edge along +x from (i,j,k): cells around it are (i, j-1..j, k-1..k).
        if (i + 1 < nx && (g.val[g.idx(i + 1, j, k)] < 0.f) != inside)
          quad(cell(i, j - 1, k - 1), cell(i, j, k - 1), cell(i, j, k), cell(i, j - 1, k), !inside);
        if (j + 1 < ny && (g.val[g.idx(i, j + 1, k)] < 0.f) != inside)
          quad(cell(i - 1, j, k - 1), cell(i - 1, j, k), cell(i, j, k), cell(i, j, k - 1), !inside);
        if (k + 1 < nz && (g.val[g.idx(i, j, k + 1)] < 0.f) != inside)
          quad(cell(i - 1, j - 1, k), cell(i, j - 1, k), cell(i, j, k), cell(i - 1, j, k), !inside);
      }
  return out;
}

// True when every undirected edge has exactly two faces, used once in each direction, and the
// Euler characteristic is 2 (a closed, consistently oriented genus-0 surface without pinches).
bool isClosedSphere(const TriangleMesh& m) {
  std::unordered_map<std::uint64_t, int> directed;
  directed.reserve(m.faces.size() * 4);
  for (const auto& f : m.faces)
    for (int e = 0; e < 3; ++e) {
      const std::uint64_t key = (std::uint64_t(std::uint32_t(f[e])) << 32) | std::uint32_t(f[(e + 1) % 3]);
      if (++directed[key] > 1) return false;
    }
  for (const auto& [key, count] : directed) {
    const std::uint64_t rev = (key << 32) | (key >> 32);
    if (directed.find(rev) == directed.end()) return false;
  }
  std::vector<char> used(m.vertices.size(), 0);
  for (const auto& f : m.faces)
    for (int e = 0; e < 3; ++e) used[f[e]] = 1;
  const long v = long(std::count(used.begin(), used.end(), 1));
  return v - long(directed.size() / 2) + long(m.faces.size()) == 2;
}

// Marching tetrahedra over the Kuhn subdivision (6 tetrahedra per cube along the main diagonal);
// neighbouring cubes share face diagonals, so the result is watertight and manifold (the fallback
// when surface nets meet an ambiguous cell).
TriangleMesh marchingTetrahedra(const SampledGrid& g) {
  const int nx = g.nx, ny = g.ny, nz = g.nz;
  const float h = g.h;
  const V3 lo = g.lo;
  auto fidx = [&](int i, int j, int k) { return g.idx(i, j, k); };
  const auto& val = g.val;
  TriangleMesh out;
  std::unordered_map<std::uint64_t, int> edgeVertex;
  edgeVertex.reserve(1 << 20);
  // Corner c of a cube (bits x=1, y=2, z=4); the 6 Kuhn tetrahedra are the monotone paths from 0 to 7.
  static const int tets[6][4] = {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7},
                                 {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}};
  auto vertexOn = [&](int i, int j, int k, int ca, int cb, float va, float vb) -> int {
    // Corners of a Kuhn tetrahedron are ordered by inclusion, so (ca, cb) is a monotone edge.
    if ((ca & cb) != ca) {
      std::swap(ca, cb);
      std::swap(va, vb);
    }
    const int ai = i + (ca & 1), aj = j + ((ca >> 1) & 1), ak = k + ((ca >> 2) & 1);
    const int off = (cb & ~ca);
    const std::uint64_t key = std::uint64_t(fidx(ai, aj, ak)) * 8u + std::uint64_t(off);
    auto it = edgeVertex.find(key);
    if (it != edgeVertex.end()) return it->second;
    const float t = std::clamp(va / (va - vb), 0.02f, 0.98f);
    const V3 pa = lo + h * V3(float(ai), float(aj), float(ak));
    const V3 pb = pa + h * V3(float(off & 1), float((off >> 1) & 1), float((off >> 2) & 1));
    out.vertices.push_back(pa + t * (pb - pa));
    const int id = int(out.vertices.size()) - 1;
    edgeVertex.emplace(key, id);
    return id;
  };
  auto emit = [&](int a, int b, int c, const V3& outward) {
    const V3 n = (out.vertices[b] - out.vertices[a]).cross(out.vertices[c] - out.vertices[a]);
    if (n.dot(outward) < 0.f) std::swap(b, c);
    out.faces.emplace_back(a, b, c);
  };
  for (int k = 0; k + 1 < nz; ++k)
    for (int j = 0; j + 1 < ny; ++j)
      for (int i = 0; i + 1 < nx; ++i) {
        float cv[8];
        int neg = 0;
        for (int c = 0; c < 8; ++c) {
          cv[c] = val[fidx(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1))];
          neg += cv[c] < 0.f;
        }
        if (neg == 0 || neg == 8) continue;
        for (const auto& t : tets) {
          int in[4], outc[4], ni = 0, no = 0;
          for (int q = 0; q < 4; ++q) (cv[t[q]] < 0.f ? in[ni++] : outc[no++]) = t[q];
          if (ni == 0 || no == 0) continue;
          auto cornerPos = [&](int c) { return V3(float(c & 1), float((c >> 1) & 1), float((c >> 2) & 1)); };
          V3 cin = V3::Zero(), cout = V3::Zero();
          for (int q = 0; q < ni; ++q) cin += cornerPos(in[q]) / float(ni);
          for (int q = 0; q < no; ++q) cout += cornerPos(outc[q]) / float(no);
          const V3 outward = cout - cin;
          auto ev = [&](int a, int b) { return vertexOn(i, j, k, a, b, cv[a], cv[b]); };
          if (ni == 1) {
            emit(ev(in[0], outc[0]), ev(in[0], outc[1]), ev(in[0], outc[2]), outward);
          } else if (no == 1) {
            emit(ev(in[0], outc[0]), ev(in[1], outc[0]), ev(in[2], outc[0]), outward);
          } else {
            const int a = ev(in[0], outc[0]), b = ev(in[0], outc[1]), c = ev(in[1], outc[1]),
                      d = ev(in[1], outc[0]);
            emit(a, b, c, outward);
            emit(a, c, d, outward);
          }
        }
      }
  return out;
}

TriangleMesh decimate(const TriangleMesh& in, std::size_t targetFaces) {
  OMesh om;
  std::vector<OMesh::VertexHandle> vh;
  vh.reserve(in.vertices.size());
  for (const auto& v : in.vertices) vh.push_back(om.add_vertex(OMesh::Point(v.x(), v.y(), v.z())));
  for (const auto& f : in.faces) om.add_face(vh[f[0]], vh[f[1]], vh[f[2]]);
  om.request_face_normals();
  om.update_face_normals();
  OpenMesh::Decimater::McDecimaterT<OMesh> dec(om);
  OpenMesh::Decimater::ModQuadricT<OMesh>::Handle quadric;
  dec.add(quadric);
  OpenMesh::Decimater::ModNormalFlippingT<OMesh>::Handle flipping;
  dec.add(flipping);
  dec.module(quadric).unset_max_err();
  dec.module(flipping).set_max_normal_deviation(60.0);
  dec.initialize();
  dec.set_samples(8);
  dec.decimate_to_faces(0, targetFaces);
  om.garbage_collection();
  // Collapses in flat regions (the torso cap) can leave needle triangles with collinear corners;
  // flipping their longest edge removes them without changing the surface.
  for (int pass = 0; pass < 8; ++pass) {
    int fixed = 0;
    for (const auto& f : om.faces()) {
      OMesh::HalfedgeHandle longest;
      float longestLen = -1.f, twiceArea = 0.f;
      std::array<OMesh::Point, 3> p;
      int q = 0;
      for (const auto& v : om.fv_range(f)) p[q++] = om.point(v);
      twiceArea = OpenMesh::cross(p[1] - p[0], p[2] - p[0]).norm();
      for (const auto& he : om.fh_range(f)) {
        const float len = om.calc_edge_length(he);
        if (len > longestLen) {
          longestLen = len;
          longest = he;
        }
      }
      if (twiceArea > 1e-4f * longestLen * longestLen) continue;
      const auto e = om.edge_handle(longest);
      if (om.is_flip_ok(e)) {
        om.flip(e);
        ++fixed;
      }
    }
    if (fixed == 0) break;
  }
  TriangleMesh out;
  out.vertices.reserve(om.n_vertices());
  for (const auto& v : om.vertices()) {
    const auto& p = om.point(v);
    out.vertices.emplace_back(p[0], p[1], p[2]);
  }
  out.faces.reserve(om.n_faces());
  for (const auto& f : om.faces()) {
    Eigen::Vector3i tri;
    int q = 0;
    for (const auto& v : om.fv_range(f)) tri[q++] = v.idx();
    out.faces.push_back(tri);
  }
  return out;
}

}  // namespace

float defaultHeadSdf(const Eigen::Vector3f& p) {
  // Far above the neck the body term cannot influence the blend, far below the head term cannot.
  float d;
  if (p.y() > 30.f) d = headOnly(p);
  else if (p.y() < -190.f) d = bodyOnly(p);
  else d = smin(headOnly(p), bodyOnly(p), 20.f);
  return smax(d, kCutY - p.y(), 3.f);
}

Eigen::Vector3f defaultHeadSdfNormal(const Eigen::Vector3f& p) {
  const float e = 0.25f;
  const V3 g(defaultHeadSdf(p + V3(e, 0, 0)) - defaultHeadSdf(p - V3(e, 0, 0)),
             defaultHeadSdf(p + V3(0, e, 0)) - defaultHeadSdf(p - V3(0, e, 0)),
             defaultHeadSdf(p + V3(0, 0, e)) - defaultHeadSdf(p - V3(0, 0, e)));
  const float n = g.norm();
  return n > 0.f ? V3(g / n) : V3::UnitY();
}

float defaultHeadScalpWeight(const Eigen::Vector3f& p, const DefaultHeadOptions& options) {
  if (p.y() < -130.f) return 0.f;
  const float az = std::atan2(std::abs(p.x()), p.z()) * 180.f / float(M_PI);
  const float yh = hairlineHeight(az) + options.hairlineRaise;
  const float w = std::max(options.hairlineWidth, 1e-3f);
  float s = smoothstep(-0.5f * w, 0.5f * w, p.y() - yh);
  // The ears are skin even where the hairline passes above them.
  const float ear = earSdf(mirrorX(p));
  s *= smoothstep(1.f, 4.f, ear);
  return s;
}

HeadModel buildDefaultHead(const DefaultHeadOptions& options) {
  const float h = std::clamp(options.gridSpacing, 1.f, 10.f);
  const SampledGrid grid = sampleSdf(h);
  TriangleMesh mesh = surfaceNets(grid);
  if (!isClosedSphere(mesh)) mesh = marchingTetrahedra(grid);
  if (options.targetFaces > 0 && mesh.faces.size() > options.targetFaces)
    mesh = decimate(mesh, options.targetFaces);
  mesh.computeVertexNormals();
  HeadModel head;
  head.name = "default head";
  head.scalpWeight.resize(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    head.scalpWeight[i] = defaultHeadScalpWeight(mesh.vertices[i], options);
  head.mesh = std::move(mesh);
  return head;
}

const HeadModel& defaultHead() {
  static const HeadModel head = buildDefaultHead();
  return head;
}

}  // namespace hairdig
