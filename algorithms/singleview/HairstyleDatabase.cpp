#include "algorithms/singleview/HairstyleDatabase.h"

#include "algorithms/common/OrientationField.h"
#include "algorithms/common/BuildHash.h"
#include "algorithms/common/Random.h"
#include "algorithms/common/ScalpSampler.h"
#include "algorithms/common/StrandGrower.h"
#include "algorithms/common/StrandOccupancy.h"
#include "algorithms/singleview/StandardHead.h"
#include "algorithms/scene/DefaultHead.h"
#include "io/AtomicFile.h"
#include "io/ByteCursor.h"
#include "model/Error.h"
#include "model/Log.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

namespace hairdig {

namespace {

constexpr char kMagic[8] = {'H', 'D', 'H', 'S', 'D', 'B', '\r', '\n'};
constexpr std::uint32_t kVersion = 1;
// Bumped whenever the build code changes its results (part of the default database hash).
constexpr std::uint64_t kBuildRevision = 3;


// Cells the strands pass through, dilated: 1 inside the hair volume, 0 outside.
ScalarGrid hairVolume(const Hairstyle& hair, const Eigen::AlignedBox3f& box, float voxel, int dilation) {
  const Eigen::Vector3f ext = box.sizes();
  ScalarGrid g(int(std::ceil(ext.x() / voxel)) + 1, int(std::ceil(ext.y() / voxel)) + 1,
               int(std::ceil(ext.z() / voxel)) + 1, box.min(), voxel, 0.f);
  markStrandOccupancy(hair, g, dilation);
  return g;
}

template <class T>
void put(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof(T));
}

}  // namespace

std::uint64_t databaseOptionsHash(const HairstyleDatabaseOptions& o) {
  std::uint64_t h = hashMix(0x48444253ull, kBuildRevision);
  h = hashMix(h, o.resamplePoints);
  h = hashMixFloat(h, o.fieldVoxelMm);
  h = hashMix(h, std::uint64_t(o.occupancyDilation));
  h = hashMix(h, o.regrowStrands);
  h = hashMix(h, o.storedStrands);
  h = hashMix(h, o.storedPoints);
  h = hashMixFloat(h, o.growStepMm);
  h = hashMix(h, o.mirror);
  return hashMix(h, o.seed);
}

std::uint32_t headFingerprint(const HeadModel& head) {
  std::uint64_t h = hashMix(head.mesh.vertices.size(), head.mesh.faces.size());
  Eigen::AlignedBox3f b;
  for (const auto& v : head.mesh.vertices) b.extend(head.transform.apply(v));
  if (!b.isEmpty())
    for (int i = 0; i < 3; ++i) {
      h = hashMix(h, std::uint64_t(std::llround(b.min()[i] * 10)));
      h = hashMix(h, std::uint64_t(std::llround(b.max()[i] * 10)));
    }
  return std::uint32_t(h ^ (h >> 32));
}

