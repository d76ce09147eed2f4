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
  for (const auto* c : {&o.hairColor, &o.skinColor, &o.backgroundColor, &o.whiteStrandColor})
    if (!c->allFinite() || c->minCoeff() < 0 || c->maxCoeff() > 1) throwInputError(w, "colours must be in [0, 1]");
  for (const auto* l : {&o.keyLight, &o.fillLight, &o.rimLight})
    if (!l->allFinite() || l->norm() < 1e-6f) throwInputError(w, "light directions must be non-zero");
  if (!(o.strandWidthPx > 0) || !(o.strandWidthMm >= 0)) throwInputError(w, "strand width must be > 0");
  if (!(o.shadowDepthMm > 0) || !(o.shadowVoxelMm > 0.1f)) throwInputError(w, "shadow depth and voxel must be > 0");
  if (!(o.whiteStrandFraction >= 0 && o.whiteStrandFraction <= 1)) throwInputError(w, "whiteStrandFraction must be in [0, 1]");
  if (o.maskClosingPx < 0 || o.maskClosingPx > 32) throwInputError(w, "maskClosingPx must be in 0..32");
}

// ---- the steps of renderPhoto, in order

// Checks the inputs; the head mesh in world coordinates with vertex normals.
TriangleMesh checkedSceneMesh(const Hairstyle& hair, const HeadModel& head, const PhotoRenderOptions& o) {
  validate(o);
  for (std::size_t i = 0; i < hair.pointCount(); ++i)
    if (!hair.points()[i].allFinite()) throwInputError("hairstyle", "point " + std::to_string(i) + " is not finite");
  TriangleMesh mesh = head.worldMesh();
  mesh.checkInvariants();
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    if (!mesh.vertices[i].allFinite()) throwInputError("head mesh", "vertex " + std::to_string(i) + " is not finite");
  if (mesh.normals.size() != mesh.vertices.size()) mesh.computeVertexNormals();
  return mesh;
}

// The studio: light directions in world coordinates (the options give them in view space:
// x right, y up, z toward the viewer) and the colours in linear RGB.
struct Studio {
  Eigen::Vector3f eye, key, fill, rim;
  Eigen::Vector3f hair, skin;
};

Studio studioOf(const Camera& cam, const PhotoRenderOptions& o) {
  const Eigen::Matrix3f Rt = cam.R.transpose().cast<float>();
  auto viewToWorld = [&](const Eigen::Vector3f& v) {
    return Eigen::Vector3f(Rt * Eigen::Vector3f(v.x(), -v.y(), -v.z())).normalized();
  };
  Studio s;
  s.eye = cam.center().cast<float>();
  s.key = viewToWorld(o.keyLight);
  s.fill = viewToWorld(o.fillLight);
  s.rim = viewToWorld(o.rimLight);
  s.hair = srgbToLinear(o.hairColor);
  s.skin = srgbToLinear(o.skinColor);
  return s;
}

// Per point: strand index, unit tangent, arc-length fraction; per strand: colour (seeded
// variation) and highlight shifts; the hair centre (the roots' box centre at the lowest root).
struct StrandAttributes {
  std::vector<std::uint32_t> strandOf;
  std::vector<Eigen::Vector3f> tangent;
  std::vector<float> arcFrac;
  std::vector<Eigen::Vector3f> color;
  std::vector<Eigen::Vector2f> shift;
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
};

