#include "algorithms/capture/ExampleDatabase.h"

#include "io/AtomicFile.h"
#include "io/ByteCursor.h"
#include "model/Error.h"
#include "model/Log.h"

#include <cstdlib>
#include <tbb/parallel_for.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <numbers>
#include <stdexcept>

namespace hairdig {

namespace {

constexpr char kMagic[8] = {'H', 'D', 'E', 'X', 'D', 'B', '\r', '\n'};
constexpr std::uint32_t kFormatVersion = 1;
// Bumped whenever the simulation code changes results (part of the hash).
constexpr std::uint32_t kAlgorithmVersion = 1;

struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  void bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) {
      h ^= c[i];
      h *= 1099511628211ull;
    }
  }
  template <class T>
  void add(const T& v) {
    bytes(&v, sizeof(T));
  }
};

template <class T>
void put(std::string& out, const T& v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  out.append(b, sizeof(T));
}

void validate(const ExampleDatabaseOptions& o) {
  if (o.phiSamples < 1) throw std::invalid_argument("ExampleDatabaseOptions: phiSamples must be >= 1");
  if (o.lengthSamples < 1) throw std::invalid_argument("ExampleDatabaseOptions: lengthSamples must be >= 1");
  if (o.pointsPerStrand < 2) throw std::invalid_argument("ExampleDatabaseOptions: pointsPerStrand must be >= 2");
  if (!(o.lengthMin > 0) || o.lengthMax < o.lengthMin)
    throw std::invalid_argument("ExampleDatabaseOptions: need 0 < lengthMin <= lengthMax");
}

double sampleLength(const ExampleDatabaseOptions& o, int i) {
  if (o.lengthSamples == 1) return o.lengthMin;
  return o.lengthMin + (o.lengthMax - o.lengthMin) * i / (o.lengthSamples - 1);
}

double samplePhi(const ExampleDatabaseOptions& o, int i) { return 2.0 * std::numbers::pi * i / o.phiSamples; }

}  // namespace

std::vector<ExampleDatabaseParams> thesisDatabaseParameters() {
  std::vector<ExampleDatabaseParams> out;
  for (int c = 1; c <= 6; ++c)
    for (int k = 0; k < 3; ++k) out.push_back({0.01 * c, 1.0 + 0.5 * k});
  return out;
}

std::vector<ExampleDatabaseParams> databaseParametersUpTo(double curvatureMax) {
  if (!(curvatureMax >= 0.01 - 1e-9 && curvatureMax <= 0.2 + 1e-9))
    throw InputError("--curvature-max: " + std::to_string(curvatureMax) + " is outside [0.01, 0.2] (1/mm)");
  std::vector<ExampleDatabaseParams> out;
  const int n = static_cast<int>(std::floor(curvatureMax / 0.01 + 1e-6));
  for (int c = 1; c <= n; ++c)
    for (int k = 0; k < 3; ++k) out.push_back({0.01 * c, 1.0 + 0.5 * k});
  return out;
}

Eigen::Vector3d exampleRoot(const ExampleDatabaseOptions& options) {
  return options.boundary.centre + Eigen::Vector3d(0.0, options.boundary.radius, 0.0);
}

Eigen::Matrix3d exampleRootFrame(const ExampleDatabaseOptions& options, double phi, double azimuth) {
  const double th = options.rootAngle * std::numbers::pi / 180.0;
  const Eigen::Vector3d t(0.0, std::cos(th), -std::sin(th));
  const Eigen::Vector3d u(0.0, std::sin(th), std::cos(th));
  const Eigen::Vector3d x(1.0, 0.0, 0.0);
  const Eigen::Vector3d m1 = std::cos(phi) * u + std::sin(phi) * x;
  const Eigen::Vector3d m2 = t.cross(m1);
  Eigen::Matrix3d f;
  f.col(0) = m1;
  f.col(1) = m2;
  f.col(2) = t;
  return Eigen::AngleAxisd(azimuth, Eigen::Vector3d::UnitY()).toRotationMatrix() * f;
}

