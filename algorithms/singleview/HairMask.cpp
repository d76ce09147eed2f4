#include "algorithms/singleview/HairMask.h"

#include "algorithms/scene/CpuRasterizer.h"
#include "model/Error.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <span>

namespace hairdig {

namespace {

std::string maskName(const Photo& m) { return m.path.empty() ? std::string("hair mask") : m.path; }

constexpr std::uint8_t label(TrimapLabel l) { return std::uint8_t(l); }

cv::Mat photoToBgr(const Photo& photo) {
  if (photo.channels != 3 && photo.channels != 4 && photo.channels != 1)
    throwInputError(photo.path.empty() ? std::string("photo") : photo.path, "unsupported channel count for GrabCut");
  cv::Mat img(photo.height, photo.width, photo.channels == 1 ? CV_8UC1 : (photo.channels == 3 ? CV_8UC3 : CV_8UC4),
              const_cast<std::uint8_t*>(photo.pixels.data()));
  cv::Mat bgr;
  if (photo.channels == 1) cv::cvtColor(img, bgr, cv::COLOR_GRAY2BGR);
  else if (photo.channels == 4) cv::cvtColor(img, bgr, cv::COLOR_RGBA2BGR);
  else cv::cvtColor(img, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

cv::Mat ellipse(int r) {
  r = std::max(1, r);
  return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1));
}

// GrabCut on a trimap (GC_* values, modified in place); returns the hair pixels as 0/255. A trimap
// without any background or without any hair has nothing to learn: its hair labels are the answer.
cv::Mat runGrabCut(const Photo& photo, cv::Mat& gc, int iterations) {
  const cv::Mat bgr = photoToBgr(photo);
  const cv::Mat hairLike = (gc == cv::GC_FGD) | (gc == cv::GC_PR_FGD);
  const int hair = cv::countNonZero(hairLike), total = gc.rows * gc.cols;
  const bool anyProbable = cv::countNonZero((gc == cv::GC_PR_FGD) | (gc == cv::GC_PR_BGD)) > 0;
  if (hair > 0 && hair < total && anyProbable) {
    cv::Mat bgModel, fgModel;
    cv::theRNG().state = 0x12345678;
    cv::grabCut(bgr, gc, cv::Rect(), bgModel, fgModel, std::max(1, iterations), cv::GC_INIT_WITH_MASK);
  }
  return ((gc == cv::GC_FGD) | (gc == cv::GC_PR_FGD));
}

// Visible-skin and face-core masks of the standard head, and its depth, from one z-buffer pass.
struct HeadRegions {
  cv::Mat skin, scalp, faceCore;   // 8-bit 0/255
  std::vector<float> depth;        // camera z per pixel (+inf where no head)
};

HeadRegions headRegions(const HeadModel& head, const Camera& camera, const HairMaskOptions& o) {
  const TriangleMesh world = head.worldMesh();
  TriangleBatch batch{world.vertices, world.faces, 0};
  RasterOptions ro;
  ro.attributes = false;
  const RasterBuffer buf = rasterize(camera, std::span<const TriangleBatch>(&batch, 1), {}, ro);
  const auto& lv = head.mesh.vertices;
  const Eigen::Vector3f eye = camera.center().cast<float>();
  std::vector<std::uint8_t> faceKind(head.mesh.faces.size(), 0);   // 1 skin, 2 scalp, 3 face core
  for (std::size_t f = 0; f < head.mesh.faces.size(); ++f) {
    const Eigen::Vector3i& t = head.mesh.faces[f];
    const float w = head.hasScalp() ? (head.scalpWeight[t[0]] + head.scalpWeight[t[1]] + head.scalpWeight[t[2]]) / 3.f : 0.f;
    if (w >= 0.5f) {
      faceKind[f] = 2;
      continue;
    }
    const Eigen::Vector3f c = (lv[t[0]] + lv[t[1]] + lv[t[2]]) / 3.f;
    // Seen from the front only: in a profile the face is grazing and hair may hang in front of it.
    const Eigen::Vector3f& a = world.vertices[t[0]];
    const Eigen::Vector3f n = (world.vertices[t[1]] - a).cross(world.vertices[t[2]] - a).normalized();
    const Eigen::Vector3f toCam = (eye - a).normalized();
    const bool core = c.y() < o.faceCoreTopMm && c.y() > o.faceCoreBottomMm && std::abs(c.x()) < o.faceCoreHalfWidthMm &&
                      c.z() > o.faceCoreFrontMm && n.dot(toCam) > o.faceCoreMinFacing;
    faceKind[f] = core ? 3 : 1;
  }
  HeadRegions r;
  r.skin = cv::Mat::zeros(camera.height, camera.width, CV_8UC1);
  r.scalp = r.skin.clone();
  r.faceCore = r.skin.clone();
  for (int y = 0; y < buf.height; ++y)
    for (int x = 0; x < buf.width; ++x) {
      const std::uint32_t id = buf.id[buf.index(x, y)];
      if (id == RasterBuffer::kEmpty || id >= faceKind.size()) continue;
      const std::uint8_t k = faceKind[id];
      if (k == 2) r.scalp.at<std::uint8_t>(y, x) = 255;
      else r.skin.at<std::uint8_t>(y, x) = 255;
      if (k == 3) r.faceCore.at<std::uint8_t>(y, x) = 255;
    }
  r.depth = buf.depth;
  return r;
}

// H_c's projection, segments with both ends in view (not behind the head by more than 2 mm).
cv::Mat visibleHairProjection(const Hairstyle& hair, const Camera& camera, const std::vector<float>* depth, int radiusPx) {
  cv::Mat m = cv::Mat::zeros(camera.height, camera.width, CV_8UC1);
  auto visible = [&](const Vec3f& p, Eigen::Vector2d& px) {
    double z = 0;
    if (!camera.project(p.cast<double>(), px, &z)) return false;
    if (!depth) return true;
    const int x = int(std::lround(px.x())), y = int(std::lround(px.y()));
    if (x < 0 || y < 0 || x >= camera.width || y >= camera.height) return true;
    const float d = (*depth)[std::size_t(y) * camera.width + x];
    return !(std::isfinite(d) && float(z) > d + 2.f);
  };
  for (std::size_t s = 0; s < hair.strandCount(); ++s) {
    const auto pts = hair.strand(s);
    Eigen::Vector2d a, b;
    bool va = !pts.empty() && visible(pts[0], a);
    for (std::size_t i = 1; i < pts.size(); ++i) {
      const bool vb = visible(pts[i], b);
      if (va && vb)
        cv::line(m, cv::Point(int(std::lround(a.x())), int(std::lround(a.y()))),
                 cv::Point(int(std::lround(b.x())), int(std::lround(b.y()))), cv::Scalar(255), 2);
      a = b;
      va = vb;
    }
  }
  cv::morphologyEx(m, m, cv::MORPH_CLOSE, ellipse(radiusPx));
  return m;
}

void drawStrokes(cv::Mat& gc, const std::vector<Stroke2D>& strokes, float widthPx, std::uint8_t value) {
  const int thick = std::max(1, int(std::lround(widthPx)));
  for (const Stroke2D& s : strokes) {
    if (s.kind != StrokeKind::Guide) continue;
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      const Eigen::Vector2f a = s.points[i], b = s.points[i + 1 < s.points.size() ? i + 1 : i];
      if (!a.allFinite() || !b.allFinite()) continue;
      cv::line(gc, cv::Point(int(std::lround(a.x())), int(std::lround(a.y()))),
               cv::Point(int(std::lround(b.x())), int(std::lround(b.y()))), cv::Scalar(value), thick);
    }
  }
}

// Probable hair (GC_PR_FGD) whose Lab colour is in none of the (dilated) colour bins seen under
// the guide strokes becomes probable background (HairMaskOptions::strokeColourBinSize).
void demoteColoursNoStrokeShows(const cv::Mat& bgr, cv::Mat& gc, const std::vector<Stroke2D>& strokes,
                                const HairMaskOptions& o) {
  if (o.strokeColourBinSize <= 0) return;
  cv::Mat under = cv::Mat::zeros(gc.size(), CV_8UC1);
  drawStrokes(under, strokes, o.strokeWidthPx, 255);
  if (cv::countNonZero(under) < std::max(1, o.minStrokeColourPixels)) return;
  cv::Mat lab;
  cv::cvtColor(bgr, lab, cv::COLOR_BGR2Lab);
  const int size = o.strokeColourBinSize, n = (255 + size) / size, r = std::max(0, o.strokeColourBinRadius);
  auto bin = [&](const cv::Vec3b& c) { return (c[0] / size * n + c[1] / size) * n + c[2] / size; };
  std::vector<int> count(std::size_t(n) * n * n, 0);
  std::vector<std::uint8_t> near(count.size(), 0);
  int total = 0;
  for (int y = 0; y < gc.rows; ++y)
    for (int x = 0; x < gc.cols; ++x)
      if (under.at<std::uint8_t>(y, x)) ++count[std::size_t(bin(lab.at<cv::Vec3b>(y, x)))], ++total;
  const double minCount = std::max(1.0, double(o.strokeColourMinShare) * total);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int c = 0; c < n; ++c) {
        if (count[std::size_t((a * n + b) * n + c)] < minCount) continue;
        for (int da = std::max(0, a - r); da <= std::min(n - 1, a + r); ++da)
          for (int db = std::max(0, b - r); db <= std::min(n - 1, b + r); ++db)
            for (int dc = std::max(0, c - r); dc <= std::min(n - 1, c + r); ++dc) near[std::size_t((da * n + db) * n + dc)] = 1;
      }
  for (int y = 0; y < gc.rows; ++y)
    for (int x = 0; x < gc.cols; ++x) {
      std::uint8_t& g = gc.at<std::uint8_t>(y, x);
      if (g == label(TrimapLabel::ProbableHair) && !near[std::size_t(bin(lab.at<cv::Vec3b>(y, x)))])
        g = label(TrimapLabel::ProbableBackground);
    }
}

}  // namespace