StrandAttributes strandAttributes(const Hairstyle& hair, const TriangleMesh& mesh, const Eigen::Vector3f& hairLin,
                                  const PhotoRenderOptions& o) {
  const Eigen::Vector3f whiteLin = srgbToLinear(o.whiteStrandColor);
  const auto& pts = hair.points();
  const std::size_t np = pts.size(), ns = hair.strandCount();
  StrandAttributes a;
  a.strandOf.assign(np, 0);
  a.tangent.assign(np, Eigen::Vector3f::UnitY());
  a.arcFrac.assign(np, 0.f);
  a.color.resize(ns);
  a.shift.resize(ns);
  tbb::parallel_for(std::size_t(0), ns, [&](std::size_t i) {
    const std::size_t b = hair.strandBegin(i), e = hair.strandEnd(i);
    float acc = 0;
    for (std::size_t k = b; k < e; ++k) {
      a.strandOf[k] = static_cast<std::uint32_t>(i);
      const std::size_t k0 = k > b ? k - 1 : k, k1 = k + 1 < e ? k + 1 : k;
      const Eigen::Vector3f d = pts[k1] - pts[k0];
      if (d.norm() > 1e-9f) a.tangent[k] = d.normalized();
      if (k > b) acc += (pts[k] - pts[k - 1]).norm();
      a.arcFrac[k] = acc;
    }
    for (std::size_t k = b; k < e; ++k) a.arcFrac[k] = acc > 0 ? a.arcFrac[k] / acc : 0.f;
    Rng rng = itemRng(o.seed, i);
    const float bright = std::exp(gaussian(rng, o.colorVariation));
    const float warm = gaussian(rng, 0.5f * o.colorVariation);
    a.color[i] = (hairLin * bright).cwiseProduct(Eigen::Vector3f(1 + warm, 1, 1 - warm)).cwiseMax(0.f);
    a.shift[i] = Eigen::Vector2f(gaussian(rng, 0.03f), gaussian(rng, 0.04f));
    // Drawn last, and only when asked, so the other draws (and default renders) stay as they were.
    if (o.whiteStrandFraction > 0 && uniform01(rng) < o.whiteStrandFraction)
      a.color[i] = (whiteLin * std::exp(gaussian(rng, 0.5f * o.colorVariation))).cwiseMin(1.f);
  });
  if (ns > 0) {
    Eigen::Vector3f lo = hair.root(0), hi = lo;
    for (std::size_t i = 0; i < ns; ++i) {
      lo = lo.cwiseMin(hair.root(i));
      hi = hi.cwiseMax(hair.root(i));
    }
    a.centre = 0.5f * (lo + hi);
    a.centre.y() = lo.y();
  } else if (!mesh.vertices.empty()) {
    for (const auto& v : mesh.vertices) a.centre += v;
    a.centre /= static_cast<float>(mesh.vertices.size());
  }
  return a;
}

// Shadows and occlusion: the key light's transmittance through a voxelised hair density, the
// density's ambient occlusion and a head shadow map rendered from the key light.
struct SceneShadows {
  ScalarGrid aoDensity;
  ScalarGrid keyThroughHair;
  float aoScale = 0;
  Camera lightCam;
  RasterBuffer shadowMap;
  float shadowTexel = 0;

  float keyTransmittance(const Eigen::Vector3f& p) const {
    return keyThroughHair.size() ? std::clamp(keyThroughHair.sample(p), 0.f, 1.f) : 1.f;
  }
  float occlusion(const Eigen::Vector3f& p, float scale) const {
    return aoDensity.size() ? std::exp(-scale * std::max(0.f, aoDensity.sample(p))) : 1.f;
  }
  // Fraction of the 3 x 3 shadow-map texels around p's projection that the head does not hide.
  float headVisibility(const Eigen::Vector3f& p) const {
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
  }
};

SceneShadows sceneShadows(const Hairstyle& hair, const TriangleMesh& mesh, const Eigen::Vector3f& centre,
                          const Eigen::Vector3f& Lkey, const PhotoRenderOptions& o) {
  const auto& pts = hair.points();
  SceneShadows sh;
  const ScalarGrid density = hairDensityGrid(hair, o.shadowVoxelMm);
  sh.aoDensity = boxBlurred(density, 1, 1);
  const float sigma = 1.f / (o.shadowDepthMm * referenceDensity(density));
  sh.aoScale = o.aoStrength / referenceDensity(sh.aoDensity);
  const std::span<const Eigen::Vector3f> lookups[2] = {pts, mesh.vertices};
  sh.keyThroughHair = lightTransmittance(density, Lkey, sigma, o.shadowMarchMm, 1, lookups);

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
  sh.lightCam = Camera::lookAt((sceneCentre + Lkey * static_cast<float>(lightDist)).cast<double>(),
                               sceneCentre.cast<double>(), std::abs(Lkey.y()) > 0.95f ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY(),
                               2.0 * std::asin(std::min(0.99, 1.02 * sceneRadius / lightDist)) * 180.0 / kPi, 1024, 1024);
  {
    const TriangleBatch tri{mesh.vertices, mesh.faces, 0};
    RasterOptions ro;
    ro.attributes = false;
    sh.shadowMap = rasterize(sh.lightCam, std::span(&tri, 1), {}, ro);
  }
  sh.shadowTexel = static_cast<float>(2.0 * lightDist * std::tan(0.5 * 2.0 * std::asin(std::min(0.99, 1.02 * sceneRadius / lightDist))) / 1024.0);
  return sh;
}

