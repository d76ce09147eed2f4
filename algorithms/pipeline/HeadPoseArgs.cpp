#include "algorithms/pipeline/HeadPoseArgs.h"

#include "model/Document.h"
#include "model/Error.h"

#include <CLI/CLI.hpp>

#include <array>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace hairdig {

std::string headPoseArgument(const SimilarityTransform& p) {
  const Eigen::Quaternionf& q = p.rotation;
  const std::array<float, 8> v{p.scale, q.w(), q.x(), q.y(), q.z(), p.translation.x(), p.translation.y(), p.translation.z()};
  std::string out;
  for (float f : v) out += (out.empty() ? "" : ",") + pipelineArgument(f);
  return out;
}

SimilarityTransform parseHeadPose(const std::string& text) {
  std::array<float, 8> v{};
  std::stringstream ss(text);
  std::string item;
  std::size_t n = 0;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    const float f = std::strtof(item.c_str(), &end);
    if (n >= v.size() || item.empty() || !end || *end != '\0' || !std::isfinite(f))
      throw InputError("--head-pose: '" + text + "' is not S,QW,QX,QY,QZ,TX,TY,TZ (eight numbers)");
    v[n++] = f;
  }
  if (n != v.size()) throw InputError("--head-pose: '" + text + "' is not S,QW,QX,QY,QZ,TX,TY,TZ (eight numbers)");
  if (!(v[0] > 0.f)) throw InputError("--head-pose: the scale must be positive");
  const float qn = std::sqrt(v[1] * v[1] + v[2] * v[2] + v[3] * v[3] + v[4] * v[4]);
  if (std::abs(qn - 1.f) > 1e-3f) throw InputError("--head-pose: QW,QX,QY,QZ is not a unit quaternion");
  SimilarityTransform p;
  p.scale = v[0];
  p.rotation = Eigen::Quaternionf(v[1], v[2], v[3], v[4]);
  p.translation = Eigen::Vector3f(v[5], v[6], v[7]);
  return p;
}

void addHeadPoseOption(CLI::App& sub, std::optional<SimilarityTransform>& pose) {
  sub.add_option_function<std::string>(
         "--head-pose", [&pose](const std::string& s) { pose = parseHeadPose(s); },
         "where the head starts: world = S R local + T with R the unit quaternion QW,QX,QY,QZ (the desktop "
         "application records its head layer's placement with it)")
      ->type_name("S,QW,QX,QY,QZ,TX,TY,TZ")
      ->check([](const std::string& s) {
        try {
          parseHeadPose(s);
          return std::string();
        } catch (const InputError& e) {
          const std::string m = e.what(), prefix = "--head-pose: ";   // CLI11 names the option itself
          return m.rfind(prefix, 0) == 0 ? m.substr(prefix.size()) : m;
        }
      });
}

}  // namespace hairdig
