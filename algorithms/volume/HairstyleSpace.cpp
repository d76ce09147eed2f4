#include "algorithms/volume/HairstyleSpace.h"

#include "algorithms/common/KdTree.h"
#include "io/AtomicFile.h"
#include "model/Error.h"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <cstdint>
#include <cstring>

namespace hairdig {

namespace {

constexpr char kMagic[8] = {'H', 'D', 'S', 'P', 'A', 'C', 'E', '1'};

bool sameGeometry(const ScalarGrid& a, const ScalarGrid& b) {
  return a.nx() == b.nx() && a.ny() == b.ny() && a.nz() == b.nz() && a.origin() == b.origin() &&
         a.voxelSize() == b.voxelSize();
}

}  // namespace

HairVolume spaceVolume(const Hairstyle& hair, const HairstyleSpaceOptions& options, Progress& progress) {
  HairVolumeOptions vo;
  vo.resolution = options.resolution;
  return buildHairVolume(hair, vo, progress);
}

Eigen::VectorXf volumeFeatures(const HairVolume& v, float flowWeight) {
  const std::size_t n = v.occupancy.size();
  Eigen::VectorXf x(Eigen::Index(4 * n));
  for (std::size_t i = 0; i < n; ++i) {
    x[Eigen::Index(4 * i)] = v.occupancy.data()[i];
    x.segment<3>(Eigen::Index(4 * i + 1)) = flowWeight * v.flow.data()[i];
  }
  return x;
}

HairstyleSpace buildHairstyleSpace(const std::vector<HairVolume>& volumes, const std::vector<std::string>& names,
                                   const HairstyleSpaceOptions& options, Progress& progress) {
  if (volumes.size() < 2) throw InputError("hairstyle space: needs at least two styles");
  for (const HairVolume& v : volumes)
    if (v.empty() || !sameGeometry(v.occupancy, volumes[0].occupancy))
      throw InputError("hairstyle space: every style needs a volume of the same geometry");
  const Eigen::Index N = Eigen::Index(volumes.size());
  const Eigen::Index D = Eigen::Index(4 * volumes[0].occupancy.size());
  Eigen::MatrixXf X(D, N);
  for (Eigen::Index i = 0; i < N; ++i) X.col(i) = volumeFeatures(volumes[std::size_t(i)], options.flowWeight);
  progress.report(0.3, "principal components");
  HairstyleSpace s;
  s.resolution = Eigen::Vector3i(volumes[0].occupancy.nx(), volumes[0].occupancy.ny(), volumes[0].occupancy.nz());
  s.origin = volumes[0].occupancy.origin();
  s.voxelMm = volumes[0].occupancy.voxelSize();
  s.flowWeight = options.flowWeight;
  s.mean = X.rowwise().mean();
  X.colwise() -= s.mean;
  // Gram matrix eigen-decomposition (double): X = U S V^T with U = X V S^-1.
  const Eigen::MatrixXd G = (X.transpose() * X).cast<double>();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(G);
  const Eigen::VectorXd ev = eig.eigenvalues();
  const Eigen::MatrixXd V = eig.eigenvectors();
  const double tol = std::max(1e-12, ev.maxCoeff() * 1e-6);  // float data: smaller is rounding noise
  std::vector<Eigen::Index> keep;
  for (Eigen::Index i = N - 1; i >= 0; --i)
    if (ev[i] > tol) keep.push_back(i);
  const Eigen::Index K = Eigen::Index(keep.size());
  s.components.resize(D, K);
  s.singular.resize(K);
  for (Eigen::Index k = 0; k < K; ++k) {
    const double sv = std::sqrt(ev[keep[std::size_t(k)]]);
    s.singular[k] = float(sv);
    Eigen::VectorXf u = (X * V.col(keep[std::size_t(k)]).cast<float>()) / float(sv);
    // Deterministic sign: the largest-magnitude coefficient is positive.
    Eigen::Index arg;
    u.cwiseAbs().maxCoeff(&arg);
    if (u[arg] < 0) u = -u;
    s.components.col(k) = u.normalized();
  }
  s.codes = s.components.transpose() * X;
  s.names = names;
  s.names.resize(volumes.size());
  progress.report(1.0, "principal components");
  return s;
}

Eigen::VectorXf encodeVolume(const HairstyleSpace& s, const HairVolume& v, int components) {
  if (Eigen::Index(4 * v.occupancy.size()) != s.mean.size())
    throw InputError("hairstyle space: the volume's resolution does not match the space");
  const Eigen::Index k = components < 0 ? s.components.cols() : std::min<Eigen::Index>(components, s.components.cols());
  return s.components.leftCols(k).transpose() * (volumeFeatures(v, s.flowWeight) - s.mean);
}

Eigen::VectorXf reconstructFeatures(const HairstyleSpace& s, const Eigen::VectorXf& code) {
  const Eigen::Index k = std::min<Eigen::Index>(code.size(), s.components.cols());
  return s.mean + s.components.leftCols(k) * code.head(k);
}

HairVolume decodeVolume(const HairstyleSpace& s, const Eigen::VectorXf& code) {
  const Eigen::VectorXf x = reconstructFeatures(s, code);
  HairVolume v;
  v.occupancy = ScalarGrid(s.resolution.x(), s.resolution.y(), s.resolution.z(), s.origin, s.voxelMm, 0.f);
  v.flow = VectorGrid(s.resolution.x(), s.resolution.y(), s.resolution.z(), s.origin, s.voxelMm, Vec3f::Zero());
  for (std::size_t i = 0; i < v.occupancy.size(); ++i) {
    v.occupancy.data()[i] = x[Eigen::Index(4 * i)] >= 0.5f ? 1.f : 0.f;
    const Vec3f f = x.segment<3>(Eigen::Index(4 * i + 1));
    const float n = f.norm();
    v.flow.data()[i] = n > 1e-4f ? Vec3f(f / n) : Vec3f::Zero();
  }
  return v;
}

void writeHairstyleSpace(const std::string& path, const HairstyleSpace& s) {
  std::string b(kMagic, 8);
  auto put = [&](const void* p, std::size_t n) { b.append(static_cast<const char*>(p), n); };
  auto putI = [&](std::int32_t v) { put(&v, 4); };
  auto putF = [&](float v) { put(&v, 4); };
  for (int a = 0; a < 3; ++a) putI(s.resolution[a]);
  for (int a = 0; a < 3; ++a) putF(s.origin[a]);
  putF(s.voxelMm);
  putF(s.flowWeight);
  putI(std::int32_t(s.components.cols()));
  putI(std::int32_t(s.codes.cols()));
  put(s.mean.data(), std::size_t(s.mean.size()) * 4);
  put(s.components.data(), std::size_t(s.components.size()) * 4);
  put(s.singular.data(), std::size_t(s.singular.size()) * 4);
  put(s.codes.data(), std::size_t(s.codes.size()) * 4);
  for (const std::string& n : s.names) {
    putI(std::int32_t(n.size()));
    b += n;
  }
  writeFileAtomically(path, b);
}

HairstyleSpace readHairstyleSpace(const std::string& path) {
  const std::string b = readWholeFile(path);
  std::size_t off = 0;
  auto need = [&](std::size_t n, const char* what) {
    if (b.size() - off < n) throwInputError(path, std::string("truncated ") + what, (long long)off);
  };
  auto getI = [&](const char* what) {
    need(4, what);
    std::int32_t v;
    std::memcpy(&v, b.data() + off, 4);
    off += 4;
    return v;
  };
  auto getF = [&](const char* what) {
    need(4, what);
    float v;
    std::memcpy(&v, b.data() + off, 4);
    if (!std::isfinite(v)) throwInputError(path, std::string("NaN/Inf in ") + what, (long long)off);
    off += 4;
    return v;
  };
  need(8, "header");
  if (std::memcmp(b.data(), kMagic, 8) != 0) throwInputError(path, "not a hairdig hairstyle space (bad magic)", 0);
  off = 8;
  HairstyleSpace s;
  for (int a = 0; a < 3; ++a) {
    const long long at = (long long)off;
    s.resolution[a] = getI("resolution");
    if (s.resolution[a] < 1 || s.resolution[a] > 512) throwInputError(path, "absurd resolution", at);
  }
  for (int a = 0; a < 3; ++a) s.origin[a] = getF("origin");
  s.voxelMm = getF("voxel size");
  if (!(s.voxelMm > 0)) throwInputError(path, "voxel size must be > 0", (long long)off - 4);
  s.flowWeight = getF("flow weight");
  const long long atK = (long long)off;
  const std::int32_t K = getI("component count"), N = getI("style count");
  if (K < 0 || N < 0 || K > 100000 || N > 1000000 || K > N) throwInputError(path, "absurd component or style count", atK);
  const std::size_t D = 4 * std::size_t(s.resolution.x()) * s.resolution.y() * s.resolution.z();
  auto getFloats = [&](float* dst, std::size_t n, const char* what) {
    need(n * 4, what);
    std::memcpy(dst, b.data() + off, n * 4);
    for (std::size_t i = 0; i < n; ++i)
      if (!std::isfinite(dst[i])) throwInputError(path, std::string("NaN/Inf in ") + what, (long long)(off + 4 * i));
    off += n * 4;
  };
  need((D + D * std::size_t(K)) * 4, "matrices");
  s.mean.resize(Eigen::Index(D));
  getFloats(s.mean.data(), D, "mean");
  s.components.resize(Eigen::Index(D), K);
  getFloats(s.components.data(), D * std::size_t(K), "components");
  s.singular.resize(K);
  getFloats(s.singular.data(), std::size_t(K), "singular values");
  s.codes.resize(K, N);
  getFloats(s.codes.data(), std::size_t(K) * std::size_t(N), "codes");
  for (std::int32_t i = 0; i < N; ++i) {
    const long long at = (long long)off;
    const std::int32_t len = getI("name");
    if (len < 0 || len > 4096) throwInputError(path, "absurd name length", at);
    need(std::size_t(len), "name");
    s.names.emplace_back(b.data() + off, std::size_t(len));
    off += std::size_t(len);
  }
  if (off != b.size()) throwInputError(path, "trailing bytes after the last style name", (long long)off);
  return s;
}

Hairstyle interpolateStrandsDirect(const Hairstyle& a, const Hairstyle& b, float t, std::size_t samples) {
  std::vector<std::size_t> ia, ib;
  for (std::size_t s = 0; s < a.strandCount(); ++s)
    if (a.strandSize(s) >= 2) ia.push_back(s);
  for (std::size_t s = 0; s < b.strandCount(); ++s)
    if (b.strandSize(s) >= 2) ib.push_back(s);
  if (ia.empty() || ib.empty()) throw InputError("interpolate: both styles need strands with two or more points");
  std::vector<Vec3f> rootsB;
  for (std::size_t s : ib) rootsB.push_back(b.root(s));
  const KdTree3 tree(rootsB);
  Hairstyle out;
  out.reserve(ia.size(), ia.size() * samples);
  for (std::size_t s : ia) {
    const int j = tree.nearest(a.root(s));
    auto uniform = [&](std::span<const Vec3f> q) {
      return q.size() == samples ? std::vector<Vec3f>(q.begin(), q.end()) : resamplePolyline(q, samples);
    };
    const std::vector<Vec3f> pa = uniform(a.strand(s));
    const std::vector<Vec3f> pb = uniform(b.strand(ib[std::size_t(j)]));
    std::vector<Vec3f> p(samples);
    for (std::size_t i = 0; i < samples; ++i) p[i] = t == 0.f ? pa[i] : Vec3f((1.f - t) * pa[i] + t * pb[i]);
    out.addStrand(p);
  }
  return out;
}

}  // namespace hairdig