// Per hair point: key-light visibility (through hair x head shadow), occlusion and the shading
// normal: the outward gradient of the smoothed density (a volume normal), blended with the
// direction away from the hair centre where the gradient is weak, made normal to the tangent.
struct HairLighting {
  std::vector<float> key, ao;
  std::vector<Eigen::Vector3f> normal;
};

HairLighting hairLighting(std::span<const Eigen::Vector3f> pts, const StrandAttributes& attr, const SceneShadows& sh) {
  const std::size_t np = pts.size();
  HairLighting l;
  l.key.resize(np);
  l.ao.resize(np);
  l.normal.resize(np);
  const ScalarGrid& aoDensity = sh.aoDensity;
  const float gradStep = aoDensity.size() ? aoDensity.voxelSize() : 1.f;
  const float gradRef = referenceDensity(aoDensity) / (4.f * gradStep);
  tbb::parallel_for(std::size_t(0), np, [&](std::size_t k) {
    const Eigen::Vector3f& p = pts[k];
    l.key[k] = sh.keyTransmittance(p) * sh.headVisibility(p);
    l.ao[k] = sh.occlusion(p, sh.aoScale);
    Eigen::Vector3f radial = p - attr.centre;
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
    const Eigen::Vector3f& T = attr.tangent[k];
    n -= n.dot(T) * T;
    l.normal[k] = n.norm() > 1e-6f ? n.normalized() : anyNormalTo(T);
  });
  return l;
}

// Per skin vertex: key-light transmittance through hair and occlusion, darkened by the cavity
// term (eye sockets, nostrils, lips, ears): how far the one-ring centroid lies above the vertex
// along its normal relative to the ring size, smoothed twice over the ring so the tessellation
// does not show.
struct SkinLighting {
  std::vector<float> key, ao;
};

SkinLighting skinLighting(const TriangleMesh& mesh, const SceneShadows& sh, const PhotoRenderOptions& o) {
  const std::size_t nv = mesh.vertices.size();
  SkinLighting l;
  l.key.resize(nv);
  l.ao.resize(nv);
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
    l.key[v] = sh.keyTransmittance(p);
    l.ao[v] = std::clamp(1.f - o.cavityStrength * cavity[v], 0.35f, 1.f) *
              sh.occlusion(p + 2.5f * mesh.normals[v], 1.3f * sh.aoScale);
  });
  return l;
}

// The supersampled G-buffer: the head's triangles (ids = face index) and the strands' segments
// (ids = kHairBase + first point of the segment).
RasterBuffer sceneGBuffer(const Camera& cam, const TriangleMesh& mesh, const Hairstyle& hair, const PhotoRenderOptions& o) {
  const auto& pts = hair.points();
  const TriangleBatch tri{mesh.vertices, mesh.faces, 0};
  const SegmentBatch seg{pts, hair.offsets(), o.strandWidthMm, o.strandWidthPx * o.supersample, kHairBase};
  RasterOptions ro;
  ro.supersample = o.supersample;
  return rasterize(cam, std::span(&tri, 1), pts.size() > 1 ? std::span(&seg, 1) : std::span<const SegmentBatch>(), ro);
}

// Screen position of every hair point (output image coordinates, y down, up to the principal
// point): differences give the segments' screen directions.
std::vector<Eigen::Vector2f> screenPositions(const Camera& cam, std::span<const Eigen::Vector3f> pts) {
  std::vector<Eigen::Vector2f> screen(pts.size(), Eigen::Vector2f::Zero());
  const Eigen::Matrix3f R = cam.R.cast<float>();
  const Eigen::Vector3f t = cam.t.cast<float>();
  tbb::parallel_for(std::size_t(0), pts.size(), [&](std::size_t k) {
    const Eigen::Vector3f c = R * pts[k] + t;
    const float z = std::max(c.z(), 1e-3f);
    screen[k] = Eigen::Vector2f(static_cast<float>(cam.fx) * c.x() / z, static_cast<float>(cam.fy) * c.y() / z);
  });
  return screen;
}

// Everything the per-sample shading reads.
struct ShadingInputs {
  const PhotoRenderOptions& o;
  const Studio& studio;
  const TriangleMesh& mesh;
  std::span<const Eigen::Vector3f> pts;
  const StrandAttributes& attr;
  const HairLighting& hair;
  const SkinLighting& skin;
  const SceneShadows& shadows;
};