double maskCoverage(const Photo& mask) {
  if (mask.empty()) return 0;
  std::size_t n = 0;
  for (int y = 0; y < mask.height; ++y)
    for (int x = 0; x < mask.width; ++x) n += mask.row(y)[x * mask.channels] != 0;
  return double(n) / (double(mask.width) * mask.height);
}

double maskIoU(const Photo& a, const Photo& b) {
  if (a.width != b.width || a.height != b.height) throw InputError("masks of different sizes");
  std::size_t inter = 0, uni = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const bool p = a.row(y)[x * a.channels] != 0, q = b.row(y)[x * b.channels] != 0;
      inter += p && q;
      uni += p || q;
    }
  return uni ? double(inter) / double(uni) : 0.0;
}

Photo normalizeHairMask(const Photo& mask, int width, int height) {
  const std::string name = maskName(mask);
  if (mask.empty()) throwInputError(name, "the hair mask is empty");
  if (mask.width != width || mask.height != height)
    throwInputError(name, "the mask is " + std::to_string(mask.width) + "x" + std::to_string(mask.height) +
                              " but the photo is " + std::to_string(width) + "x" + std::to_string(height));
  Photo out = Photo::blank(width, height, 1, 0);
  out.path = mask.path;
  std::size_t on = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const bool hair = mask.row(y)[x * mask.channels] > 127;
      out.row(y)[x] = hair ? 255 : 0;
      on += hair;
    }
  if (on == 0) throwInputError(name, "the hair mask is empty (no pixel marked as hair)");
  return out;
}