DatabaseExample buildDatabaseExample(const Hairstyle& sourceIn, const std::string& name, const HeadModel& head,
                                     const HairstyleDatabaseOptions& o, std::uint64_t exampleSeed, Progress& progress) {
  if (o.resamplePoints < 2 || o.storedPoints < 2 || o.storedStrands < 1 || o.regrowStrands < 1 || !(o.fieldVoxelMm > 0))
    throw InputError("hairstyle database: invalid build options");
  Hairstyle source;
  for (std::size_t i = 0; i < sourceIn.strandCount(); ++i)
    if (sourceIn.strandSize(i) >= 2 && sourceIn.strandLength(i) > 1e-3f) source.addStrand(sourceIn.strand(i));
  if (source.empty()) throw InputError(name + ": no strand with two or more distinct points");
  source.resample(o.resamplePoints);

  Eigen::AlignedBox3f box = hairBox(head);
  Vec3f lo, hi;
  source.bounds(lo, hi);
  box.extend(lo - Vec3f::Constant(2 * o.fieldVoxelMm));
  box.extend(hi + Vec3f::Constant(2 * o.fieldVoxelMm));

  SubProgress fieldProgress(progress, 0.0, 0.5, "orientation field");
  OrientationFieldOptions fo;
  fo.voxelMm = o.fieldVoxelMm;
  fo.directed = true;
  const OrientationField field = buildOrientationFieldFromStrands(source, box, fo, fieldProgress);
  const ScalarGrid volume = hairVolume(source, box, o.fieldVoxelMm, o.occupancyDilation);
  const auto sdf = headSignedDistance(head);

  const std::vector<ScalpSample> roots = sampleScalp(head, o.regrowStrands, exampleSeed);
  std::vector<GrowSeed> seeds(roots.size());
  for (std::size_t i = 0; i < roots.size(); ++i) seeds[i].position = roots[i].position + 0.5f * roots[i].normal;
  StrandGrowerOptions go;
  go.stepMm = o.growStepMm;
  go.resampleTo = o.storedPoints;
  go.minLengthMm = 4.f;
  GrowInputs gi;
  gi.field = &field;
  gi.occupancy = &volume;
  gi.headSignedDistance = sdf.get();
  SubProgress growProgress(progress, 0.5, 1.0, "regrowing strands");
  Hairstyle grown = growStrands(gi, seeds, go, growProgress);
  if (grown.empty()) throw InputError(name + ": no strand could be regrown from the scalp (is the style aligned to the standard head?)");

  DatabaseExample e;
  e.name = name;
  const std::size_t keep = std::min(o.storedStrands, grown.strandCount());
  e.strands.reserve(keep, keep * o.storedPoints);
  for (std::size_t i = 0; i < keep; ++i) {
    const auto s = grown.strand(i);
    if (s.size() == o.storedPoints) {
      e.strands.addStrand(s);
    } else {
      const auto r = resamplePolyline(s, o.storedPoints);
      e.strands.addStrand(r);
    }
  }
  return e;
}

DatabaseExample mirrorExample(const DatabaseExample& e) {
  DatabaseExample m;
  m.name = e.name + " (mirrored)";
  m.mirrored = true;
  m.strands = e.strands;
  for (auto& p : m.strands.points()) p.x() = -p.x();
  return m;
}

HairstyleDatabase buildDatabaseFromFolder(const std::string& folder, const ImportOptions& import, const HeadModel& head,
                                          const HairstyleDatabaseOptions& options, Progress& progress) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw InputError(folder + ": not a folder");
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(folder, ec))
    if (entry.is_regular_file() && isStrandFormat(entry.path().string())) {
      const std::string ext = entry.path().extension().string();
      bool readable = false;
      for (const auto& r : strandReadExtensions()) readable |= (r == ext);
      if (readable) files.push_back(entry.path().string());
    }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError(folder + ": contains no strand file (.hair, .data, .obj)");

  HairstyleDatabase db;
  db.headFingerprint = headFingerprint(head);
  std::uint64_t h = databaseOptionsHash(options);
  h = hashMix(h, import.up ? std::uint64_t(*import.up) : std::uint64_t(0));
  h = hashMix(h, import.units ? std::uint64_t(*import.units) + 1 : 0);
  for (std::size_t i = 0; i < files.size(); ++i) {
    progress.checkCancelled();
    SubProgress sp(progress, double(i) / files.size(), double(i + 1) / files.size(),
                   "example " + std::to_string(i + 1) + "/" + std::to_string(files.size()));
    const Hairstyle source = loadHairstyle(files[i], import);
    const std::string name = fs::path(files[i]).stem().string();
    h = hashMixString(h, name);
    h = hashMix(h, source.pointCount());
    db.examples.push_back(buildDatabaseExample(source, name, head, options, hashMix(options.seed, i), sp));
  }
  if (options.mirror) {
    const std::size_t n = db.examples.size();
    for (std::size_t i = 0; i < n; ++i) db.examples.push_back(mirrorExample(db.examples[i]));
  }
  db.hash = h;
  return db;
}

