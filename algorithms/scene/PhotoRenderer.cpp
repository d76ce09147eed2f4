#include "algorithms/scene/PhotoRenderer.h"

#include "algorithms/common/Random.h"
#include "algorithms/scene/CaptureRig.h"
#include "algorithms/scene/CpuRasterizer.h"
#include "algorithms/scene/HairShading.h"
#include "model/Error.h"

#include <opencv2/imgproc.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace hairdig {

namespace {

constexpr std::uint32_t kHairBase = 0x80000000u;
constexpr float kPi = 3.14159265358979f;

Eigen::Vector3f toLinear(const Eigen::Vector3f& c) {
  return {srgbToLinear(c.x()), srgbToLinear(c.y()), srgbToLinear(c.z())};
}

Eigen::Vector3f anyNormalTo(const Eigen::Vector3f& t) {
  const Eigen::Vector3f a = std::abs(t.x()) < 0.9f ? Eigen::Vector3f::UnitX() : Eigen::Vector3f::UnitY();
  return t.cross(a).normalized();
}

// Gentle highlight shoulder so bright speculars do not clip hard.
float toneMap(float x) {
  if (x <= 0.8f) return std::max(0.f, x);
  return 0.8f + 0.2f * (1.f - std::exp(-(x - 0.8f) / 0.2f));
}

void validate(const PhotoRenderOptions& o) {
  const std::string w = "photo options";
  if (o.supersample < 1 || o.supersample > 4) throwInputError(w, "supersample must be in 1..4");
  if (o.camera.width < 1 || o.camera.height < 1 || o.camera.width > 8192 || o.camera.height > 8192)
    throwInputError(w, "camera image size must be in 1..8192 pixels");
  for (const auto* c : {&o.hairColor, &o.skinColor, &o.backgroundColor})
    if (!c->allFinite() || c->minCoeff() < 0 || c->maxCoeff() > 1) throwInputError(w, "colours must be in [0, 1]");
  for (const auto* l : {&o.keyLight, &o.fillLight, &o.rimLight})
    if (!l->allFinite() || l->norm() < 1e-6f) throwInputError(w, "light directions must be non-zero");
  if (!(o.strandWidthPx > 0) || !(o.strandWidthMm >= 0)) throwInputError(w, "strand width must be > 0");
  if (!(o.shadowDepthMm > 0) || !(o.shadowVoxelMm > 0.1f)) throwInputError(w, "shadow depth and voxel must be > 0");
  if (o.maskClosingPx < 0 || o.maskClosingPx > 32) throwInputError(w, "maskClosingPx must be in 0..32");
}

}  // namespace

PhotoRenderOptions::PhotoRenderOptions() : camera(viewCamera("front", 1024, 1024)) {}