Photo refineHairMask(const Photo& photo, const Photo& rough, const HairMaskOptions& o) {
  Photo m = normalizeHairMask(rough, photo.width, photo.height);
  cv::Mat roughMat(m.height, m.width, CV_8UC1, m.pixels.data());
  const cv::Mat kernel = ellipse(o.bandPx);
  cv::Mat inner, outer;
  cv::erode(roughMat, inner, kernel);
  cv::dilate(roughMat, outer, kernel);
  cv::Mat gc(m.height, m.width, CV_8UC1, cv::Scalar(cv::GC_BGD));
  gc.setTo(cv::GC_PR_BGD, outer);
  gc.setTo(cv::GC_PR_FGD, roughMat);
  gc.setTo(cv::GC_FGD, inner);
  const cv::Mat hair = runGrabCut(photo, gc, o.iterations);
  Photo out = Photo::blank(photo.width, photo.height, 1, 0);
  std::memcpy(out.pixels.data(), hair.data, out.pixels.size());
  if (maskCoverage(out) == 0) throwInputError(maskName(rough), "GrabCut found no hair inside the rough mask");
  return out;
}

Photo hairTrimap(int width, int height, const HairMaskPriors& p, const HairMaskOptions& o) {
  cv::Mat probable = cv::Mat::zeros(height, width, CV_8UC1);
  std::optional<HeadRegions> head;
  if (p.camera && p.head && !p.head->mesh.empty()) {
    if (p.camera->width != width || p.camera->height != height)
      throw InputError("hair mask: the camera's image is " + std::to_string(p.camera->width) + "x" +
                       std::to_string(p.camera->height) + " but the photo is " + std::to_string(width) + "x" +
                       std::to_string(height));
    head = headRegions(*p.head, *p.camera, o);
  }
  if (p.roughMask) {
    const Photo m = normalizeHairMask(*p.roughMask, width, height);
    cv::Mat(height, width, CV_8UC1, const_cast<std::uint8_t*>(m.pixels.data())).copyTo(probable);
  } else if (p.hair && p.camera) {
    probable |= visibleHairProjection(*p.hair, *p.camera, head ? &head->depth : nullptr, o.hairSplatPx);
    if (head) probable |= head->scalp;
  }
  cv::Mat gc(height, width, CV_8UC1, cv::Scalar(label(TrimapLabel::Background)));
  cv::Mat outer;
  cv::dilate(probable, outer, ellipse(o.bandPx));
  gc.setTo(label(TrimapLabel::ProbableBackground), outer);
  gc.setTo(label(TrimapLabel::ProbableHair), probable);
  if (p.roughMask) {
    // The rough mask's interior is definite hair, except where the standard head shows skin (a
    // quick rough mask around the head covers the forehead and temples too).
    cv::Mat inner;
    cv::erode(probable, inner, ellipse(o.bandPx));
    if (head) inner &= ~head->skin;
    gc.setTo(label(TrimapLabel::Hair), inner);
  }
  if (head) {
    // Skin of the standard head: probable background even where H_c projects over it (an H_c
    // larger than the photo's hair covers shoulders and cheeks) unless the rough mask says
    // probable hair.
    cv::Mat skin = head->skin.clone();
    if (p.roughMask) skin &= ~probable;
    gc.setTo(label(TrimapLabel::ProbableBackground), skin);
    gc.setTo(label(TrimapLabel::Background), head->faceCore);
  }
  if (p.faceBox && p.eyes.size() >= 2) {
    const Eigen::Vector4i& f = *p.faceBox;
    const double eyeY = 0.5 * (p.eyes[0].y() + p.eyes[1].y());
    const int y0 = int(std::lround(eyeY)), y1 = f[1] + f[3];
    const int x0 = f[0] + f[2] * 15 / 100, x1 = f[0] + f[2] * 85 / 100;
    const cv::Rect r = cv::Rect(x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)) & cv::Rect(0, 0, width, height);
    if (r.area() > 0) gc(r).setTo(label(TrimapLabel::Background));
  }
  if (p.eyes.size() >= 2) {
    const double r = o.eyeRadiusFraction * (p.eyes[0] - p.eyes[1]).norm();
    for (const auto& e : p.eyes)
      cv::circle(gc, cv::Point(int(std::lround(e.x())), int(std::lround(e.y()))), std::max(1, int(std::lround(r))),
                 cv::Scalar(label(TrimapLabel::Background)), cv::FILLED);
  }
  drawStrokes(gc, p.strokes, o.strokeWidthPx, label(TrimapLabel::Hair));
  Photo out = Photo::blank(width, height, 1, 0);
  std::memcpy(out.pixels.data(), gc.data, out.pixels.size());
  return out;
}