std::vector<Eigen::Vector3d> simulateExampleStrand(const ExampleDatabaseParams& params,
                                                   const ExampleDatabaseOptions& options, double phi,
                                                   double length, double azimuth) {
  validate(options);
  SuperHelixRod rod;
  rod.length = length;
  rod.stiffness = params.stiffness;
  rod.kappa1Rest = params.kappa1Rest;
  rod.kappa2Rest = 0.0;
  rod.twistRest = options.twistRest;
  const Eigen::Vector3d c = options.boundary.centre;
  rod.root = c + Eigen::AngleAxisd(azimuth, Eigen::Vector3d::UnitY()) * (exampleRoot(options) - c);
  rod.rootFrame = exampleRootFrame(options, phi, azimuth);
  SuperHelix helix(rod, options.simulation, options.boundary);
  // Start draped over the sphere: bend towards its centre with curvature 1/R until t points down.
  const double th = options.rootAngle * std::numbers::pi / 180.0;
  std::vector<double> q = helix.bentCoordinates(c - rod.root, 1.0 / options.boundary.radius,
                                                options.boundary.radius * (std::numbers::pi - th));
  helix.solveStatic(q);
  return helix.centerline(q, options.pointsPerStrand);
}

Hairstyle exampleStrandsAtAzimuth(const ExampleDatabase& db, const ExampleDatabaseOptions& options,
                                  double azimuth) {
  const Eigen::Matrix3f R =
      Eigen::AngleAxisd(azimuth, Eigen::Vector3d::UnitY()).toRotationMatrix().cast<float>();
  const Vec3f c = options.boundary.centre.cast<float>();
  Hairstyle out = db.strands;
  for (Vec3f& p : out.points()) p = c + R * (p - c);
  return out;
}

std::uint64_t exampleDatabaseHash(const ExampleDatabaseParams& p, const ExampleDatabaseOptions& o) {
  Fnv f;
  f.add(kFormatVersion);
  f.add(kAlgorithmVersion);
  f.add(p.kappa1Rest);
  f.add(p.stiffness);
  const SuperHelixOptions& s = o.simulation;
  f.add(s.elementCount);
  f.add(s.elementGrowth);
  f.add(s.twistWeight);
  f.add(s.gravityWeight);
  f.add(s.collisionWeight);
  f.add(s.gravity.x());
  f.add(s.gravity.y());
  f.add(s.gravity.z());
  f.add(s.collisionSamplesPerElement);
  f.add(s.contactSmoothing);
  f.add(s.maxIterations);
  f.add(s.gradientTolerance);
  f.add(s.functionTolerance);
  f.add(static_cast<int>(o.boundary.kind));
  f.add(o.boundary.centre.x());
  f.add(o.boundary.centre.y());
  f.add(o.boundary.centre.z());
  f.add(o.boundary.radius);
  f.add(o.rootAngle);
  f.add(o.twistRest);
  f.add(o.phiSamples);
  f.add(o.lengthMin);
  f.add(o.lengthMax);
  f.add(o.lengthSamples);
  f.add(o.pointsPerStrand);
  return f.h;
}