RenderedPhoto renderPhoto(const Hairstyle& hair, const HeadModel& head, const PhotoRenderOptions& o,
                          Progress& progress) {
  validate(o);
  for (std::size_t i = 0; i < hair.pointCount(); ++i)
    if (!hair.points()[i].allFinite()) throwInputError("hairstyle", "point " + std::to_string(i) + " is not finite");
  TriangleMesh mesh = head.worldMesh();
  mesh.checkInvariants();
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    if (!mesh.vertices[i].allFinite()) throwInputError("head mesh", "vertex " + std::to_string(i) + " is not finite");
  if (mesh.normals.size() != mesh.vertices.size()) mesh.computeVertexNormals();

  const Camera& cam = o.camera;
  const int S = o.supersample;
  const Eigen::Vector3f eye = cam.center().cast<float>();
  // View space (x right, y up, z toward the viewer) -> world.
  const Eigen::Matrix3f Rt = cam.R.transpose().cast<float>();
  auto viewToWorld = [&](const Eigen::Vector3f& v) {
    return Eigen::Vector3f(Rt * Eigen::Vector3f(v.x(), -v.y(), -v.z())).normalized();
  };
  const Eigen::Vector3f Lkey = viewToWorld(o.keyLight), Lfill = viewToWorld(o.fillLight), Lrim = viewToWorld(o.rimLight);
  const Eigen::Vector3f hairLin = toLinear(o.hairColor), skinLin = toLinear(o.skinColor), bgLin = toLinear(o.backgroundColor);

  // ---- per-point hair attributes
  progress.report(0.0, "preparing strands");
  const auto& pts = hair.points();
  const std::size_t np = pts.size(), ns = hair.strandCount();
  std::vector<std::uint32_t> strandOf(np, 0);
  std::vector<Eigen::Vector3f> tangent(np, Eigen::Vector3f::UnitY());
  std::vector<float> arcFrac(np, 0.f);
  std::vector<Eigen::Vector3f> strandColor(ns);
  std::vector<Eigen::Vector2f> strandShift(ns);
  tbb::parallel_for(std::size_t(0), ns, [&](std::size_t i) {
    const std::size_t b = hair.strandBegin(i), e = hair.strandEnd(i);
    float acc = 0;
    for (std::size_t k = b; k < e; ++k) {
      strandOf[k] = static_cast<std::uint32_t>(i);
      const std::size_t k0 = k > b ? k - 1 : k, k1 = k + 1 < e ? k + 1 : k;
      const Eigen::Vector3f d = pts[k1] - pts[k0];
      if (d.norm() > 1e-9f) tangent[k] = d.normalized();
      if (k > b) acc += (pts[k] - pts[k - 1]).norm();
      arcFrac[k] = acc;
    }
    for (std::size_t k = b; k < e; ++k) arcFrac[k] = acc > 0 ? arcFrac[k] / acc : 0.f;
    Rng rng = itemRng(o.seed, i);
    const float bright = std::exp(gaussian(rng, o.colorVariation));
    const float warm = gaussian(rng, 0.5f * o.colorVariation);
    strandColor[i] = (hairLin * bright).cwiseProduct(Eigen::Vector3f(1 + warm, 1, 1 - warm)).cwiseMax(0.f);
    strandShift[i] = Eigen::Vector2f(gaussian(rng, 0.03f), gaussian(rng, 0.04f));
  });
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
  if (ns > 0) {
    Eigen::Vector3f lo = hair.root(0), hi = lo;
    for (std::size_t i = 0; i < ns; ++i) {
      lo = lo.cwiseMin(hair.root(i));
      hi = hi.cwiseMax(hair.root(i));
    }
    centre = 0.5f * (lo + hi);
    centre.y() = lo.y();
  } else if (!mesh.vertices.empty()) {
    for (const auto& v : mesh.vertices) centre += v;
    centre /= static_cast<float>(mesh.vertices.size());
  }

  // ---- shadows: hair density (transmittance, occlusion) and a head shadow map for the key light
  progress.checkCancelled();
  progress.report(0.1, "computing hair shadows");
  const ScalarGrid density = hairDensityGrid(hair, o.shadowVoxelMm);
  const ScalarGrid aoDensity = boxBlurred(density, 1, 1);
  const float sigma = 1.f / (o.shadowDepthMm * referenceDensity(density));
  const float aoScale = o.aoStrength / referenceDensity(aoDensity);
  const std::span<const Eigen::Vector3f> lookups[2] = {pts, mesh.vertices};
  const ScalarGrid keyThroughHair = lightTransmittance(density, Lkey, sigma, o.shadowMarchMm, 1, lookups);
  auto keyTransmittance = [&](const Eigen::Vector3f& p) {
    return keyThroughHair.size() ? std::clamp(keyThroughHair.sample(p), 0.f, 1.f) : 1.f;
  };
  auto occlusion = [&](const Eigen::Vector3f& p, float scale) {
    return aoDensity.size() ? std::exp(-scale * std::max(0.f, aoDensity.sample(p))) : 1.f;
  };

  Eigen::Vector3f slo = centre, shi = centre;
  for (const auto& p : pts) {
    slo = slo.cwiseMin(p);
    shi = shi.cwiseMax(p);
  }
  for (const auto& v : mesh.vertices) {
    slo = slo.cwiseMin(v);
    shi = shi.cwiseMax(v);
  }
  const Eigen::Vector3f sceneCentre = 0.5f * (slo + shi);
  const float sceneRadius = std::max(1.f, 0.5f * (shi - slo).norm());
  const double lightDist = 4.0 * sceneRadius + 500.0;
  const Camera lightCam = Camera::lookAt((sceneCentre + Lkey * static_cast<float>(lightDist)).cast<double>(),
                                         sceneCentre.cast<double>(), std::abs(Lkey.y()) > 0.95f ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY(),
                                         2.0 * std::asin(std::min(0.99, 1.02 * sceneRadius / lightDist)) * 180.0 / kPi, 1024, 1024);
  RasterBuffer shadowMap;
  {
    const TriangleBatch tri{mesh.vertices, mesh.faces, 0};
    RasterOptions ro;
    ro.attributes = false;
    shadowMap = rasterize(lightCam, std::span(&tri, 1), {}, ro);
  }
  const float shadowTexel = static_cast<float>(2.0 * lightDist * std::tan(0.5 * 2.0 * std::asin(std::min(0.99, 1.02 * sceneRadius / lightDist))) / 1024.0);
  auto headVisibility = [&](const Eigen::Vector3f& p) {
    Eigen::Vector2d px;
    double z;
    if (!lightCam.project(p.cast<double>(), px, &z)) return 1.f;
    const int x0 = static_cast<int>(std::lround(px.x())), y0 = static_cast<int>(std::lround(px.y()));
    const float bias = 2.f + 2.f * shadowTexel;
    int lit = 0, n = 0;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int x = x0 + dx, y = y0 + dy;
        ++n;
        if (x < 0 || y < 0 || x >= shadowMap.width || y >= shadowMap.height) {
          ++lit;
          continue;
        }
        if (static_cast<float>(z) <= shadowMap.depth[shadowMap.index(x, y)] + bias) ++lit;
      }
    return static_cast<float>(lit) / n;
  };

  // Per-vertex key-light transmittance through hair (x head shadow for strands) and occlusion.
  // The hair surface normal is the outward gradient of the smoothed density (a volume normal),
  // blended with the direction away from the head centre where the gradient is weak.
  std::vector<float> hairKey(np), hairAo(np), skinKey(mesh.vertices.size()), skinAo(mesh.vertices.size());
  std::vector<Eigen::Vector3f> hairNormal(np);
  const float gradStep = aoDensity.size() ? aoDensity.voxelSize() : 1.f;
  const float gradRef = referenceDensity(aoDensity) / (4.f * gradStep);
  tbb::parallel_for(std::size_t(0), np, [&](std::size_t k) {
    const Eigen::Vector3f& p = pts[k];
    hairKey[k] = keyTransmittance(p) * headVisibility(p);
    hairAo[k] = occlusion(p, aoScale);
    Eigen::Vector3f radial = p - centre;
    radial = radial.norm() > 1e-6f ? radial.normalized() : Eigen::Vector3f::UnitY();
    Eigen::Vector3f n = radial;
    if (aoDensity.size()) {
      Eigen::Vector3f g;
      for (int a = 0; a < 3; ++a) {
        const Eigen::Vector3f e = Eigen::Vector3f::Unit(a) * gradStep;
        g[a] = (aoDensity.sample(p - e) - aoDensity.sample(p + e)) / (2 * gradStep);
      }
      const float w = std::clamp(g.norm() / gradRef, 0.f, 1.f);
      if (g.norm() > 1e-12f) n = (w * g.normalized() + (1 - w) * radial).normalized();
    }
    const Eigen::Vector3f& T = tangent[k];
    n -= n.dot(T) * T;
    hairNormal[k] = n.norm() > 1e-6f ? n.normalized() : anyNormalTo(T);
  });
  // Cavity occlusion of the skin (eye sockets, nostrils, lips, ears): how far the one-ring
  // centroid lies above the vertex along its normal relative to the ring size, smoothed twice over
  // the ring so the tessellation does not show.
  const std::size_t nv = mesh.vertices.size();
  std::vector<Eigen::Vector3f> ringSum(nv, Eigen::Vector3f::Zero());
  std::vector<float> ringCount(nv, 0.f), cavity(nv, 0.f), smoothed(nv, 0.f);
  for (const auto& f : mesh.faces)
    for (int k = 0; k < 3; ++k) {
      ringSum[f[k]] += mesh.vertices[f[(k + 1) % 3]] + mesh.vertices[f[(k + 2) % 3]];
      ringCount[f[k]] += 2.f;
    }
  tbb::parallel_for(std::size_t(0), nv, [&](std::size_t v) {
    if (ringCount[v] == 0) return;
    const Eigen::Vector3f d = ringSum[v] / ringCount[v] - mesh.vertices[v];
    const float along = d.dot(mesh.normals[v]);
    cavity[v] = std::max(0.f, along / ((d - along * mesh.normals[v]).norm() + 0.5f));
  });
  for (int pass = 0; pass < 2; ++pass) {
    std::fill(smoothed.begin(), smoothed.end(), 0.f);
    for (const auto& f : mesh.faces)
      for (int k = 0; k < 3; ++k) smoothed[f[k]] += cavity[f[(k + 1) % 3]] + cavity[f[(k + 2) % 3]];
    for (std::size_t v = 0; v < nv; ++v)
      if (ringCount[v] > 0) cavity[v] = 0.5f * cavity[v] + 0.5f * smoothed[v] / ringCount[v];
  }
  tbb::parallel_for(std::size_t(0), nv, [&](std::size_t v) {
    const Eigen::Vector3f& p = mesh.vertices[v];
    skinKey[v] = keyTransmittance(p);
    skinAo[v] = std::clamp(1.f - o.cavityStrength * cavity[v], 0.35f, 1.f) *
                occlusion(p + 2.5f * mesh.normals[v], 1.3f * aoScale);
  });

  // ---- G-buffer
  progress.checkCancelled();
  progress.report(0.35, "rasterising strands");
  RasterBuffer gb;
  {
    const TriangleBatch tri{mesh.vertices, mesh.faces, 0};
    const SegmentBatch seg{pts, hair.offsets(), o.strandWidthMm, o.strandWidthPx * S, kHairBase};
    RasterOptions ro;
    ro.supersample = S;
    gb = rasterize(cam, std::span(&tri, 1), np > 1 ? std::span(&seg, 1) : std::span<const SegmentBatch>(), ro);
  }

  // Screen direction of every segment (output image coordinates, y down).
  std::vector<Eigen::Vector2f> screen(np, Eigen::Vector2f::Zero());
  {
    const Eigen::Matrix3f R = cam.R.cast<float>();
    const Eigen::Vector3f t = cam.t.cast<float>();
    tbb::parallel_for(std::size_t(0), np, [&](std::size_t k) {
      const Eigen::Vector3f c = R * pts[k] + t;
      const float z = std::max(c.z(), 1e-3f);
      screen[k] = Eigen::Vector2f(static_cast<float>(cam.fx) * c.x() / z, static_cast<float>(cam.fy) * c.y() / z);
    });
  }

  // ---- shading, sample by sample (linear RGB)
  progress.checkCancelled();
  progress.report(0.55, "shading");
  const int W = gb.width, H = gb.height;
  std::vector<Eigen::Vector3f> rgb(static_cast<std::size_t>(W) * H);
  const Eigen::Vector3f white(1.f, 0.94f, 0.86f);   // the primary highlight, slightly warm
  tbb::parallel_for(0, H, [&](int y) {
    for (int x = 0; x < W; ++x) {
      const std::size_t i = gb.index(x, y);
      const std::uint32_t id = gb.id[i];
      Eigen::Vector3f c;
      if (id == RasterBuffer::kEmpty) {
        const float fy = (y + 0.5f) / H, dx = (x + 0.5f) / W - 0.5f, dy = fy - 0.45f;
        c = bgLin * ((1.06f - 0.14f * fy) * (1.f - 0.35f * (dx * dx + dy * dy)));
      } else if (id < kHairBase) {
        const Eigen::Vector3i& f = mesh.faces[id];
        const float u = gb.uv[i].x(), v = gb.uv[i].y(), w0 = 1.f - u - v;
        const Eigen::Vector3f p = w0 * mesh.vertices[f[0]] + u * mesh.vertices[f[1]] + v * mesh.vertices[f[2]];
        Eigen::Vector3f n = (w0 * mesh.normals[f[0]] + u * mesh.normals[f[1]] + v * mesh.normals[f[2]]).normalized();
        const Eigen::Vector3f V = (eye - p).normalized();
        if (n.dot(V) < 0) n = (n - 1.05f * n.dot(V) * V).normalized();
        // Normal-offset shadow lookup (no acne on the lit side), faded out on the terminator.
        const float keyVis = headVisibility(p + (1.5f * shadowTexel + 1.f) * n) *
                             (w0 * skinKey[f[0]] + u * skinKey[f[1]] + v * skinKey[f[2]]);
        const float ao = w0 * skinAo[f[0]] + u * skinAo[f[1]] + v * skinAo[f[2]];
        const float dKey = std::max(0.f, (n.dot(Lkey) + 0.3f) / 1.3f);
        const float dFill = std::max(0.f, (n.dot(Lfill) + 0.4f) / 1.4f);
        const float dRim = std::max(0.f, n.dot(Lrim));
        const float sky = 0.65f + 0.35f * n.y();
        const Eigen::Vector3f Hk = (Lkey + V).normalized();
        const float spec = 0.05f * std::pow(std::max(0.f, n.dot(Hk)), 40.f) * keyVis;
        // Shadowed skin keeps a warmer, more saturated tone (a cheap subsurface look).
        const Eigen::Vector3f warmShadow = skinLin.cwiseProduct(Eigen::Vector3f(1.f, 0.9f, 0.85f));
        c = skinLin * (0.85f * o.keyIntensity * dKey * keyVis) + warmShadow * (o.fillIntensity * dFill * ao) +
            skinLin * (0.5f * o.rimIntensity * dRim * ao) + warmShadow * (o.ambient * 1.6f * sky * ao) +
            Eigen::Vector3f::Constant(spec * o.keyIntensity);
      } else {
        const std::uint32_t k = id - kHairBase;
        const std::uint32_t s = strandOf[k];
        const float t = gb.uv[i].x();
        const Eigen::Vector3f p = (1 - t) * pts[k] + t * pts[k + 1];
        const Eigen::Vector3f T = ((1 - t) * tangent[k] + t * tangent[k + 1]).normalized();
        const Eigen::Vector3f V = (eye - p).normalized();
        Eigen::Vector3f N = (1 - t) * hairNormal[k] + t * hairNormal[k + 1];
        N -= N.dot(T) * T;
        N = N.norm() > 1e-6f ? N.normalized() : V;
        // Round the ribbon across its width so strands read as thin cylinders.
        const float across = gb.uv[i].y();
        const Eigen::Vector3f side = T.cross(V).normalized();
        const Eigen::Vector3f Nc = (N + 0.6f * across * side).normalized();
        const float keyVis = (1 - t) * hairKey[k] + t * hairKey[k + 1];
        const float ao = (1 - t) * hairAo[k] + t * hairAo[k + 1];
        const float arc = (1 - t) * arcFrac[k] + t * arcFrac[k + 1];
        const Eigen::Vector3f base = strandColor[s] * (0.9f + 0.22f * arc);
        const Eigen::Vector3f specTint = base.cwiseSqrt().cwiseProduct(Eigen::Vector3f(1.f, 0.9f, 0.75f));
        const float s1 = o.primaryShift + strandShift[s].x(), s2 = o.secondaryShift + strandShift[s].y();
        const std::uint64_t cell = splitmix64(o.seed ^ splitmix64((static_cast<std::uint64_t>(s) << 12) +
                                                                  static_cast<std::uint64_t>(arc * 40.f)));
        const float sparkle = 0.55f + 0.9f * static_cast<float>(cell >> 40) / static_cast<float>(1ull << 24);
        auto light = [&](const Eigen::Vector3f& L, float intensity, float vis) {
          const StrandLighting sl =
              hairKajiyaKay(T, Nc, V, L, s1, o.primaryExponent, s2, o.secondaryExponent);
          return Eigen::Vector3f(intensity * vis *
                                 (base * sl.diffuse + white * (o.primaryStrength * sl.primary) +
                                  specTint * (o.secondaryStrength * sparkle * sl.secondary)));
        };
        c = light(Lkey, o.keyIntensity, keyVis) + light(Lfill, o.fillIntensity, ao) +
            light(Lrim, o.rimIntensity, std::sqrt(ao) * std::sqrt(std::max(keyVis, 0.2f))) +
            base * (o.ambient * ao * (0.7f + 0.3f * N.y()));
      }
      rgb[i] = c;
    }
  });

  // ---- downsample (box filter = supersampling anti-aliasing), mask, orientation
  progress.checkCancelled();
  progress.report(0.85, "filtering");
  RenderedPhoto out;
  out.camera = cam;
  const int w = cam.width, h = cam.height;
  out.image = Photo::blank(w, h, 3);
  out.hairMask = Photo::blank(w, h, 1);
  out.orientation = OrientationMap(w, h);
  cv::Mat rawMask(h, w, CV_8U, cv::Scalar(0));
  cv::Mat orientC(h, w, CV_32F, cv::Scalar(0)), orientS(h, w, CV_32F, cv::Scalar(0));
  tbb::parallel_for(0, h, [&](int y) {
    for (int x = 0; x < w; ++x) {
      Eigen::Vector3f sum = Eigen::Vector3f::Zero();
      int hairSamples = 0;
      float oc = 0, os = 0;
      for (int sy = 0; sy < S; ++sy)
        for (int sx = 0; sx < S; ++sx) {
          const std::size_t i = gb.index(x * S + sx, y * S + sy);
          sum += rgb[i];
          const std::uint32_t id = gb.id[i];
          if (id != RasterBuffer::kEmpty && id >= kHairBase) {
            ++hairSamples;
            const std::uint32_t k = id - kHairBase;
            const Eigen::Vector2f d = screen[k + 1] - screen[k];
            const float a = std::atan2(d.y(), d.x());
            oc += std::cos(2 * a);
            os += std::sin(2 * a);
          }
        }
      sum /= static_cast<float>(S * S);
      std::uint8_t* px = out.image.row(y) + 3 * x;
      for (int ch = 0; ch < 3; ++ch)
        px[ch] = static_cast<std::uint8_t>(std::lround(255.f * linearToSrgb(toneMap(sum[ch]))));
      if (2 * hairSamples >= S * S) rawMask.at<std::uint8_t>(y, x) = 255;
      orientC.at<float>(y, x) = oc;
      orientS.at<float>(y, x) = os;
    }
  });
  cv::Mat mask = rawMask;
  if (o.maskClosingPx > 0) {
    const int r = o.maskClosingPx;
    cv::morphologyEx(rawMask, mask, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1)));
  }
  cv::Mat blurC, blurS;
  cv::boxFilter(orientC, blurC, -1, cv::Size(5, 5), cv::Point(-1, -1), false);
  cv::boxFilter(orientS, blurS, -1, cv::Size(5, 5), cv::Point(-1, -1), false);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const bool in = mask.at<std::uint8_t>(y, x) != 0;
      out.hairMask.row(y)[x] = in ? 255 : 0;
      const std::size_t i = out.orientation.index(x, y);
      if (!in) continue;
      float c = orientC.at<float>(y, x), s = orientS.at<float>(y, x);
      if (c == 0 && s == 0) {
        c = blurC.at<float>(y, x);
        s = blurS.at<float>(y, x);
      }
      float a = 0.5f * std::atan2(s, c);
      if (a < 0) a += kPi;
      if (a >= kPi) a -= kPi;
      out.orientation.angle[i] = a;
      out.orientation.confidence[i] = 1.f;
    }
  progress.report(1.0, "photo done");
  return out;
}

