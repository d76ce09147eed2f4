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

}  // namespace

BraidStrandResult synthesizeBraidStrands(const PointCloud& scan, const std::vector<char>& covered,
                                         const BraidCurveSet& curves, const HeadModel& head,
                                         const BraidStrandOptions& o, Progress& progress) {
  BraidStrandResult res;
  const KdTree3 scanTree(scan.positions);
  // Flattened tubes, each extended before its start by startExtensionMm along its start tangent.
  std::vector<Centerline> extLines;
  std::vector<std::vector<float>> extRadii;
  for (const auto& b : curves.braids)
    for (std::size_t i = 0; i < b.centerlines.size(); ++i) {
      const Centerline& c = b.centerlines[i];
      Centerline e;
      std::vector<float> r;
      const int steps = c.size() >= 2 ? int(std::floor(o.startExtensionMm)) : 0;
      const Vec3f t = c.size() >= 2 ? Vec3f((c[std::min<std::size_t>(c.size() - 1, 3)] - c[0]).normalized()) : Vec3f::Zero();
      for (int k = steps; k >= 1 && t.allFinite(); --k) {
        e.push_back(c[0] - float(k) * t);
        r.push_back(b.radius[i][0]);
      }
      e.insert(e.end(), c.begin(), c.end());
      r.insert(r.end(), b.radius[i].begin(), b.radius[i].end());
      // The end: on while the scan still has hair near the extension.
      if (c.size() >= 2) {
        const Vec3f te = (c.back() - c[c.size() - std::min<std::size_t>(c.size(), 4)]).normalized();
        for (int k = 1; k <= int(std::floor(o.endExtensionMm)) && te.allFinite(); ++k) {
          const Vec3f q = c.back() + float(k) * te;
          float d = 0;
          scanTree.nearest(q, &d);
          if (d > o.extensionSupportMm) break;
          e.push_back(q);
          r.push_back(b.radius[i].back());
        }
      }
      extLines.push_back(std::move(e));
      extRadii.push_back(std::move(r));
    }
  {
    std::size_t g = 0;
    res.followed.type = curves.type;
    for (const auto& b : curves.braids) {
      BraidCurves fb;
      for (std::size_t i = 0; i < b.centerlines.size(); ++i, ++g) {
        fb.centerlines.push_back(extLines[g]);
        fb.radius.push_back(extRadii[g]);
      }
      res.followed.braids.push_back(std::move(fb));
    }
  }
  std::vector<const Centerline*> lines;
  std::vector<const std::vector<float>*> radii;
  for (std::size_t l = 0; l < extLines.size(); ++l) {
    lines.push_back(&extLines[l]);
    radii.push_back(&extRadii[l]);
  }
  std::vector<TubeFrames> frames;
  for (const auto* c : lines) frames.push_back(parallelTransportFrames(*c));
  std::vector<Eigen::Vector3f> cvert;
  std::vector<std::pair<int, int>> cref;
  Eigen::AlignedBox3f braidBox;
  float maxR = 0;
  for (std::size_t l = 0; l < lines.size(); ++l)
    for (std::size_t k = 0; k < lines[l]->size(); ++k) {
      cvert.push_back((*lines[l])[k]);
      cref.emplace_back(int(l), int(k));
      braidBox.extend((*lines[l])[k]);
      maxR = std::max(maxR, (*radii[l])[k]);
    }
  // Samples.
  std::vector<Vec3f> cp, cd, fp, fd;
  std::vector<float> cw, fw;
  Eigen::AlignedBox3f fineBox = braidBox;
  if (!braidBox.isEmpty()) {
    fineBox.min().array() -= o.braidPaddingMm + maxR;
    fineBox.max().array() += o.braidPaddingMm + maxR;
  }
  Eigen::AlignedBox3f all;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    all.extend(scan.positions[i]);
    const Vec3f d = scan.orientations[i].normalized();
    if (!d.allFinite()) continue;
    const bool cov = i < covered.size() && covered[i];
    if (!cov) {
      cp.push_back(scan.positions[i]);
      cd.push_back(d);
      cw.push_back(1.f);
    }
    if (!braidBox.isEmpty() && fineBox.contains(scan.positions[i])) {
      fp.push_back(scan.positions[i]);
      fd.push_back(d);
      fw.push_back(1.f);
    }
  }
  for (std::size_t l = 0; l < lines.size(); ++l)
    for (std::size_t k = 0; k < lines[l]->size(); ++k) {
      cp.push_back((*lines[l])[k]);
      cd.push_back(frames[l].tangent[k]);
      cw.push_back(1.f);
      fp.push_back((*lines[l])[k]);
      fd.push_back(frames[l].tangent[k]);
      fw.push_back(3.f);
    }
  all.extend(braidBox);
  all.min().array() -= 20.f;
  all.max().array() += 20.f;

  auto t0 = std::chrono::steady_clock::now();
  progress.report(0.0, "orientation field");
  OrientationFieldOptions co;
  co.voxelMm = o.coarseVoxelMm;
  co.directed = false;
  NullProgress quiet;
  const OrientationField coarse = buildOrientationField(cp, cd, cw, all, co, quiet);
  res.stageSeconds["coarse_field"] = since(t0);
  progress.checkCancelled();
  OrientationField fine;
  if (!braidBox.isEmpty()) {
    progress.report(0.15, "braid orientation field (1 mm)");
    OrientationFieldOptions fo;
    fo.voxelMm = o.braidVoxelMm;
    fo.directed = false;
    t0 = std::chrono::steady_clock::now();
    fine = buildOrientationField(fp, fd, fw, fineBox, fo, quiet);
    res.braidFieldSeconds = since(t0);
    res.stageSeconds["fine_field"] = res.braidFieldSeconds;
    res.braidFieldCells = {fine.direction.nx(), fine.direction.ny(), fine.direction.nz()};
  }
  progress.checkCancelled();

  // Occupancy over the coarse grid and the head's signed distance.
  progress.report(0.35, "occupancy and head distance");
  t0 = std::chrono::steady_clock::now();
  const KdTree3 tubeTree(cvert);
  ScalarGrid occ(coarse.direction.nx(), coarse.direction.ny(), coarse.direction.nz(), coarse.direction.origin(),
                 coarse.direction.voxelSize(), 0.f);
  // A cell is occupied when a scan point lies within occupancyRadiusMm of its centre or a tube
  // vertex within 2 maxR + braidPaddingMm: every point marks the cells of its ball (the same test as
  // a nearest-point query per cell, at a fraction of the cost).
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
  splat(cvert, 2.f * maxR + o.braidPaddingMm);
  res.stageSeconds["occupancy"] = since(t0);
  t0 = std::chrono::steady_clock::now();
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
  } else {
    const MeshDistance headDist(head.worldMesh());
    headSdf = signedDistanceGrid(headDist, all, o.coarseVoxelMm, quiet);
  }
  res.stageSeconds["head_distance"] = since(t0);
  progress.checkCancelled();

  // Roots.
  progress.report(0.5, "growing strands");
  t0 = std::chrono::steady_clock::now();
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
    if (!cvert.empty()) {
      // Toward the start of the nearest braid.
      float best = std::numeric_limits<float>::infinity();
      for (const auto* c : lines) {
        const float dd = (c->front() - g.position).norm();
        if (dd < best) {
          best = dd;
          ref = (c->front() - g.position).normalized();
        }
      }
    }
    Vec3f d0 = coarse.sample(g.position, ref);
    if (d0.squaredNorm() == 0.f) d0 = ref;
    if (d0.dot(ref) < 0) d0 = -d0;
    g.direction = d0;
    seeds.push_back(g);
  }
  GrowInputs gi;
  gi.field = &coarse;
  gi.occupancy = &occ;
  gi.headSignedDistance = &headSdf;
  StrandGrowerOptions go = o.grow;
  go.resampleTo = 0;
  std::vector<std::size_t> kept;
  const Hairstyle grown = growStrands(gi, seeds, go, quiet, &kept);
  progress.checkCancelled();

  // Continue in the fine field from where a strand enters the braid region.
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
  if (!fineSeeds.empty()) {
    GrowInputs fi;
    fi.field = &fine;
    fi.headSignedDistance = &headSdf;
    StrandGrowerOptions fgo = go;
    fgo.minLengthMm = 0.f;
    std::vector<std::size_t> fk;
    const Hairstyle fg = growStrands(fi, fineSeeds, fgo, quiet, &fk);
    for (std::size_t q = 0; q < fg.strandCount(); ++q) {
      auto& dst = pts[fineOf[fk[q]]];
      const auto st = fg.strand(q);
      for (std::size_t k = 1; k < st.size(); ++k) dst.push_back(st[k]);
    }
  }

  res.stageSeconds["growth"] = since(t0);
  t0 = std::chrono::steady_clock::now();
  // Tube following and fuzziness.
  res.strandTube.assign(pts.size(), -1);
  res.strandEntry.assign(pts.size(), -1);
  std::vector<std::vector<Vec3f>> out(pts.size());
  tbb::parallel_for(std::size_t(0), pts.size(), [&](std::size_t s) {
    std::vector<Vec3f>& p = pts[s];
    std::vector<char> inTube(p.size(), 0);
    if (!cvert.empty()) {
      std::vector<int> idx;
      std::vector<float> dist;
      for (std::size_t k = 0; k < p.size(); ++k) {
        tubeTree.knn(p[k], 1, idx, dist);
        if (idx.empty()) break;
        const auto [l, v] = cref[std::size_t(idx[0])];
        const float r = (*radii[l])[std::size_t(v)];
        if (dist[0] > o.tubeEntryFraction * r) continue;
        const Centerline& c = *lines[l];
        const TubeFrames& fr = frames[l];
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
          const float rq = (*radii[l])[q];
          p.push_back(c[q] + rq * (a * fr.normal[q] + b * fr.binormal[q]));
          inTube.push_back(1);
        }
        res.strandTube[s] = l;
        res.strandEntry[s] = v;
        break;
      }
      if (res.strandTube[s] < 0 && !p.empty()) {
        // Ended near the braid without entering: led into the nearest tube (first half only).
        tubeTree.knn(p.back(), 1, idx, dist);
        if (!idx.empty() && dist[0] <= o.snapDistanceMm) {
          const auto [l, v] = cref[std::size_t(idx[0])];
          const Centerline& c = *lines[l];
          if (std::size_t(v) * 2 < c.size()) {
            const TubeFrames& fr = frames[l];
            const Vec3f from = p.back(), to = c[v];
            const int steps = int(std::ceil((to - from).norm() / go.stepMm));
            for (int q = 1; q < steps; ++q) {
              p.push_back(from + (to - from) * (float(q) / float(steps)));
              inTube.push_back(0);
            }
            for (std::size_t q = std::size_t(v); q < c.size(); ++q) {
              p.push_back(c[q] + (*radii[l])[q] * 0.f * fr.normal[q]);
              inTube.push_back(1);
            }
            res.strandTube[s] = l;
            res.strandEntry[s] = v;
          }
        }
      }
    }
    // Fuzziness.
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
    out[s] = std::move(clean);
  });
  for (std::size_t s = 0; s < out.size(); ++s) {
    if (out[s].size() < 2) continue;
    res.strands.addStrand(out[s]);
    if (res.strandTube[s] >= 0) ++res.enteredBraid;
  }
  // strandTube follows the kept strands.
  std::vector<int> tubes, entries;
  for (std::size_t s = 0; s < out.size(); ++s)
    if (out[s].size() >= 2) {
      tubes.push_back(res.strandTube[s]);
      entries.push_back(res.strandEntry[s]);
    }
  res.strandTube = std::move(tubes);
  res.strandEntry = std::move(entries);
  res.stageSeconds["tubes"] = since(t0);
  progress.report(1.0, "strands done");
  return res;
}

}  // namespace hairdig