// Skin: wrap-lit Lambert key, fill and rim, sky ambient, a faint key highlight.
Eigen::Vector3f shadeSkin(const ShadingInputs& in, const RasterBuffer& gb, std::size_t i) {
  const PhotoRenderOptions& o = in.o;
  const TriangleMesh& mesh = in.mesh;
  const Eigen::Vector3f &Lkey = in.studio.key, &Lfill = in.studio.fill, &Lrim = in.studio.rim;
  const Eigen::Vector3f& skinLin = in.studio.skin;
  const Eigen::Vector3i& f = mesh.faces[gb.id[i]];
  const float u = gb.uv[i].x(), v = gb.uv[i].y(), w0 = 1.f - u - v;
  const Eigen::Vector3f p = w0 * mesh.vertices[f[0]] + u * mesh.vertices[f[1]] + v * mesh.vertices[f[2]];
  Eigen::Vector3f n = (w0 * mesh.normals[f[0]] + u * mesh.normals[f[1]] + v * mesh.normals[f[2]]).normalized();
  const Eigen::Vector3f V = (in.studio.eye - p).normalized();
  if (n.dot(V) < 0) n = (n - 1.05f * n.dot(V) * V).normalized();
  // Normal-offset shadow lookup (no acne on the lit side), faded out on the terminator.
  const float keyVis = in.shadows.headVisibility(p + (1.5f * in.shadows.shadowTexel + 1.f) * n) *
                       (w0 * in.skin.key[f[0]] + u * in.skin.key[f[1]] + v * in.skin.key[f[2]]);
  const float ao = w0 * in.skin.ao[f[0]] + u * in.skin.ao[f[1]] + v * in.skin.ao[f[2]];
  const float dKey = std::max(0.f, (n.dot(Lkey) + 0.3f) / 1.3f);
  const float dFill = std::max(0.f, (n.dot(Lfill) + 0.4f) / 1.4f);
  const float dRim = std::max(0.f, n.dot(Lrim));
  const float sky = 0.65f + 0.35f * n.y();
  const Eigen::Vector3f Hk = (Lkey + V).normalized();
  const float spec = 0.05f * std::pow(std::max(0.f, n.dot(Hk)), 40.f) * keyVis;
  // Shadowed skin keeps a warmer, more saturated tone (a cheap subsurface look).
  const Eigen::Vector3f warmShadow = skinLin.cwiseProduct(Eigen::Vector3f(1.f, 0.9f, 0.85f));
  return skinLin * (0.85f * o.keyIntensity * dKey * keyVis) + warmShadow * (o.fillIntensity * dFill * ao) +
         skinLin * (0.5f * o.rimIntensity * dRim * ao) + warmShadow * (o.ambient * 1.6f * sky * ao) +
         Eigen::Vector3f::Constant(spec * o.keyIntensity);
}

// Hair: Kajiya-Kay diffuse + the two shifted lobes (HairShading) for key, fill and rim, on a
// normal rounded across the ribbon so strands read as thin cylinders, plus ambient.
Eigen::Vector3f shadeHair(const ShadingInputs& in, const RasterBuffer& gb, std::size_t i) {
  const PhotoRenderOptions& o = in.o;
  const auto& pts = in.pts;
  const StrandAttributes& attr = in.attr;
  const Eigen::Vector3f white(1.f, 0.94f, 0.86f);   // the primary highlight, slightly warm
  const std::uint32_t k = gb.id[i] - kHairBase;
  const std::uint32_t s = attr.strandOf[k];
  const float t = gb.uv[i].x();
  const Eigen::Vector3f p = (1 - t) * pts[k] + t * pts[k + 1];
  const Eigen::Vector3f T = ((1 - t) * attr.tangent[k] + t * attr.tangent[k + 1]).normalized();
  const Eigen::Vector3f V = (in.studio.eye - p).normalized();
  Eigen::Vector3f N = (1 - t) * in.hair.normal[k] + t * in.hair.normal[k + 1];
  N -= N.dot(T) * T;
  N = N.norm() > 1e-6f ? N.normalized() : V;
  const float across = gb.uv[i].y();
  const Eigen::Vector3f side = T.cross(V).normalized();
  const Eigen::Vector3f Nc = (N + 0.6f * across * side).normalized();
  const float keyVis = (1 - t) * in.hair.key[k] + t * in.hair.key[k + 1];
  const float ao = (1 - t) * in.hair.ao[k] + t * in.hair.ao[k + 1];
  const float arc = (1 - t) * attr.arcFrac[k] + t * attr.arcFrac[k + 1];
  const Eigen::Vector3f base = attr.color[s] * (0.9f + 0.22f * arc);
  const Eigen::Vector3f specTint = base.cwiseSqrt().cwiseProduct(Eigen::Vector3f(1.f, 0.9f, 0.75f));
  const float s1 = o.primaryShift + attr.shift[s].x(), s2 = o.secondaryShift + attr.shift[s].y();
  const std::uint64_t cell = splitmix64(o.seed ^ splitmix64((static_cast<std::uint64_t>(s) << 12) +
                                                            static_cast<std::uint64_t>(arc * 40.f)));
  const float sparkle = 0.55f + 0.9f * static_cast<float>(cell >> 40) / static_cast<float>(1ull << 24);
  auto light = [&](const Eigen::Vector3f& L, float intensity, float vis) {
    const StrandLighting sl = hairKajiyaKay(T, Nc, V, L, s1, o.primaryExponent, s2, o.secondaryExponent);
    return Eigen::Vector3f(intensity * vis *
                           (base * sl.diffuse + white * (o.primaryStrength * sl.primary) +
                            specTint * (o.secondaryStrength * sparkle * sl.secondary)));
  };
  return light(in.studio.key, o.keyIntensity, keyVis) + light(in.studio.fill, o.fillIntensity, ao) +
         light(in.studio.rim, o.rimIntensity, std::sqrt(ao) * std::sqrt(std::max(keyVis, 0.2f))) +
         base * (o.ambient * ao * (0.7f + 0.3f * N.y()));
}

