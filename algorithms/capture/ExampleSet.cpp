#include "algorithms/capture/ExampleSet.h"

#include <algorithm>
#include <cstdio>
#include <limits>

namespace hairdig {

std::string exampleDatabaseName(const ExampleDatabaseParams& p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "c%.2f_k%.1f", p.kappa1Rest, p.stiffness);
  return buf;
}

float scalpTopLocalY(const HeadModel& head) {
  float top = -std::numeric_limits<float>::infinity();
  for (std::size_t v = 0; v < head.mesh.vertices.size(); ++v)
    if (head.isScalpVertex(static_cast<int>(v))) top = std::max(top, head.mesh.vertices[v].y());
  return std::isfinite(top) ? top : 0.f;
}

SimilarityTransform canonicalExampleToWorld(const HeadModel& head, const ExampleDatabaseOptions& dbOptions,
                                            float scalpTop) {
  const Eigen::Vector3f c = dbOptions.boundary.centre.cast<float>();
  const float sphereTop = c.y() + static_cast<float>(dbOptions.boundary.radius);
  SimilarityTransform t = head.transform;
  // canonical p -> local p + (0, dy, 0) - (c.x, 0, c.z) -> world
  const Eigen::Vector3f offset(-c.x(), scalpTop - sphereTop, -c.z());
  t.translation = head.transform.translation + head.transform.scale * (head.transform.rotation * offset);
  return t;
}

void placeExampleDatabases(ExampleSet& set, const std::vector<ExampleDatabase>& dbs, const std::vector<int>& selected,
                           const HeadModel& head, const ExampleDatabaseOptions& dbOptions, float scalpTop,
                           const ExampleSubsampling& sub) {
  const SimilarityTransform place = canonicalExampleToWorld(head, dbOptions, scalpTop);
  set.pivot = place.apply(dbOptions.boundary.centre.cast<float>());
  for (int d : selected) {
    const ExampleDatabase& db = dbs.at(static_cast<std::size_t>(d));
    const int dbIndex = static_cast<int>(set.databaseNames.size());
    set.databaseNames.push_back(exampleDatabaseName(db.params));
    const int phiN = std::max(1, dbOptions.phiSamples);
    const int lenN = std::max(1, static_cast<int>(db.strands.strandCount()) / phiN);
    for (std::size_t s = 0; s < db.strands.strandCount(); ++s) {
      const int iPhi = static_cast<int>(s) % phiN, iL = static_cast<int>(s) / phiN;
      if (iPhi % std::max(1, sub.phiStride) != 0) continue;
      if ((lenN - 1 - iL) % std::max(1, sub.lengthStride) != 0) continue;
      if (db.strands.strandSize(s) < 2) continue;
      std::vector<Vec3f> pts = resamplePolyline(db.strands.strand(s), std::max<std::size_t>(sub.samples, 2));
      for (auto& p : pts) p = place.apply(p);
      set.strands.addStrand(pts);
      set.database.push_back(dbIndex);
      set.sourceStrand.push_back(static_cast<int>(s));
      set.canonical.push_back(1);
    }
  }
}

void appendWorldExamples(ExampleSet& set, const Hairstyle& strands, const std::string& name, std::size_t samples) {
  const int dbIndex = static_cast<int>(set.databaseNames.size());
  set.databaseNames.push_back(name);
  for (std::size_t s = 0; s < strands.strandCount(); ++s) {
    if (strands.strandSize(s) < 2) continue;
    std::vector<Vec3f> pts = resamplePolyline(strands.strand(s), std::max<std::size_t>(samples, 2));
    set.strands.addStrand(pts);
    set.database.push_back(dbIndex);
    set.sourceStrand.push_back(static_cast<int>(s));
    set.canonical.push_back(0);
  }
}

}  // namespace hairdig