void writeHairstyleDatabase(const std::string& path, const HairstyleDatabase& db) {
  std::vector<const DatabaseExample*> stored;
  bool mirrored = false;
  for (const auto& e : db.examples) {
    if (e.mirrored) mirrored = true;
    else stored.push_back(&e);
  }
  std::string out(kMagic, 8);
  put(out, kVersion);
  put(out, db.hash);
  put(out, std::uint32_t(mirrored ? 1 : 0));
  put(out, std::uint32_t(stored.size()));
  put(out, db.headFingerprint);
  for (const DatabaseExample* e : stored) {
    put(out, std::uint32_t(e->name.size()));
    out += e->name;
    const std::uint32_t n = std::uint32_t(e->strands.strandCount());
    const std::uint32_t m = n ? std::uint32_t(e->strands.strandSize(0)) : 0;
    for (std::size_t i = 0; i < n; ++i)
      if (e->strands.strandSize(i) != m) throw std::invalid_argument("writeHairstyleDatabase: strands of unequal size");
    put(out, n);
    put(out, m);
    out.append(reinterpret_cast<const char*>(e->strands.points().data()), e->strands.pointCount() * sizeof(Vec3f));
  }
  writeFileAtomically(path, out);
}

HairstyleDatabase readHairstyleDatabase(const std::string& path, std::optional<std::uint64_t> expectedHash) {
  const std::string bytes = readWholeFile(path);
  ByteCursor cur(bytes, path);
  cur.need(8, "magic");
  if (std::memcmp(cur.data(), kMagic, 8) != 0) cur.fail("not a hairdig hairstyle database (bad magic)");
  cur.skip(8, "magic");
  const std::size_t versionAt = cur.offset();
  const auto version = cur.read<std::uint32_t>("version");
  if (version != kVersion)
    cur.fail("hairstyle database version " + std::to_string(version) + " is not supported (expected " +
                 std::to_string(kVersion) + ")",
             versionAt);
  HairstyleDatabase db;
  const std::size_t hashAt = cur.offset();
  db.hash = cur.read<std::uint64_t>("hash");
  if (expectedHash && db.hash != *expectedHash) cur.fail("built with different parameters (hash mismatch)", hashAt);
  const auto flags = cur.read<std::uint32_t>("flags");
  const std::size_t countAt = cur.offset();
  const auto count = cur.read<std::uint32_t>("example count");
  cur.checkCount(count, 12, "example count", countAt);
  if (count == 0) cur.fail("the database holds no example", countAt);
  db.headFingerprint = cur.read<std::uint32_t>("head fingerprint");
  for (std::uint32_t i = 0; i < count; ++i) {
    DatabaseExample e;
    const std::size_t nameAt = cur.offset();
    const auto len = cur.read<std::uint32_t>("name length");
    cur.checkCount(len, 1, "name length", nameAt);
    e.name.assign(cur.data(), len);
    cur.skip(len, "name");
    const std::size_t nAt = cur.offset();
    const auto n = cur.read<std::uint32_t>("strand count");
    const auto m = cur.read<std::uint32_t>("points per strand");
    if (n == 0 || m < 2 || m > 65535) cur.fail("example " + std::to_string(i) + " has an invalid strand layout", nAt);
    cur.checkCount(std::uint64_t(n) * m, 12, "point count", nAt);
    std::vector<Vec3f> pts(std::size_t(n) * m);
    const std::size_t ptsAt = cur.offset();
    std::memcpy(static_cast<void*>(pts.data()), cur.data(), pts.size() * sizeof(Vec3f));
    cur.skip(pts.size() * sizeof(Vec3f), "points");
    for (std::size_t k = 0; k < pts.size(); ++k)
      if (!pts[k].allFinite()) cur.fail("non-finite point coordinate", ptsAt + k * sizeof(Vec3f));
    std::vector<std::uint32_t> offsets(n + 1);
    for (std::uint32_t s = 0; s <= n; ++s) offsets[s] = s * m;
    e.strands.assign(std::move(pts), std::move(offsets));
    db.examples.push_back(std::move(e));
  }
  if (!cur.atEnd()) cur.fail("unexpected bytes after the last example");
  if (flags & 1u)
    for (std::uint32_t i = 0; i < count; ++i) db.examples.push_back(mirrorExample(db.examples[i]));
  return db;
}

}  // namespace hairdig
