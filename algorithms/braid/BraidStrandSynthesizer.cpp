#include "algorithms/braid/BraidStrandSynthesizer.h"

#include "algorithms/braid/BraidTubes.h"
#include "algorithms/common/KdTree.h"
#include "algorithms/common/MeshDistance.h"
#include "algorithms/common/OrientationField.h"
#include "algorithms/common/Random.h"
#include "algorithms/common/ScalpSampler.h"
#include "algorithms/scene/DefaultHead.h"

#include <Eigen/Geometry>
#include <tbb/parallel_for.h>

#include <chrono>
#include <cmath>
#include <numbers>

namespace hairdig {

StrandGrowerOptions BraidStrandOptions::defaultGrow() {
  StrandGrowerOptions g;
  g.stepMm = 1.f;
  g.maxLengthMm = 450.f;
  g.maxTurnDeg = 50.f;
  g.minLengthMm = 4.f;
  g.headClearanceMm = 1.f;
  g.resampleTo = 0;
  return g;
}

namespace {

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The tubes the strands follow (flattened over the braids), with their frames, every centerline
// vertex as (tube, vertex), the box of the centerlines and the largest radius.
struct FollowedTubes {
  std::vector<Centerline> lines;
  std::vector<std::vector<float>> radii;
  std::vector<TubeFrames> frames;
  std::vector<Eigen::Vector3f> cvert;
  std::vector<std::pair<int, int>> cref;
  Eigen::AlignedBox3f box;
  float maxR = 0;
};

// One tube extended before its start by startExtensionMm along its start tangent, and after its
// end while the scan still has hair within extensionSupportMm of the extension.
void extendTube(const Centerline& c, const std::vector<float>& radius, const KdTree3& scanTree,
                const BraidStrandOptions& o, Centerline& e, std::vector<float>& r) {
  const int steps = c.size() >= 2 ? int(std::floor(o.startExtensionMm)) : 0;
  const Vec3f t = c.size() >= 2 ? Vec3f((c[std::min<std::size_t>(c.size() - 1, 3)] - c[0]).normalized()) : Vec3f::Zero();
  for (int k = steps; k >= 1 && t.allFinite(); --k) {
    e.push_back(c[0] - float(k) * t);
    r.push_back(radius[0]);
  }
  e.insert(e.end(), c.begin(), c.end());
  r.insert(r.end(), radius.begin(), radius.end());
  if (c.size() < 2) return;
  const Vec3f te = (c.back() - c[c.size() - std::min<std::size_t>(c.size(), 4)]).normalized();
  for (int k = 1; k <= int(std::floor(o.endExtensionMm)) && te.allFinite(); ++k) {
    const Vec3f q = c.back() + float(k) * te;
    float d = 0;
    scanTree.nearest(q, &d);
    if (d > o.extensionSupportMm) break;
    e.push_back(q);
    r.push_back(radius.back());
  }
}

// The extended tubes of every braid; `followed` receives them grouped by braid.
FollowedTubes followedTubes(const BraidCurveSet& curves, const KdTree3& scanTree, const BraidStrandOptions& o,
                            BraidCurveSet& followed) {
  FollowedTubes t;
  followed.type = curves.type;
  for (const auto& b : curves.braids) {
    BraidCurves fb;
    for (std::size_t i = 0; i < b.centerlines.size(); ++i) {
      Centerline e;
      std::vector<float> r;
      extendTube(b.centerlines[i], b.radius[i], scanTree, o, e, r);
      fb.centerlines.push_back(e);
      fb.radius.push_back(r);
      t.lines.push_back(std::move(e));
      t.radii.push_back(std::move(r));
    }
    followed.braids.push_back(std::move(fb));
  }
  for (const auto& c : t.lines) t.frames.push_back(parallelTransportFrames(c));
  for (std::size_t l = 0; l < t.lines.size(); ++l)
    for (std::size_t k = 0; k < t.lines[l].size(); ++k) {
      t.cvert.push_back(t.lines[l][k]);
      t.cref.emplace_back(int(l), int(k));
      t.box.extend(t.lines[l][k]);
      t.maxR = std::max(t.maxR, t.radii[l][k]);
    }
  return t;
}

// The samples of the coarse field (the unbraided scan points and the tube tangents, over the
// padded box of everything) and of the fine field (the scan points near the braid and the tube
// tangents at weight 3, over the braid box padded by braidPaddingMm + the largest radius).
struct BraidFieldSamples {
  std::vector<Vec3f> cp, cd, fp, fd;
  std::vector<float> cw, fw;
  Eigen::AlignedBox3f fineBox, all;
};

BraidFieldSamples braidFieldSamples(const PointCloud& scan, const std::vector<char>& covered,
                                    const FollowedTubes& tubes, const BraidStrandOptions& o) {
  BraidFieldSamples f;
  f.fineBox = tubes.box;
  if (!tubes.box.isEmpty()) {
    f.fineBox.min().array() -= o.braidPaddingMm + tubes.maxR;
    f.fineBox.max().array() += o.braidPaddingMm + tubes.maxR;
  }
  for (std::size_t i = 0; i < scan.size(); ++i) {
    f.all.extend(scan.positions[i]);
    const Vec3f d = scan.orientations[i].normalized();
    if (!d.allFinite()) continue;
    const bool cov = i < covered.size() && covered[i];
    if (!cov) {
      f.cp.push_back(scan.positions[i]);
      f.cd.push_back(d);
      f.cw.push_back(1.f);
    }
    if (!tubes.box.isEmpty() && f.fineBox.contains(scan.positions[i])) {
      f.fp.push_back(scan.positions[i]);
      f.fd.push_back(d);
      f.fw.push_back(1.f);
    }
  }
  for (std::size_t l = 0; l < tubes.lines.size(); ++l)
    for (std::size_t k = 0; k < tubes.lines[l].size(); ++k) {
      f.cp.push_back(tubes.lines[l][k]);
      f.cd.push_back(tubes.frames[l].tangent[k]);
      f.cw.push_back(1.f);
      f.fp.push_back(tubes.lines[l][k]);
      f.fd.push_back(tubes.frames[l].tangent[k]);
      f.fw.push_back(3.f);
    }
  f.all.extend(tubes.box);
  f.all.min().array() -= 20.f;
  f.all.max().array() += 20.f;
  return f;
}

// Occupancy over the coarse grid: a cell is occupied when a scan point lies within
// occupancyRadiusMm of its centre or a tube vertex within 2 maxR + braidPaddingMm: every point marks
// the cells of its ball (the same test as a nearest-point query per cell, at a fraction of the cost).
ScalarGrid braidOccupancy(const OrientationField& coarse, const PointCloud& scan, const FollowedTubes& tubes,
                          const BraidStrandOptions& o) {
  ScalarGrid occ(coarse.direction.nx(), coarse.direction.ny(), coarse.direction.nz(), coarse.direction.origin(),
                 coarse.direction.voxelSize(), 0.f);
  const auto splat = [&occ](const std::vector<Vec3f>& pts, float radius) {
    const float v = occ.voxelSize(), r2 = radius * radius;
    const Vec3f& org = occ.origin();
    for (const Vec3f& p : pts) {
      const Vec3f lo = (p.array() - radius - org.array()) / v, hi = (p.array() + radius - org.array()) / v;
      const int x0 = std::max(0, int(std::ceil(lo.x()))), x1 = std::min(occ.nx() - 1, int(std::floor(hi.x())));
      const int y0 = std::max(0, int(std::ceil(lo.y()))), y1 = std::min(occ.ny() - 1, int(std::floor(hi.y())));
      const int z0 = std::max(0, int(std::ceil(lo.z()))), z1 = std::min(occ.nz() - 1, int(std::floor(hi.z())));
      for (int z = z0; z <= z1; ++z)
        for (int y = y0; y <= y1; ++y)
          for (int x = x0; x <= x1; ++x)
            if ((occ.cellCenter(x, y, z) - p).squaredNorm() <= r2) occ.at(x, y, z) = 1.f;
    }
  };
  splat(scan.positions, o.occupancyRadiusMm);
  splat(tubes.cvert, 2.f * tubes.maxR + o.braidPaddingMm);
  return occ;
}

// The head's signed distance on the coarse voxel size over `all`: analytic for the default head,
// else from its mesh.
ScalarGrid braidHeadDistance(const HeadModel& head, const Eigen::AlignedBox3f& all, const BraidStrandOptions& o) {
  ScalarGrid headSdf;
  if (o.analyticDefaultHead && &head == &defaultHead()) {
    const Vec3f ext = all.sizes();
    const float v = o.coarseVoxelMm;
    headSdf = ScalarGrid(int(std::ceil(ext.x() / v)) + 1, int(std::ceil(ext.y() / v)) + 1, int(std::ceil(ext.z() / v)) + 1,
                         all.min(), v, 0.f);
    tbb::parallel_for(0, headSdf.nz(), [&](int z) {
      for (int y = 0; y < headSdf.ny(); ++y)
        for (int x = 0; x < headSdf.nx(); ++x)
          headSdf.at(x, y, z) = defaultHeadSdf(head.transform.applyInverse(headSdf.cellCenter(x, y, z))) * head.transform.scale;
    });
    return headSdf;
  }
  NullProgress quiet;
  const MeshDistance headDist(head.worldMesh());
  return signedDistanceGrid(headDist, all, o.coarseVoxelMm, quiet);
}

// Scalp roots with scan hair within rootMaxDistanceMm, lifted 2 mm, started along the coarse field
// (signed toward the start of the nearest braid).
std::vector<GrowSeed> braidRootSeeds(const HeadModel& head, const KdTree3& scanTree, const FollowedTubes& tubes,
                                     const OrientationField& coarse, const BraidStrandOptions& o) {
  const std::vector<ScalpSample> cand = sampleScalp(head, o.strands * 3, o.seed);
  std::vector<GrowSeed> seeds;
  for (const auto& s : cand) {
    if (seeds.size() >= o.strands) break;
    float d = 0;
    scanTree.nearest(s.position, &d);
    if (d > o.rootMaxDistanceMm) continue;
    GrowSeed g;
    g.position = s.position + 2.f * s.normal.normalized();
    Vec3f ref = s.normal;
    if (!tubes.cvert.empty()) {
      float best = std::numeric_limits<float>::infinity();
      for (const auto& c : tubes.lines) {
        const float dd = (c.front() - g.position).norm();
        if (dd < best) {
          best = dd;
          ref = (c.front() - g.position).normalized();
        }
      }
    }
    Vec3f d0 = coarse.sample(g.position, ref);
    if (d0.squaredNorm() == 0.f) d0 = ref;
    if (d0.dot(ref) < 0) d0 = -d0;
    g.direction = d0;
    seeds.push_back(g);
  }
  return seeds;
}

// The coarse-field strands, each continued in the fine field from where it enters the braid region.
std::vector<std::vector<Vec3f>> continuedInBraidRegion(const Hairstyle& grown, const OrientationField& fine,
                                                       const Eigen::AlignedBox3f& fineBox, const ScalarGrid& headSdf,
                                                       const StrandGrowerOptions& go) {
  std::vector<std::vector<Vec3f>> pts(grown.strandCount());
  std::vector<GrowSeed> fineSeeds;
  std::vector<std::size_t> fineOf;
  for (std::size_t s = 0; s < grown.strandCount(); ++s) {
    const auto st = grown.strand(s);
    std::size_t e = st.size();
    if (!fine.empty())
      for (std::size_t k = 0; k < st.size(); ++k)
        if (fineBox.contains(st[k])) {
          e = k;
          break;
        }
    pts[s].assign(st.begin(), st.begin() + std::ptrdiff_t(std::min(e + 1, st.size())));
    if (e < st.size() && e >= 1) {
      GrowSeed g;
      g.position = st[e];
      Vec3f ref = (st[e] - st[e - 1]).normalized();
      Vec3f d = fine.sample(g.position, ref);
      if (d.squaredNorm() == 0.f) d = ref;
      g.direction = d;
      fineSeeds.push_back(g);
      fineOf.push_back(s);
    } else if (e < st.size()) {
      pts[s].assign(st.begin(), st.end());
    }
  }
  if (fineSeeds.empty()) return pts;
  GrowInputs fi;
  fi.field = &fine;
  fi.headSignedDistance = &headSdf;
  StrandGrowerOptions fgo = go;
  fgo.minLengthMm = 0.f;
  std::vector<std::size_t> fk;
  NullProgress quiet;
  const Hairstyle fg = growStrands(fi, fineSeeds, fgo, quiet, &fk);
  for (std::size_t q = 0; q < fg.strandCount(); ++q) {
    auto& dst = pts[fineOf[fk[q]]];
    const auto st = fg.strand(q);
    for (std::size_t k = 1; k < st.size(); ++k) dst.push_back(st[k]);
  }
  return pts;
}

// Tube following (section 4.6): from the first sample within tubeEntryFraction of a tube's radius
// the strand keeps its (clamped) offset in the tube's frame to the tube's end; a strand that ended
// within snapDistanceMm of the first half of a tube without entering is led into it. inTube flags
// the followed samples; tube and entry receive the tube and its entry vertex (-1: none).
void followTube(std::vector<Vec3f>& p, std::vector<char>& inTube, const FollowedTubes& tubes, const KdTree3& tubeTree,
                const BraidStrandOptions& o, float stepMm, int& tube, int& entry) {
  std::vector<int> idx;
  std::vector<float> dist;
  for (std::size_t k = 0; k < p.size(); ++k) {
    tubeTree.knn(p[k], 1, idx, dist);
    if (idx.empty()) break;
    const auto [l, v] = tubes.cref[std::size_t(idx[0])];
    const float r = tubes.radii[l][std::size_t(v)];
    if (dist[0] > o.tubeEntryFraction * r) continue;
    const Centerline& c = tubes.lines[l];
    const TubeFrames& fr = tubes.frames[l];
    const Vec3f off = p[k] - c[v];
    float a = off.dot(fr.normal[v]) / r, b = off.dot(fr.binormal[v]) / r;
    const float rho = std::sqrt(a * a + b * b);
    if (rho > o.tubeRhoMax) {
      a *= o.tubeRhoMax / rho;
      b *= o.tubeRhoMax / rho;
    }
    p.resize(k);
    inTube.resize(k);
    for (std::size_t q = std::size_t(v); q < c.size(); ++q) {
      const float rq = tubes.radii[l][q];
      p.push_back(c[q] + rq * (a * fr.normal[q] + b * fr.binormal[q]));
      inTube.push_back(1);
    }
    tube = l;
    entry = v;
    break;
  }
  if (tube >= 0 || p.empty()) return;
  tubeTree.knn(p.back(), 1, idx, dist);
  if (idx.empty() || dist[0] > o.snapDistanceMm) return;
  const auto [l, v] = tubes.cref[std::size_t(idx[0])];
  const Centerline& c = tubes.lines[l];
  if (std::size_t(v) * 2 >= c.size()) return;
  const TubeFrames& fr = tubes.frames[l];
  const Vec3f from = p.back(), to = c[v];
  const int steps = int(std::ceil((to - from).norm() / stepMm));
  for (int q = 1; q < steps; ++q) {
    p.push_back(from + (to - from) * (float(q) / float(steps)));
    inTube.push_back(0);
  }
  for (std::size_t q = std::size_t(v); q < c.size(); ++q) {
    p.push_back(c[q] + tubes.radii[l][q] * 0.f * fr.normal[q]);
    inTube.push_back(1);
  }
  tube = l;
  entry = v;
}

// Fuzziness: two sinusoids of random phase and wavelength (25-60 mm) across the strand, amplitude
// braidFuzzMm in a tube and fuzzMm outside, faded in over the first 30 mm; repeated points removed.
std::vector<Vec3f> fuzzed(const std::vector<Vec3f>& p, const std::vector<char>& inTube, std::size_t s,
                          const BraidStrandOptions& o) {
  Rng rng = itemRng(o.seed ^ 0xF0221ull, s);
  const float ph1 = uniform(rng, 0.f, 6.2831853f), ph2 = uniform(rng, 0.f, 6.2831853f);
  const float l1 = uniform(rng, 25.f, 60.f), l2 = uniform(rng, 25.f, 60.f);
  const float amp = uniform(rng, 0.5f, 1.f);
  std::vector<Vec3f> q = p;
  float arc = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (k > 0) arc += (p[k] - p[k - 1]).norm();
    const Vec3f t = (p[std::min(k + 1, p.size() - 1)] - p[k > 0 ? k - 1 : 0]).normalized();
    if (!t.allFinite()) continue;
    Vec3f u = t.unitOrthogonal(), w = t.cross(u);
    const float a = amp * (inTube[k] ? o.braidFuzzMm : o.fuzzMm) * std::min(1.f, arc / 30.f);
    q[k] += a * (std::sin(6.2831853f * arc / l1 + ph1) * u + std::sin(6.2831853f * arc / l2 + ph2) * w);
  }
  std::vector<Vec3f> clean;
  for (const auto& x : q)
    if (clean.empty() || (x - clean.back()).squaredNorm() > 1e-8f) clean.push_back(x);
  return clean;
}

// The strands of at least two points go to res.strands; strandTube and strandEntry follow them.
void keepStrands(const std::vector<std::vector<Vec3f>>& out, BraidStrandResult& res) {
  for (std::size_t s = 0; s < out.size(); ++s) {
    if (out[s].size() < 2) continue;
    res.strands.addStrand(out[s]);
    if (res.strandTube[s] >= 0) ++res.enteredBraid;
  }
  std::vector<int> tubes, entries;
  for (std::size_t s = 0; s < out.size(); ++s)
    if (out[s].size() >= 2) {
      tubes.push_back(res.strandTube[s]);
      entries.push_back(res.strandEntry[s]);
    }
  res.strandTube = std::move(tubes);
  res.strandEntry = std::move(entries);
}

}  // namespace

