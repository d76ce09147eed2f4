// Stand-in for algorithms/synth (DefaultHead, HairstyleSynthesizer) until they land: an
// ellipsoidal head with a neck and a nose bump, and analytic wavy strands grown from its scalp
// under a gravity pull, kept outside the head.
#include "gui/DemoScene.h"

#include "algorithms/common/Random.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace hairdig {

namespace {

constexpr float kPi = 3.14159265358979f;
const Eigen::Vector3f kRadii(78.f, 112.f, 98.f);      // cranium ellipsoid radii (mm)
const Eigen::Vector3f kCentre(0.f, 15.f, -5.f);       // cranium centre (mm)

float ellipsoidValue(const Eigen::Vector3f& p) {
  return ((p - kCentre).array() / kRadii.array()).square().sum();
}

// Scalp region on the cranium, by the direction from its centre (1 = scalp).
float scalpWeightOf(const Eigen::Vector3f& u) {
  if (u.y() < -0.25f) return 0.f;
  if (u.z() > 0.35f && u.y() < 0.55f) return 0.f;   // forehead and face
  if (std::abs(u.x()) > 0.8f && u.y() < 0.2f) return 0.f;   // ears / temples
  return 1.f;
}

}  // namespace

HeadModel demoHead() {
  HeadModel head;
  head.name = "default head";
  TriangleMesh& m = head.mesh;
  const int rings = 64, segments = 96;
  // Cranium: a UV ellipsoid with a nose bump; the lower cap narrows into a neck down to y=-210.
  for (int i = 0; i <= rings; ++i) {
    const float theta = kPi * float(i) / float(rings);
    for (int j = 0; j < segments; ++j) {
      const float phi = 2.f * kPi * float(j) / float(segments);
      Eigen::Vector3f u(std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi));
      Eigen::Vector3f p = kCentre + u.cwiseProduct(kRadii);
      if (u.y() < -0.6f) {   // neck: blend towards a cylinder of radius 52 mm
        const float t = std::min(1.f, (-0.6f - u.y()) / 0.4f);
        Eigen::Vector2f xz(u.x(), u.z());
        if (xz.norm() > 1e-6f) xz.normalize();
        const float r = 52.f;
        const Eigen::Vector3f cyl(r * xz.x(), -95.f - 115.f * t, r * xz.y() - 10.f);
        p = (1.f - t) * p + t * cyl;
      }
      if (u.z() > 0.f) {   // nose and chin bumps
        const float nose = 22.f * std::exp(-(std::pow(p.x() / 11.f, 2.f) + std::pow((p.y() + 5.f) / 22.f, 2.f)));
        const float chin = 10.f * std::exp(-(std::pow(p.x() / 25.f, 2.f) + std::pow((p.y() + 80.f) / 15.f, 2.f)));
        p.z() += nose + chin;
      }
      m.vertices.push_back(p);
      head.scalpWeight.push_back(scalpWeightOf(u));
    }
  }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const int a = i * segments + j, b = i * segments + (j + 1) % segments;
      const int c = a + segments, d = b + segments;
      m.faces.emplace_back(a, c, b);
      m.faces.emplace_back(b, c, d);
    }
  m.computeVertexNormals();
  return head;
}

Hairstyle demoHairstyle(const HeadModel& /*head*/, const DemoSceneOptions& options, Progress& progress) {
  const int n = std::max(0, options.strands);
  const int points = 100;
  const bool wavy = options.preset != "straight";
  Hairstyle style;
  style.reserve(std::size_t(n), std::size_t(n) * points);
  std::vector<Vec3f> pts(points);
  for (int s = 0; s < n; ++s) {
    if (s % 256 == 0) {
      progress.checkCancelled();
      progress.report(double(s) / std::max(1, n), "growing strands");
    }
    Rng rng = itemRng(options.seed, std::uint64_t(s));
    Eigen::Vector3f u;
    do {
      u = Eigen::Vector3f(gaussian(rng), gaussian(rng), gaussian(rng)).normalized();
    } while (scalpWeightOf(u) < 0.5f);
    const Eigen::Vector3f root = kCentre + u.cwiseProduct(kRadii);
    const Eigen::Vector3f normal = ((root - kCentre).array() / kRadii.array().square()).matrix().normalized();
    const float length = uniform(rng, 170.f, 250.f);
    const float step = length / float(points - 1);
    Eigen::Vector3f dir = normal, p = root;
    pts[0] = root;
    for (int k = 1; k < points; ++k) {
      dir = (dir + 0.09f * Eigen::Vector3f(0.f, -1.f, -0.15f)).normalized();
      p += step * dir;
      // Keep the strand outside a slightly inflated head.
      for (int it = 0; it < 4 && ellipsoidValue(p) < 1.12f; ++it)
        p = kCentre + (p - kCentre) * 1.03f;
      pts[k] = p;
    }
    if (wavy) {
      const float amplitude = uniform(rng, 3.f, 7.f), wavelength = uniform(rng, 35.f, 50.f);
      const float phase = uniform(rng, 0.f, 2.f * kPi);
      for (int k = 1; k < points; ++k) {
        const Eigen::Vector3f t = (pts[k] - pts[k - 1]).normalized();
        Eigen::Vector3f side = t.cross(normal);
        if (side.norm() < 1e-4f) side = t.unitOrthogonal();
        const float sArc = step * float(k);
        const float ramp = std::min(1.f, sArc / 30.f);
        pts[k] += ramp * amplitude * std::sin(2.f * kPi * sArc / wavelength + phase) * side.normalized();
      }
    }
    style.addStrand(pts);
  }
  progress.report(1.0, "growing strands");
  return style;
}

}  // namespace hairdig
