#include "algorithms/capture/VotesJson.h"

#include "io/AtomicFile.h"
#include "io/StrandIO.h"
#include "model/Error.h"

#include <Eigen/Eigenvalues>
#include <nlohmann/json.hpp>

#include <filesystem>

namespace hairdig {

namespace {

nlohmann::ordered_json arr(const std::array<float, 7>& c) {
  nlohmann::ordered_json j = nlohmann::ordered_json::array();
  for (float x : c) j.push_back(x);
  return j;
}

}  // namespace

nlohmann::ordered_json votesToJson(const CaptureResult& r) {
  using J = nlohmann::ordered_json;
  J root;
  root["format"] = "hairdig-capture-votes";
  root["version"] = 1;
  root["pivot"] = {r.examples.pivot.x(), r.examples.pivot.y(), r.examples.pivot.z()};
  root["vote_space"] = "t (mm), 10 x Euler YXZ (rad), 100 x example index";
  const auto& votes = r.voting.votes;
  const auto coverDirection = [&](int c) {
    const auto& d = r.synthesis.coverDirection;
    return c >= 0 && static_cast<std::size_t>(c) < d.size() ? int(d[static_cast<std::size_t>(c)]) : 0;
  };
  std::vector<std::vector<int>> byEx(r.examples.size()), modesByEx(r.examples.size());
  for (std::size_t i = 0; i < votes.size(); ++i) byEx[static_cast<std::size_t>(votes[i].example)].push_back(static_cast<int>(i));
  for (std::size_t m = 0; m < r.voting.modes.size(); ++m)
    modesByEx[static_cast<std::size_t>(r.voting.modes[m].example)].push_back(static_cast<int>(m));
  J exs = J::array();
  for (std::size_t e = 0; e < byEx.size(); ++e) {
    if (byEx[e].empty()) continue;
    J ej;
    ej["example"] = e;
    ej["database"] = r.examples.databaseNames[static_cast<std::size_t>(r.examples.database[e])];
    ej["source_strand"] = r.examples.sourceStrand[e];
    // PCA of the 6-D coordinates.
    Eigen::Matrix<double, 6, 1> mean = Eigen::Matrix<double, 6, 1>::Zero();
    for (int i : byEx[e])
      for (int k = 0; k < 6; ++k) mean[k] += votes[static_cast<std::size_t>(i)].coords[static_cast<std::size_t>(k)];
    mean /= double(byEx[e].size());
    Eigen::Matrix<double, 6, 6> cov = Eigen::Matrix<double, 6, 6>::Zero();
    for (int i : byEx[e]) {
      Eigen::Matrix<double, 6, 1> d;
      for (int k = 0; k < 6; ++k) d[k] = votes[static_cast<std::size_t>(i)].coords[static_cast<std::size_t>(k)] - mean[k];
      cov += d * d.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> es(cov);
    const Eigen::Matrix<double, 6, 1> a1 = es.eigenvectors().col(5), a2 = es.eigenvectors().col(4);
    auto project = [&](const std::array<float, 7>& c) {
      Eigen::Matrix<double, 6, 1> d;
      for (int k = 0; k < 6; ++k) d[k] = c[static_cast<std::size_t>(k)] - mean[k];
      return J{d.dot(a1), d.dot(a2)};
    };
    J vj = J::array(), pj = J::array();
    for (int i : byEx[e]) {
      const Vote& v = votes[static_cast<std::size_t>(i)];
      vj.push_back({{"cover", v.cover}, {"coords", arr(v.coords)}, {"error", v.error}, {"samples", v.samples},
                    {"matched", v.matched}, {"cover_direction", coverDirection(v.cover)}});
      pj.push_back(project(v.coords));
    }
    ej["votes"] = std::move(vj);
    ej["projection"] = std::move(pj);
    J mj = J::array();
    for (int m : modesByEx[e]) {
      const VoteMode& vm = r.voting.modes[static_cast<std::size_t>(m)];
      mj.push_back({{"coords", arr(vm.coords)}, {"projection", project(vm.coords)}, {"density", vm.density},
                    {"cluster", vm.cluster}});
    }
    ej["modes"] = std::move(mj);
    exs.push_back(std::move(ej));
  }
  root["examples"] = std::move(exs);
  J cl = J::array();
  for (const auto& c : r.voting.clusters)
  {
    J dirs = J::array();
    for (int ci : c.covers) dirs.push_back(coverDirection(ci));
    cl.push_back({{"example", c.example}, {"mode", c.mode}, {"density", c.density}, {"covers", c.covers},
                  {"cover_directions", std::move(dirs)}});
  }
  root["clusters"] = std::move(cl);
  return root;
}

void writeVotesJson(const std::string& path, const CaptureResult& r) {
  writeFileAtomically(path, votesToJson(r).dump(1) + "\n");
}

void writeCaptureInspection(const std::string& dir, const CaptureResult& r) {
  using J = nlohmann::ordered_json;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir + ": cannot create the inspection folder (" + ec.message() + ")");
  const std::filesystem::path d(dir);
  J index;
  index["format"] = "hairdig-capture-inspection";
  index["version"] = 1;
  index["units_note"] = ".data files are USC-HairSalon format (metres, y up)";
  saveHairstyle((d / "cover_strands.data").string(), r.coverStrands);
  Hairstyle ex, covers;
  J clusters = J::array();
  for (std::size_t c = 0; c < r.voting.clusters.size(); ++c) {
    const auto& cl = r.voting.clusters[c];
    ex.addStrand(cl.examplePoints);
    const std::size_t begin = covers.strandCount();
    for (int ci : cl.covers) covers.addStrand(r.coverStrands.strand(static_cast<std::size_t>(ci)));
    clusters.push_back({{"example_strand", c}, {"covers_begin", begin}, {"covers_end", covers.strandCount()},
                        {"example", cl.example},
                        {"database", r.examples.databaseNames[static_cast<std::size_t>(r.examples.database[static_cast<std::size_t>(cl.example)])]},
                        {"density", cl.density}});
  }
  saveHairstyle((d / "cluster_examples.data").string(), ex);
  saveHairstyle((d / "cluster_covers.data").string(), covers);
  Hairstyle rib, wisp;
  J ribbons = J::array(), wisps = J::array();
  for (const auto& rb : r.synthesis.ribbons) {
    if (rb.centre.size() >= 2) rib.addStrand(rb.centre);
    else rib.addStrand(std::vector<Vec3f>{rb.centre.front(), rb.centre.front()});
    ribbons.push_back({{"cluster", rb.cluster}, {"covers", rb.covers}, {"segment", {rb.iMin, rb.iMax}}, {"width_mm", rb.width}});
  }
  for (const auto& w : r.synthesis.wisps) {
    wisp.addStrand(w.centreline);
    wisps.push_back({{"cluster", w.cluster}, {"ribbons", w.ribbons}, {"width_mm", w.width}, {"root_index", w.rootIndex},
                     {"matched_samples", w.matchedSamples}});
  }
  saveHairstyle((d / "ribbons.data").string(), rib);
  saveHairstyle((d / "wisps.data").string(), wisp);
  saveHairstyle((d / "strands.data").string(), r.strands());
  index["files"] = {{"cover_strands", "cover_strands.data"}, {"cluster_examples", "cluster_examples.data"},
                    {"cluster_covers", "cluster_covers.data"}, {"ribbons", "ribbons.data"}, {"wisps", "wisps.data"},
                    {"strands", "strands.data"}};
  index["example_sources"] = r.exampleSources;
  index["clusters"] = std::move(clusters);
  index["ribbons"] = std::move(ribbons);
  index["wisps"] = std::move(wisps);
  J stages = J::array();
  for (const auto& s : r.stages) stages.push_back({{"name", s.name}, {"seconds", s.seconds}, {"count", s.count}});
  index["stages"] = std::move(stages);
  writeFileAtomically((d / "index.json").string(), index.dump(1) + "\n");
}

}  // namespace hairdig
