#include "gui/CaptureWorkflow.h"

#include "algorithms/capture/CapturePipeline.h"
#include "algorithms/capture/HeadFitter.h"
#include "algorithms/scene/DefaultHead.h"

#include <Eigen/Eigenvalues>

#include <QLocale>
#include <QStringList>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <stdexcept>

namespace hairdig {

namespace {

// Examples shown in the vote inspector: the ones with the most votes.
constexpr std::size_t kInspectedExamples = 40;
// A vote belongs to the nearest mode of its example when closer than this many bandwidths
// (7-D vote space); farther votes are drawn grey.
constexpr float kModeBasinBandwidths = 3.f;

Hairstyle fromPolylines(const std::vector<std::vector<Vec3f>>& lines) {
  Hairstyle h;
  for (const auto& l : lines)
    if (l.size() >= 2) h.addStrand(l);
  return h;
}

float dist7(const std::array<float, 7>& a, const std::array<float, 7>& b) {
  float s = 0;
  for (int k = 0; k < 7; ++k) s += (a[k] - b[k]) * (a[k] - b[k]);
  return std::sqrt(s);
}

std::vector<ExampleVotes> inspectVotes(const CaptureResult& r, const StrandVotingOptions& voting) {
  const VotingResult& v = r.voting;
  std::map<int, std::vector<int>> votesOf, modesOf;
  for (std::size_t i = 0; i < v.votes.size(); ++i) votesOf[v.votes[i].example].push_back(int(i));
  for (std::size_t i = 0; i < v.modes.size(); ++i) modesOf[v.modes[i].example].push_back(int(i));
  std::vector<std::pair<int, int>> order;   // (-votes, example)
  for (const auto& [ex, ids] : votesOf) order.emplace_back(-int(ids.size()), ex);
  std::sort(order.begin(), order.end());
  if (order.size() > kInspectedExamples) order.resize(kInspectedExamples);

  std::vector<ExampleVotes> out;
  for (const auto& [negCount, ex] : order) {
    const std::vector<int>& ids = votesOf[ex];
    const std::vector<int>& modes = modesOf[ex];
    // PCA of the example's 7-D votes.
    Eigen::Matrix<double, 7, 1> mean = Eigen::Matrix<double, 7, 1>::Zero();
    for (int i : ids)
      for (int k = 0; k < 7; ++k) mean[k] += v.votes[std::size_t(i)].coords[std::size_t(k)];
    mean /= double(ids.size());
    Eigen::Matrix<double, 7, 7> cov = Eigen::Matrix<double, 7, 7>::Zero();
    for (int i : ids) {
      Eigen::Matrix<double, 7, 1> d;
      for (int k = 0; k < 7; ++k) d[k] = v.votes[std::size_t(i)].coords[std::size_t(k)] - mean[k];
      cov += d * d.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 7, 7>> eig(cov);
    const Eigen::Matrix<double, 7, 1> pc1 = eig.eigenvectors().col(6), pc2 = eig.eigenvectors().col(5);
    auto project = [&](const std::array<float, 7>& c) {
      Eigen::Matrix<double, 7, 1> d;
      for (int k = 0; k < 7; ++k) d[k] = c[std::size_t(k)] - mean[k];
      return Eigen::Vector2f(float(d.dot(pc1)), float(d.dot(pc2)));
    };
    ExampleVotes e;
    const int db = ex < int(r.examples.database.size()) ? r.examples.database[std::size_t(ex)] : -1;
    const std::string dbName = db >= 0 && db < int(r.examples.databaseNames.size()) ? r.examples.databaseNames[std::size_t(db)] : "?";
    e.name = QString("example %1: %2 votes, %3 modes (%4)").arg(ex).arg(ids.size()).arg(modes.size()).arg(QString::fromStdString(dbName));
    e.plot.title = QString("example %1: %2 votes, %3 modes").arg(ex).arg(ids.size()).arg(modes.size());
    std::vector<std::vector<int>> modeCovers(modes.size());
    for (int i : ids) {
      const Vote& vote = v.votes[std::size_t(i)];
      e.plot.votes.push_back(project(vote.coords));
      int best = -1;
      float bestD = kModeBasinBandwidths * voting.bandwidth;
      for (std::size_t m = 0; m < modes.size(); ++m) {
        const float d = dist7(vote.coords, v.modes[std::size_t(modes[m])].coords);
        if (d < bestD) bestD = d, best = int(m);
      }
      e.plot.voteMode.push_back(best);
      if (best >= 0) modeCovers[std::size_t(best)].push_back(vote.cover);
    }
    const Hairstyle& exampleStrand = r.examples.strands;
    for (std::size_t m = 0; m < modes.size(); ++m) {
      const VoteMode& mode = v.modes[std::size_t(modes[m])];
      e.plot.modes.push_back(project(mode.coords));
      e.plot.modeSupport.push_back(float(modeCovers[m].size()));
      std::vector<int> covers = modeCovers[m];
      std::vector<Vec3f> transformed;
      if (mode.cluster >= 0 && std::size_t(mode.cluster) < v.clusters.size()) {
        const StrandCluster& c = v.clusters[std::size_t(mode.cluster)];
        covers = c.covers;
        transformed = c.examplePoints;
      } else if (std::size_t(ex) < exampleStrand.strandCount()) {
        const RigidTransform T = transformFromCoordinates(mode.coords, r.examples.pivot, voting);
        for (const Vec3f& p : exampleStrand.strand(std::size_t(ex))) transformed.push_back(T.apply(p));
      }
      std::sort(covers.begin(), covers.end());
      covers.erase(std::unique(covers.begin(), covers.end()), covers.end());
      std::vector<std::size_t> idx;
      for (int c : covers)
        if (c >= 0 && std::size_t(c) < r.coverStrands.strandCount()) idx.push_back(std::size_t(c));
      e.modeCoverStrands.push_back(r.coverStrands.subset(idx));
      Hairstyle ex1;
      if (transformed.size() >= 2) ex1.addStrand(transformed);
      e.modeExample.push_back(std::move(ex1));
    }
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace

bool captureAvailable() { return true; }
QString captureUnavailableReason() { return {}; }

CaptureRunArgs captureRunArgs(const CaptureWorkflowInputs& in) {
  CaptureRunArgs args = in.args;
  const std::size_t all = thesisDatabaseParameters().size();
  args.dbSet = "thesis";
  args.db = "auto";
  if (in.databases.size() != all) {
    args.db.clear();
    for (int i : in.databases) {
      if (!args.db.empty()) args.db += ',';
      args.db += std::to_string(i);
    }
  }
  args.headPose.reset();
  if (in.head) {
    const SimilarityTransform& t = in.head->transform;
    const bool unmoved = t.scale == 1.f && t.rotation.coeffs() == Eigen::Quaternionf::Identity().coeffs() &&
                         t.translation == Eigen::Vector3f::Zero();
    if (!unmoved) args.headPose = t;
  }
  return args;
}

CaptureWorkflowResult runCaptureWorkflow(const CaptureWorkflowInputs& in, Progress& progress) {
  if (!in.cloud) throw std::invalid_argument("runCaptureWorkflow: no cloud");
  if (in.databases.empty()) throw std::invalid_argument("runCaptureWorkflow: no database");
  const CaptureRunArgs args = captureRunArgs(in);
  CaptureOptions options = captureOptionsFrom(args);
  SubProgress dbProgress(progress, 0.0, 0.2, "example databases");
  const std::vector<ExampleDatabase> dbs =
      loadCaptureDatabases(defaultExampleCacheDir(), captureDatabaseParameters(args), options, dbProgress);

  // The head as `hairdig capture` takes it: the default head at --head-pose, fitted to the cloud
  // (inside runCapture, with the same options) unless --no-head-fit.
  CaptureInputs inputs;
  inputs.cloud = *in.cloud;
  inputs.cloudName = in.cloudPath.empty() ? "scan" : in.cloudPath;
  inputs.head = defaultHead();
  if (args.headPose) inputs.head.transform = *args.headPose;
  inputs.headIsFitted = args.noHeadFit;
  inputs.databases = &dbs;
  SubProgress capProgress(progress, 0.2, 1.0);
  const CaptureResult r = runCapture(inputs, options, capProgress);

  CaptureWorkflowResult out;
  out.headTransform = r.head.transform;
  out.headFit = r.headFit;
  std::vector<std::size_t> hair;
  for (std::size_t i = 0; i < r.isHair.size(); ++i)
    if (r.isHair[i]) hair.push_back(i);
  out.layers.push_back(makeLayer("hair points", in.cloud->subset(hair), LayerRole::Intermediate, false));
  out.layers.push_back(makeLayer("cover strands", r.coverStrands, LayerRole::Intermediate, false));
  {
    std::vector<std::vector<Vec3f>> lines;
    for (const StrandCluster& c : r.voting.clusters) lines.push_back(c.examplePoints);
    out.layers.push_back(makeLayer("example clusters", fromPolylines(lines), LayerRole::Intermediate, false, "cluster"));
  }
  {
    std::vector<std::vector<Vec3f>> lines;
    for (const Ribbon& rb : r.synthesis.ribbons) lines.push_back(rb.centre);
    out.layers.push_back(makeLayer("ribbons", fromPolylines(lines), LayerRole::Intermediate, false, "cluster"));
  }
  {
    std::vector<std::vector<Vec3f>> lines;
    for (const Wisp& w : r.synthesis.wisps) lines.push_back(w.centreline);
    out.layers.push_back(makeLayer("wisps", fromPolylines(lines), LayerRole::Intermediate, false, "cluster"));
  }
  out.layers.push_back(makeLayer("captured strands", r.strands(), LayerRole::Result, true));
  out.votes = inspectVotes(r, options.voting);
  {
    const QLocale loc;
    auto n = [&loc](std::size_t k) { return loc.toString(qulonglong(k)); };
    const QString covers = n(r.coverStrands.strandCount()), votes = n(r.voting.votes.size()),
                  modes = n(r.voting.modes.size()), clusters = n(r.voting.clusters.size()),
                  ribbons = n(r.synthesis.ribbons.size()), wisps = n(r.synthesis.wisps.size()),
                  strands = n(r.strands().strandCount());
    out.summary = QString("%1 cover strands, %2 votes, %3 modes, %4 clusters, %5 ribbons, %6 wisps, %7 strands")
                      .arg(covers, votes, modes, clusters, ribbons, wisps, strands);
    QStringList rows;
    auto row = [&rows](const QString& what, const QString& value) {
      rows << QString("<tr><td style='padding-right:10px; color:#a0a4ab'>%1</td><td>%2</td></tr>").arg(what, value);
    };
    row("Cover strands", covers);
    row("Votes", QString("%1 → %2 modes").arg(votes, modes));
    row("Clusters", QString("%1 → %2 ribbons, %3 wisps").arg(clusters, ribbons, wisps));
    row("Strands", QString("<b>%1</b>").arg(strands));
    out.panelSummary = "<table cellspacing='0' cellpadding='1'>" + rows.join("") + "</table>";
  }
  out.step = captureStep(args, in.cloudPath.empty() ? std::string(kCaptureCloudFile) : in.cloudPath, "capture.hair");
  return out;
}

bool headFitAvailable() { return true; }
QString headFitUnavailableReason() { return {}; }

HeadFitWorkflowResult fitHeadWorkflow(const PointCloud& cloud, const HeadModel& head, Progress& progress) {
  const HeadFitResult r = fitHeadToCloud(cloud, head, HeadFitOptions{}, progress);
  return {r.transform, r.quality};
}

}  // namespace hairdig