Photo orientationMapToColor(const OrientationMap& map) {
  Photo out = Photo::blank(map.width, map.height, 3);
  for (int y = 0; y < map.height; ++y)
    for (int x = 0; x < map.width; ++x) {
      const std::size_t i = map.index(x, y);
      const float value = std::clamp(map.confidence[i], 0.f, 1.f);
      float hue = 2.f * map.angle[i] / (2.f * kPi) * 6.f;   // [0, 6)
      hue = std::fmod(std::max(hue, 0.f), 6.f);
      const int sector = static_cast<int>(hue);
      const float f = hue - sector;
      const float q = value * (1 - f), t = value * f;
      float r, g, b;
      switch (sector) {
        case 0: r = value; g = t; b = 0; break;
        case 1: r = q; g = value; b = 0; break;
        case 2: r = 0; g = value; b = t; break;
        case 3: r = 0; g = q; b = value; break;
        case 4: r = t; g = 0; b = value; break;
        default: r = value; g = 0; b = q; break;
      }
      std::uint8_t* px = out.row(y) + 3 * x;
      px[0] = static_cast<std::uint8_t>(std::lround(255 * r));
      px[1] = static_cast<std::uint8_t>(std::lround(255 * g));
      px[2] = static_cast<std::uint8_t>(std::lround(255 * b));
    }
  return out;
}

}  // namespace hairdig