BraidStrandResult synthesizeBraidStrands(const PointCloud& scan, const std::vector<char>& covered,
                                         const BraidCurveSet& curves, const HeadModel& head,
                                         const BraidStrandOptions& o, Progress& progress) {
  BraidStrandResult res;
  const KdTree3 scanTree(scan.positions);
  const FollowedTubes tubes = followedTubes(curves, scanTree, o, res.followed);
  const BraidFieldSamples f = braidFieldSamples(scan, covered, tubes, o);

  auto t0 = std::chrono::steady_clock::now();
  progress.report(0.0, "orientation field");
  OrientationFieldOptions co;
  co.voxelMm = o.coarseVoxelMm;
  co.directed = false;
  NullProgress quiet;
  const OrientationField coarse = buildOrientationField(f.cp, f.cd, f.cw, f.all, co, quiet);
  res.stageSeconds["coarse_field"] = since(t0);
  progress.checkCancelled();
  OrientationField fine;
  if (!tubes.box.isEmpty()) {
    progress.report(0.15, "braid orientation field (1 mm)");
    OrientationFieldOptions fo;
    fo.voxelMm = o.braidVoxelMm;
    fo.directed = false;
    t0 = std::chrono::steady_clock::now();
    fine = buildOrientationField(f.fp, f.fd, f.fw, f.fineBox, fo, quiet);
    res.braidFieldSeconds = since(t0);
    res.stageSeconds["fine_field"] = res.braidFieldSeconds;
    res.braidFieldCells = {fine.direction.nx(), fine.direction.ny(), fine.direction.nz()};
  }
  progress.checkCancelled();

  progress.report(0.35, "occupancy and head distance");
  t0 = std::chrono::steady_clock::now();
  const KdTree3 tubeTree(tubes.cvert);
  const ScalarGrid occ = braidOccupancy(coarse, scan, tubes, o);
  res.stageSeconds["occupancy"] = since(t0);
  t0 = std::chrono::steady_clock::now();
  const ScalarGrid headSdf = braidHeadDistance(head, f.all, o);
  res.stageSeconds["head_distance"] = since(t0);
  progress.checkCancelled();

  progress.report(0.5, "growing strands");
  t0 = std::chrono::steady_clock::now();
  const std::vector<GrowSeed> seeds = braidRootSeeds(head, scanTree, tubes, coarse, o);
  GrowInputs gi;
  gi.field = &coarse;
  gi.occupancy = &occ;
  gi.headSignedDistance = &headSdf;
  StrandGrowerOptions go = o.grow;
  go.resampleTo = 0;
  std::vector<std::size_t> kept;
  const Hairstyle grown = growStrands(gi, seeds, go, quiet, &kept);
  progress.checkCancelled();
  std::vector<std::vector<Vec3f>> pts = continuedInBraidRegion(grown, fine, f.fineBox, headSdf, go);
  res.stageSeconds["growth"] = since(t0);

  t0 = std::chrono::steady_clock::now();
  res.strandTube.assign(pts.size(), -1);
  res.strandEntry.assign(pts.size(), -1);
  std::vector<std::vector<Vec3f>> out(pts.size());
  tbb::parallel_for(std::size_t(0), pts.size(), [&](std::size_t s) {
    std::vector<Vec3f>& p = pts[s];
    std::vector<char> inTube(p.size(), 0);
    if (!tubes.cvert.empty()) followTube(p, inTube, tubes, tubeTree, o, go.stepMm, res.strandTube[s], res.strandEntry[s]);
    out[s] = fuzzed(p, inTube, s, o);
  });
  keepStrands(out, res);
  res.stageSeconds["tubes"] = since(t0);
  progress.report(1.0, "strands done");
  return res;
}

}  // namespace hairdig
