// Head-fit measurement table (experiments program, not run by ctest).
#include "algorithms/capture/CaptureOptionRegistry.h"
#include "algorithms/capture/HeadFitter.h"
#include "algorithms/common/OptionRegistry.h"
#include "algorithms/scene/DefaultHead.h"
#include "io/PointCloudPly.h"
#include "tests/algorithms/capture/HeadFitError.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace hairdig {
namespace {

using headfit_test::HeadError;
using headfit_test::headError;
using headfit_test::kPi;

// Measurement table (not part of the normal run): HEADFIT_TABLE_DIR holds <preset>_<pct>.ply scans
// of `hairdig synth scan` (true head = the default head at identity). Each cloud is also moved by
// offset similarities (the head elsewhere); the fit starts from the default head at identity.
TEST(HeadFitter, Table) {
  const char* dir = std::getenv("HEADFIT_TABLE_DIR");
  ASSERT_NE(dir, nullptr);
  const char* presetsEnv = std::getenv("HEADFIT_PRESETS");
  std::vector<std::string> presets{"straight-long", "wavy", "curly", "bob-bangs"};
  if (presetsEnv) {
    presets.clear();
    std::string s = presetsEnv;
    for (std::size_t b = 0; b <= s.size();) {
      std::size_t e = s.find(',', b);
      if (e == std::string::npos) e = s.size();
      presets.push_back(s.substr(b, e - b));
      b = e + 1;
    }
  }
  struct Offset {
    const char* name;
    float scale, yaw, pitch;
    Eigen::Vector3f t;
  };
  const std::vector<Offset> offsets{{"default", 1.f, 0, 0, {0, 0, 0}},
                                    {"A+30/+10%/yaw+15", 1.1f, 15, 0, {30, -30, 30}},
                                    {"B-30/-10%/pitch-15", 0.9f, 0, -15, {-30, 30, -30}},
                                    {"C/-10%/yaw-15,pitch+15", 0.9f, -15, 15, {30, 30, -30}},
                                    {"D/+10%/yaw+15,pitch-15", 1.1f, 15, -15, {-30, -30, 30}},
                                    {"pitch-15", 1.f, 0, -15, {0, 0, 0}},
                                    {"scale0.9", 0.9f, 0, 0, {0, 0, 0}},
                                    {"t-30,30,-30", 1.f, 0, 0, {-30, 30, -30}}};
  const HeadModel& head = defaultHead();
  NullProgress np;
  for (const auto& preset : presets)
    for (int pct : {0, 30, 60}) {
      if (const char* e = std::getenv("HEADFIT_OUTLIERS"); e && std::string(e).find(std::to_string(pct)) == std::string::npos) continue;
      const std::string file = std::string(dir) + "/" + preset + "_" + std::to_string(pct) + ".ply";
      const PointCloud base = readPointCloudPly(file);
      for (std::size_t oi = 0; oi < offsets.size(); ++oi) {
        const Offset& off = offsets[oi];
        if (const char* e = std::getenv("HEADFIT_OFFSETS"); e && std::string(e).find(char('0' + oi)) == std::string::npos) continue;
        SimilarityTransform truth;
        truth.scale = off.scale;
        truth.rotation = Eigen::Quaternionf(Eigen::AngleAxisf(off.yaw * kPi / 180.f, Eigen::Vector3f::UnitY()) *
                                            Eigen::AngleAxisf(off.pitch * kPi / 180.f, Eigen::Vector3f::UnitX()));
        truth.translation = off.t;
        PointCloud cloud = base;
        for (auto& p : cloud.positions) p = truth.apply(p);
        const auto t0 = std::chrono::steady_clock::now();
        std::string err;
        HeadFitResult r;
        try {
          HeadModel start = head;
          if (std::getenv("HEADFIT_START_TRUTH")) start.transform = truth;
          HeadFitOptions fo;
          if (const char* e = std::getenv("HEADFIT_OPT")) {
            // "key=value,...": HeadFitOptions keys of the capture registry (capture --tune headFit.KEY).
            OptionRegistry reg("HEADFIT_OPT");
            registerHeadFitOptions(reg, fo);
            std::istringstream in(e);
            for (std::string kv; std::getline(in, kv, ',');) reg.apply(kv);
          }
          r = fitHeadToCloud(cloud, start, fo, np);
        } catch (const std::exception& e) {
          err = e.what();
        }
        const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (!err.empty()) {
          std::printf("TABLE %-14s %3d%% %-24s FAILED %s (%.2f s)\n", preset.c_str(), pct, off.name, err.c_str(), secs);
          continue;
        }
        const HeadError e = headError(head, truth, r.transform);
        std::printf("TABLE %-14s %3d%% %-24s mean %.2f mm scalp %.2f mm vtx %.2f mm scale %.2f %% rot %.2f deg %.2f s\n",
                    preset.c_str(), pct, off.name, e.surfaceMm, e.scalpSurfaceMm, e.vertexMm, e.scalePct, e.rotDeg, secs);
      }
    }
}

}  // namespace
}  // namespace hairdig
