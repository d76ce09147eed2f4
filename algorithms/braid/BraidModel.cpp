#include "algorithms/braid/BraidModel.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace hairdig {

const char* braidTypeName(BraidType t) {
  switch (t) {
    case BraidType::ThreeStrand: return "three-strand";
    case BraidType::FourStrand: return "four-strand";
    case BraidType::DutchFiveStrand: return "dutch-five-strand";
    case BraidType::Fishtail: return "fishtail";
    case BraidType::Custom: return "custom";
  }
  return "custom";
}

bool parseBraidType(const std::string& name, BraidType& out) {
  for (BraidType t : {BraidType::ThreeStrand, BraidType::FourStrand, BraidType::DutchFiveStrand, BraidType::Fishtail,
                      BraidType::Custom}) {
    if (name == braidTypeName(t)) {
      out = t;
      return true;
    }
  }
  return false;
}

BraidModelOptions defaultBraidModel(BraidType type) {
  BraidModelOptions o;
  o.type = type;
  switch (type) {
    case BraidType::ThreeStrand:
    case BraidType::Custom:
      break;
    case BraidType::FourStrand:
      o.strands = 4;
      o.a = 14.f;
      o.offset = float(2.0 * std::sin(std::numbers::pi / 8.0));
      break;
    case BraidType::DutchFiveStrand:
      o.strands = 5;
      o.a = 16.f;
      o.b = 5.f;
      o.period = 80.f;
      o.sense = -1.f;
      o.samplesPerPeriod = 160;
      break;
    case BraidType::Fishtail:
      o.strands = 7;
      o.a = 10.f;
      o.b = 6.f;
      o.period = 70.f;
      o.lift = 0.4f;
      o.dwell = 1.f;
      o.samplesPerPeriod = 160;
      break;
  }
  return o;
}

namespace {

void validate(const BraidModelOptions& o) {
  if (o.strands < 2) throw std::invalid_argument("braid model: needs at least 2 strands");
  if (!(o.a > 0.f) || !(o.b > 0.f) || !(o.period > 0.f) || !(o.periods > 0.f) || o.samplesPerPeriod < 4)
    throw std::invalid_argument("braid model: a, b, period, periods must be positive, samplesPerPeriod >= 4");
  for (float v : {o.a, o.b, o.period, o.phase, o.sense, o.offset, o.lift, o.dwell, o.periods})
    if (!std::isfinite(v)) throw std::invalid_argument("braid model: non-finite parameter");
  if (o.dwell < 0.f) throw std::invalid_argument("braid model: dwell must be >= 0");
}

double strandPhase(const BraidModelOptions& o, int strand) {
  return double(o.phase) + 2.0 * std::numbers::pi * double(strand) / double(o.strands);
}

}  // namespace

Eigen::Vector3f braidModelPoint(const BraidModelOptions& o, int strand, double t) {
  const double s = t + strandPhase(o, strand);
  const double x = o.dwell > 0.f ? std::tanh(o.dwell * std::sin(s)) / std::tanh(double(o.dwell)) : std::sin(s);
  const double z = o.sense * (std::sin(2.0 * s) + o.offset * std::cos(s)) + o.lift * std::cos(2.0 * s);
  const double y = t * o.period / (2.0 * std::numbers::pi);
  return Eigen::Vector3f(float(o.a * x), float(y), float(o.b * z));
}

Eigen::Vector3f braidModelTangent(const BraidModelOptions& o, int strand, double t) {
  const double s = t + strandPhase(o, strand);
  double dx = std::cos(s);
  if (o.dwell > 0.f) {
    const double th = std::tanh(o.dwell * std::sin(s));
    dx = (1.0 - th * th) * o.dwell * std::cos(s) / std::tanh(double(o.dwell));
  }
  const double dz = o.sense * (2.0 * std::cos(2.0 * s) - o.offset * std::sin(s)) - 2.0 * o.lift * std::sin(2.0 * s);
  const Eigen::Vector3d d(o.a * dx, o.period / (2.0 * std::numbers::pi), o.b * dz);
  return d.normalized().cast<float>();
}

std::vector<Centerline> braidCenterlines(const BraidModelOptions& o) {
  validate(o);
  const int samples = std::max(2, int(std::lround(double(o.periods) * o.samplesPerPeriod)));
  const double t1 = 2.0 * std::numbers::pi * double(o.periods);
  return sampleParametricCenterlines([&o](int i, double t) { return braidModelPoint(o, i, t); }, o.strands, 0.0, t1,
                                     samples);
}

std::vector<Centerline> sampleParametricCenterlines(const ParametricStrand& f, int strands, double t0, double t1,
                                                    int samples) {
  if (!f || strands < 1 || samples < 1 || !std::isfinite(t0) || !std::isfinite(t1) || !(t1 > t0))
    throw std::invalid_argument("parametric braid: need a form, strands >= 1, samples >= 1, t1 > t0");
  std::vector<Centerline> out(static_cast<std::size_t>(strands));
  for (int i = 0; i < strands; ++i) {
    Centerline& c = out[static_cast<std::size_t>(i)];
    c.reserve(static_cast<std::size_t>(samples) + 1);
    for (int k = 0; k <= samples; ++k) {
      const double t = t0 + (t1 - t0) * double(k) / double(samples);
      const Eigen::Vector3f p = f(i, t);
      if (!p.allFinite()) throw std::invalid_argument("parametric braid: non-finite point");
      c.push_back(p);
    }
  }
  return out;
}

}  // namespace hairdig