std::vector<ExampleDatabase> simulateExampleDatabases(const std::vector<ExampleDatabaseParams>& params,
                                                      const ExampleDatabaseOptions& options,
                                                      Progress& progress) {
  validate(options);
  const int P = options.phiSamples, nL = options.lengthSamples, n = options.pointsPerStrand;
  // Mirror symmetry (see the header): phi and pi - phi give mirror images (x -> -x). On the grid
  // phi_i = 2 pi i / P (P even) the partner of i is (P/2 - i) mod P; simulate the smaller index.
  std::vector<int> simulated, mirrorOf(P, -1);
  for (int i = 0; i < P; ++i) {
    const int m = P % 2 == 0 ? ((P / 2 - i) % P + P) % P : i;
    if (m < i) {
      mirrorOf[m] = i;
    } else {
      simulated.push_back(i);
    }
  }
  const std::size_t perDb = static_cast<std::size_t>(nL) * simulated.size();
  const std::size_t tasks = perDb * params.size();
  const std::size_t strandsPerDb = static_cast<std::size_t>(nL) * P;

  std::vector<std::vector<Vec3f>> points(params.size());
  for (auto& v : points) v.assign(strandsPerDb * n, Vec3f::Zero());
  const float cx = static_cast<float>(options.boundary.centre.x());

  auto run = [&](std::size_t t) {
    const std::size_t d = t / perDb, rem = t % perDb;
    const int iL = static_cast<int>(rem / simulated.size());
    const int iPhi = simulated[rem % simulated.size()];
    const auto line = simulateExampleStrand(params[d], options, samplePhi(options, iPhi), sampleLength(options, iL));
    Vec3f* dst = points[d].data() + (static_cast<std::size_t>(iL) * P + iPhi) * n;
    for (int j = 0; j < n; ++j) dst[j] = line[j].cast<float>();
    if (mirrorOf[iPhi] >= 0) {
      Vec3f* m = points[d].data() + (static_cast<std::size_t>(iL) * P + mirrorOf[iPhi]) * n;
      for (int j = 0; j < n; ++j) m[j] = Vec3f(2.f * cx - dst[j].x(), dst[j].y(), dst[j].z());
    }
  };

  const std::size_t block = 64;
  for (std::size_t begin = 0; begin < tasks; begin += block) {
    progress.checkCancelled();
    progress.report(static_cast<double>(begin) / std::max<std::size_t>(tasks, 1), "simulating example strands");
    const std::size_t end = std::min(tasks, begin + block);
    tbb::parallel_for(begin, end, [&](std::size_t t) { run(t); });
  }
  progress.report(1.0, "simulating example strands");

  std::vector<ExampleDatabase> out(params.size());
  std::vector<std::uint32_t> offsets(strandsPerDb + 1);
  for (std::size_t i = 0; i <= strandsPerDb; ++i) offsets[i] = static_cast<std::uint32_t>(i * n);
  for (std::size_t d = 0; d < params.size(); ++d) {
    ExampleDatabase& db = out[d];
    db.params = params[d];
    db.hash = exampleDatabaseHash(params[d], options);
    db.strands.assign(std::move(points[d]), offsets);
    db.info.resize(strandsPerDb);
    for (int iL = 0; iL < nL; ++iL)
      for (int iPhi = 0; iPhi < P; ++iPhi)
        db.info[static_cast<std::size_t>(iL) * P + iPhi] = {static_cast<float>(samplePhi(options, iPhi)),
                                                           static_cast<float>(sampleLength(options, iL))};
  }
  return out;
}

void writeExampleDatabase(const std::string& path, const ExampleDatabase& db) {
  const std::size_t strands = db.strands.strandCount();
  if (db.info.size() != strands) throw std::invalid_argument("writeExampleDatabase: info/strand count mismatch");
  const std::size_t n = strands ? db.strands.strandSize(0) : 0;
  for (std::size_t i = 0; i < strands; ++i)
    if (db.strands.strandSize(i) != n)
      throw std::invalid_argument("writeExampleDatabase: strands must have equal point counts");
  std::string out;
  out.reserve(48 + strands * 8 + db.strands.pointCount() * 12 + 8);
  out.append(kMagic, sizeof kMagic);
  put(out, kFormatVersion);
  put(out, db.hash);
  put(out, db.params.kappa1Rest);
  put(out, db.params.stiffness);
  put(out, static_cast<std::uint32_t>(strands));
  put(out, static_cast<std::uint32_t>(n));
  for (const auto& s : db.info) {
    put(out, s.phi);
    put(out, s.length);
  }
  for (const Vec3f& p : db.strands.points()) {
    put(out, p.x());
    put(out, p.y());
    put(out, p.z());
  }
  Fnv f;
  f.bytes(out.data(), out.size());
  put(out, f.h);
  writeFileAtomically(path, out);
}