Photo automaticHairMask(const Photo& photo, const HairMaskPriors& p, const HairMaskOptions& o, Photo* trimapOut) {
  const std::string name = photo.path.empty() ? std::string("photo") : photo.path;
  if (photo.empty() || photo.width <= 0 || photo.height <= 0) throwInputError(name, "the photo is empty");
  Photo trimap = hairTrimap(photo.width, photo.height, p, o);
  cv::Mat gc(photo.height, photo.width, CV_8UC1, trimap.pixels.data());
  if (!p.roughMask) demoteColoursNoStrokeShows(photoToBgr(photo), gc, p.strokes, o);
  gc = gc.clone();
  if (cv::countNonZero((gc == label(TrimapLabel::Hair)) | (gc == label(TrimapLabel::ProbableHair))) == 0)
    throwInputError(name, "no probable hair for the automatic hair mask: neither the hairstyle nor the head's scalp "
                          "projects into the photo (check the camera) and no stroke marks hair");
  cv::Mat hair = runGrabCut(photo, gc, o.iterations);
  // Keep the hair regions connected to a stroke (or the large ones without strokes).
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(hair, labels, stats, centroids, 8, CV_32S);
  std::vector<std::uint8_t> keep(std::size_t(std::max(n, 1)), 0);
  cv::Mat strokeMask = cv::Mat::zeros(photo.height, photo.width, CV_8UC1);
  drawStrokes(strokeMask, p.strokes, o.strokeWidthPx, 255);
  bool anyStroke = false;
  for (int y = 0; y < photo.height; ++y)
    for (int x = 0; x < photo.width; ++x)
      if (strokeMask.at<std::uint8_t>(y, x)) {
        const int l = labels.at<int>(y, x);
        if (l > 0) keep[std::size_t(l)] = 1, anyStroke = true;
      }
  if (!anyStroke) {
    int largest = 0;
    for (int l = 1; l < n; ++l) largest = std::max(largest, stats.at<int>(l, cv::CC_STAT_AREA));
    for (int l = 1; l < n; ++l) keep[std::size_t(l)] = stats.at<int>(l, cv::CC_STAT_AREA) * 50 >= largest;
  }
  Photo out = Photo::blank(photo.width, photo.height, 1, 0);
  std::size_t on = 0;
  for (int y = 0; y < photo.height; ++y)
    for (int x = 0; x < photo.width; ++x) {
      const bool h = keep[std::size_t(labels.at<int>(y, x))] != 0;
      out.row(y)[x] = h ? 255 : 0;
      on += h;
    }
  if (on == 0) throwInputError(name, "the automatic hair mask is empty (GrabCut found no hair; give --mask or --rough-mask)");
  if (trimapOut) *trimapOut = std::move(trimap);
  return out;
}

}  // namespace hairdig