// Every G-buffer sample shaded (linear RGB).
std::vector<Eigen::Vector3f> shadeSamples(const ShadingInputs& in, const RasterBuffer& gb) {
  const int W = gb.width, H = gb.height;
  const Backdrop backdrop(in.o.backdrop, in.o.backgroundColor, W, H, in.o.supersample);
  std::vector<Eigen::Vector3f> rgb(static_cast<std::size_t>(W) * H);
  tbb::parallel_for(0, H, [&](int y) {
    for (int x = 0; x < W; ++x) {
      const std::size_t i = gb.index(x, y);
      const std::uint32_t id = gb.id[i];
      if (id == RasterBuffer::kEmpty) rgb[i] = backdrop.at(x, y);
      else if (id < kHairBase) rgb[i] = shadeSkin(in, gb, i);
      else rgb[i] = shadeHair(in, gb, i);
    }
  });
  return rgb;
}

// Downsampling (box filter = supersampling anti-aliasing) to the image, the hair mask (>= half
// of a pixel's samples on hair, then closed) and the true orientation map (the doubled-angle mean
// of the pixel's hair segments' screen directions; pixels of the closed mask without a hair
// sample take the 5 x 5 neighbourhood's).
RenderedPhoto resolvePhoto(const RasterBuffer& gb, const std::vector<Eigen::Vector3f>& rgb,
                           const std::vector<Eigen::Vector2f>& screen, const Camera& cam, const PhotoRenderOptions& o) {
  const int S = o.supersample;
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
  return out;
}

}  // namespace

PhotoRenderOptions::PhotoRenderOptions() : camera(viewCamera("front", 1024, 1024)) {}

RenderedPhoto renderPhoto(const Hairstyle& hair, const HeadModel& head, const PhotoRenderOptions& o,
                          Progress& progress) {
  const TriangleMesh mesh = checkedSceneMesh(hair, head, o);
  const Camera& cam = o.camera;
  const Studio studio = studioOf(cam, o);
  const auto& pts = hair.points();

  progress.report(0.0, "preparing strands");
  const StrandAttributes attr = strandAttributes(hair, mesh, studio.hair, o);

  progress.checkCancelled();
  progress.report(0.1, "computing hair shadows");
  const SceneShadows shadows = sceneShadows(hair, mesh, attr.centre, studio.key, o);
  const HairLighting hairLit = hairLighting(pts, attr, shadows);
  const SkinLighting skinLit = skinLighting(mesh, shadows, o);

  progress.checkCancelled();
  progress.report(0.35, "rasterising strands");
  const RasterBuffer gb = sceneGBuffer(cam, mesh, hair, o);
  const std::vector<Eigen::Vector2f> screen = screenPositions(cam, pts);

  progress.checkCancelled();
  progress.report(0.55, "shading");
  const std::vector<Eigen::Vector3f> rgb = shadeSamples({o, studio, mesh, pts, attr, hairLit, skinLit, shadows}, gb);

  progress.checkCancelled();
  progress.report(0.85, "filtering");
  RenderedPhoto out = resolvePhoto(gb, rgb, screen, cam, o);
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
