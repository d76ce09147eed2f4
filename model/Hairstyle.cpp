#include "model/Hairstyle.h"

#include <algorithm>
#include <stdexcept>

namespace hairdig {

void Hairstyle::addStrand(std::span<const Vec3f> pts, std::span<const float> thickness,
                          std::span<const Vec3f> colors) {
  const bool first = empty() && points_.empty();
  if (first) {
    // The first strand decides which attributes the style carries.
    if (!thickness.empty() && thickness.size() != pts.size())
      throw std::invalid_argument("addStrand: thickness size differs from point count");
    if (!colors.empty() && colors.size() != pts.size())
      throw std::invalid_argument("addStrand: colour size differs from point count");
  } else {
    if (hasThickness() != !thickness.empty() || hasColors() != !colors.empty())
      throw std::invalid_argument("addStrand: attributes differ from the style's");
    if ((!thickness.empty() && thickness.size() != pts.size()) ||
        (!colors.empty() && colors.size() != pts.size()))
      throw std::invalid_argument("addStrand: attribute size differs from point count");
  }
  points_.insert(points_.end(), pts.begin(), pts.end());
  thickness_.insert(thickness_.end(), thickness.begin(), thickness.end());
  colors_.insert(colors_.end(), colors.begin(), colors.end());
  offsets_.push_back(static_cast<std::uint32_t>(points_.size()));
}

void Hairstyle::reserve(std::size_t strands, std::size_t points) {
  offsets_.reserve(strands + 1);
  points_.reserve(points);
}

void Hairstyle::clear() {
  points_.clear();
  offsets_.assign(1, 0);
  thickness_.clear();
  colors_.clear();
}

void Hairstyle::assign(std::vector<Vec3f> points, std::vector<std::uint32_t> offsets) {
  if (offsets.empty() || offsets.front() != 0 || offsets.back() != points.size())
    throw std::invalid_argument("Hairstyle::assign: offsets must start at 0 and end at points.size()");
  for (std::size_t i = 1; i < offsets.size(); ++i)
    if (offsets[i] < offsets[i - 1]) throw std::invalid_argument("Hairstyle::assign: offsets decrease");
  points_ = std::move(points);
  offsets_ = std::move(offsets);
  thickness_.clear();
  colors_.clear();
}

float Hairstyle::strandLength(std::size_t i) const {
  float len = 0;
  for (std::size_t k = strandBegin(i) + 1; k < strandEnd(i); ++k) len += (points_[k] - points_[k - 1]).norm();
  return len;
}

bool Hairstyle::bounds(Vec3f& lo, Vec3f& hi) const {
  if (points_.empty()) return false;
  lo = hi = points_.front();
  for (const auto& p : points_) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return true;
}

void Hairstyle::transform(float scale, const Vec3f& translation) {
  for (auto& p : points_) p = scale * p + translation;
  for (auto& t : thickness_) t *= scale;
}

std::vector<Vec3f> resamplePolyline(std::span<const Vec3f> pts, std::size_t n) {
  if (pts.size() < 2 || n < 2) throw std::invalid_argument("resamplePolyline: need >= 2 points");
  std::vector<float> cum(pts.size(), 0.f);
  for (std::size_t k = 1; k < pts.size(); ++k) cum[k] = cum[k - 1] + (pts[k] - pts[k - 1]).norm();
  const float total = cum.back();
  std::vector<Vec3f> out(n);
  if (total <= 0) {
    std::fill(out.begin(), out.end(), pts.front());
    return out;
  }
  std::size_t seg = 1;
  for (std::size_t j = 0; j < n; ++j) {
    const float s = total * static_cast<float>(j) / static_cast<float>(n - 1);
    while (seg + 1 < pts.size() && cum[seg] < s) ++seg;
    const float a = cum[seg - 1], b = cum[seg];
    const float t = b > a ? std::clamp((s - a) / (b - a), 0.f, 1.f) : 0.f;
    out[j] = (1 - t) * pts[seg - 1] + t * pts[seg];
  }
  out.back() = pts.back();
  return out;
}

void Hairstyle::resample(std::size_t n) {
  Hairstyle out;
  out.reserve(strandCount(), strandCount() * n);
  for (std::size_t i = 0; i < strandCount(); ++i) {
    auto s = strand(i);
    if (s.size() < 2) {
      out.addStrand(s);
    } else {
      auto r = resamplePolyline(s, n);
      out.addStrand(r);
    }
  }
  // Per-point attributes cannot be carried through arc-length resampling reliably; drop them.
  *this = std::move(out);
}

Hairstyle Hairstyle::subset(std::span<const std::size_t> idx) const {
  Hairstyle out;
  for (std::size_t i : idx) {
    if (i >= strandCount()) throw std::out_of_range("Hairstyle::subset: strand index out of range");
    std::span<const float> th;
    std::span<const Vec3f> co;
    if (hasThickness()) th = {thickness_.data() + strandBegin(i), strandSize(i)};
    if (hasColors()) co = {colors_.data() + strandBegin(i), strandSize(i)};
    out.addStrand(strand(i), th, co);
  }
  return out;
}

void Hairstyle::checkInvariants() const {
  if (offsets_.empty() || offsets_.front() != 0 || offsets_.back() != points_.size())
    throw std::logic_error("Hairstyle: offsets inconsistent with points");
  for (std::size_t i = 1; i < offsets_.size(); ++i)
    if (offsets_[i] < offsets_[i - 1]) throw std::logic_error("Hairstyle: offsets decrease");
  if (!thickness_.empty() && thickness_.size() != points_.size())
    throw std::logic_error("Hairstyle: thickness size mismatch");
  if (!colors_.empty() && colors_.size() != points_.size())
    throw std::logic_error("Hairstyle: colour size mismatch");
}

}  // namespace hairdig