ExampleDatabase readExampleDatabase(const std::string& path, std::uint64_t expectedHash) {
  const std::string bytes = readWholeFile(path);
  ByteCursor cur(bytes, path);
  cur.need(sizeof kMagic, "magic");
  if (std::memcmp(cur.data(), kMagic, sizeof kMagic) != 0) cur.fail("not an example database (bad magic)");
  cur.skip(sizeof kMagic, "magic");
  const std::size_t versionAt = cur.offset();
  const auto version = cur.read<std::uint32_t>("version");
  if (version != kFormatVersion)
    cur.fail("unsupported example database version " + std::to_string(version), versionAt);
  const std::size_t hashAt = cur.offset();
  ExampleDatabase db;
  db.hash = cur.read<std::uint64_t>("parameter hash");
  if (db.hash != expectedHash) cur.fail("made with different simulation parameters (hash mismatch)", hashAt);
  db.params.kappa1Rest = cur.read<double>("kappa1 rest");
  db.params.stiffness = cur.read<double>("stiffness");
  const std::size_t countAt = cur.offset();
  const auto strands = cur.read<std::uint32_t>("strand count");
  const auto n = cur.read<std::uint32_t>("points per strand");
  if (strands > 0 && n < 2) cur.fail("points per strand must be at least 2", countAt + 4);
  const std::uint64_t need = static_cast<std::uint64_t>(strands) * 8 + static_cast<std::uint64_t>(strands) * n * 12 + 8;
  if (need != cur.remaining())
    cur.fail("size does not match " + std::to_string(strands) + " strands of " + std::to_string(n) +
                 " points (expected " + std::to_string(need) + " more bytes, found " +
                 std::to_string(cur.remaining()) + ")",
             countAt);
  {
    Fnv f;
    f.bytes(bytes.data(), bytes.size() - 8);
    std::uint64_t stored;
    std::memcpy(&stored, bytes.data() + bytes.size() - 8, 8);
    if (stored != f.h) cur.fail("checksum mismatch (file is corrupted)", bytes.size() - 8);
  }
  db.info.resize(strands);
  for (auto& s : db.info) {
    const std::size_t at = cur.offset();
    s.phi = cur.read<float>("phi");
    s.length = cur.read<float>("length");
    if (!std::isfinite(s.phi) || !(s.length > 0)) cur.fail("invalid strand parameters", at);
  }
  std::vector<Vec3f> pts(static_cast<std::size_t>(strands) * n);
  for (auto& p : pts) {
    const std::size_t at = cur.offset();
    for (int k = 0; k < 3; ++k) p[k] = cur.read<float>("point");
    if (!p.allFinite()) cur.fail("non-finite point", at);
  }
  std::vector<std::uint32_t> offsets(strands + 1);
  for (std::size_t i = 0; i <= strands; ++i) offsets[i] = static_cast<std::uint32_t>(i * n);
  db.strands.assign(std::move(pts), std::move(offsets));
  return db;
}

std::string exampleDatabaseFileName(const ExampleDatabaseParams& p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "examples_c%.2f_k%.1f.hdb", p.kappa1Rest, p.stiffness);
  return buf;
}

std::vector<ExampleDatabase> loadOrSimulateExampleDatabases(const std::string& cacheDir,
                                                            const std::vector<ExampleDatabaseParams>& params,
                                                            const ExampleDatabaseOptions& options,
                                                            Progress& progress, ExampleCacheStats* stats) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(cacheDir, ec);
  if (ec) throwInputError(cacheDir, "cannot create the cache folder: " + ec.message());
  ExampleCacheStats st;
  std::vector<ExampleDatabase> out(params.size());
  std::vector<ExampleDatabaseParams> missing;
  std::vector<std::size_t> missingIndex;
  for (std::size_t i = 0; i < params.size(); ++i) {
    const std::string file = (fs::path(cacheDir) / exampleDatabaseFileName(params[i])).string();
    if (fs::exists(file)) {
      try {
        out[i] = readExampleDatabase(file, exampleDatabaseHash(params[i], options));
        ++st.loaded;
        continue;
      } catch (const InputError& e) {
        logWarning("example database cache rejected, simulating again: ", e.what());
        ++st.rejected;
      }
    }
    missing.push_back(params[i]);
    missingIndex.push_back(i);
  }
  if (!missing.empty()) {
    auto sims = simulateExampleDatabases(missing, options, progress);
    for (std::size_t j = 0; j < sims.size(); ++j) {
      const std::size_t i = missingIndex[j];
      writeExampleDatabase((fs::path(cacheDir) / exampleDatabaseFileName(params[i])).string(), sims[j]);
      out[i] = std::move(sims[j]);
      ++st.simulated;
    }
  }
  if (stats) *stats = st;
  return out;
}

std::string defaultExampleCacheDir() {
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return std::string(x) + "/hairdig/examples";
  if (const char* h = std::getenv("HOME"); h && *h) return std::string(h) + "/.cache/hairdig/examples";
  return ".hairdig-cache/examples";
}

}  // namespace hairdig
