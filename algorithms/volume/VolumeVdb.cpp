#include "algorithms/volume/VolumeVdb.h"

#include "model/Error.h"

#include <openvdb/io/File.h>
#include <openvdb/openvdb.h>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <stdexcept>

namespace hairdig {

namespace {

constexpr std::int32_t kVdbMagic = 0x56444220;  // "VDB " as a little-endian int32 at byte 0

void initOpenVdb() {
  static std::once_flag once;
  std::call_once(once, [] { openvdb::initialize(); });
}

openvdb::math::Transform::Ptr makeTransform(const ScalarGrid& g) {
  auto xf = openvdb::math::Transform::createLinearTransform(double(g.voxelSize()));
  xf->postTranslate(openvdb::Vec3d(g.origin().x(), g.origin().y(), g.origin().z()));
  return xf;
}

void addCommonMeta(openvdb::GridBase& grid, float voxel) {
  grid.insertMeta("units", openvdb::StringMetadata("mm"));
  grid.insertMeta("voxel_size_mm", openvdb::FloatMetadata(voxel));
}

}  // namespace

void writeHairVolumeVdb(const std::string& path, const HairVolume& volume) {
  initOpenVdb();
  const ScalarGrid& occ = volume.occupancy;
  const VectorGrid& flow = volume.flow;
  if (occ.size() == 0) throw std::invalid_argument("writeHairVolumeVdb: empty volume");
  if (flow.nx() != occ.nx() || flow.ny() != occ.ny() || flow.nz() != occ.nz() || flow.origin() != occ.origin() ||
      flow.voxelSize() != occ.voxelSize())
    throw std::invalid_argument("writeHairVolumeVdb: occupancy and flow grids differ");
  auto occGrid = openvdb::FloatGrid::create(0.f);
  auto flowGrid = openvdb::Vec3SGrid::create(openvdb::Vec3s(0.f, 0.f, 0.f));
  occGrid->setName("occupancy");
  occGrid->setGridClass(openvdb::GRID_FOG_VOLUME);
  flowGrid->setName("flow");
  flowGrid->setVectorType(openvdb::VEC_INVARIANT);
  occGrid->setTransform(makeTransform(occ));
  flowGrid->setTransform(makeTransform(occ));
  addCommonMeta(*occGrid, occ.voxelSize());
  addCommonMeta(*flowGrid, occ.voxelSize());
  {
    auto oa = occGrid->getAccessor();
    auto fa = flowGrid->getAccessor();
    for (int z = 0; z < occ.nz(); ++z)
      for (int y = 0; y < occ.ny(); ++y)
        for (int x = 0; x < occ.nx(); ++x) {
          const openvdb::Coord c(x, y, z);
          const float o = occ.at(x, y, z);
          if (o != 0.f) oa.setValue(c, o);
          const Vec3f& f = flow.at(x, y, z);
          if (f != Vec3f::Zero()) fa.setValue(c, openvdb::Vec3s(f.x(), f.y(), f.z()));
        }
  }
  openvdb::MetaMap meta;
  meta.insertMeta("creator", openvdb::StringMetadata("hairdig"));
  meta.insertMeta("units", openvdb::StringMetadata("mm"));
  meta.insertMeta("voxel_size_mm", openvdb::FloatMetadata(occ.voxelSize()));
  meta.insertMeta("hairdig_resolution", openvdb::Vec3IMetadata(openvdb::Vec3i(occ.nx(), occ.ny(), occ.nz())));
  openvdb::GridPtrVec grids{occGrid, flowGrid};
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  // Written twice: the second pass records the byte size of the first (same length, the value is
  // a fixed-size int64), so the reader detects truncation that OpenVDB itself would not notice.
  std::error_code ec;
  std::uintmax_t bytes = 0;
  for (int pass = 0; pass < 2; ++pass) {
    meta.insertMeta("hairdig_file_bytes", openvdb::Int64Metadata(std::int64_t(bytes)));
    try {
      openvdb::io::File file(tmp);
      file.write(grids, meta);
      file.close();
    } catch (const openvdb::Exception& e) {
      std::filesystem::remove(tmp, ec);
      throw std::runtime_error(path + ": cannot write OpenVDB file: " + e.what());
    }
    const std::uintmax_t size = std::filesystem::file_size(tmp, ec);
    if (ec || (pass == 1 && size != bytes)) {
      std::filesystem::remove(tmp, ec);
      throw std::runtime_error(path + ": cannot write OpenVDB file (size check failed)");
    }
    bytes = size;
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error(path + ": cannot rename the temporary file into place");
  }
}

namespace {

// Cell geometry of a grid's transform: voxel size and the world position of index (0,0,0).
struct Geometry {
  double voxel = 0;
  openvdb::Vec3d origin;
};

Geometry checkTransform(const std::string& path, const openvdb::GridBase& grid) {
  const openvdb::math::Transform& xf = grid.transform();
  if (!xf.isLinear()) throwInputError(path, "grid '" + grid.getName() + "' has a non-linear (frustum) transform");
  const openvdb::Vec3d o = xf.indexToWorld(openvdb::Vec3d(0, 0, 0));
  const openvdb::Vec3d ex = xf.indexToWorld(openvdb::Vec3d(1, 0, 0)) - o;
  const openvdb::Vec3d ey = xf.indexToWorld(openvdb::Vec3d(0, 1, 0)) - o;
  const openvdb::Vec3d ez = xf.indexToWorld(openvdb::Vec3d(0, 0, 1)) - o;
  const double v = ex.length();
  if (!std::isfinite(v) || !(v > 0) || !std::isfinite(o.x()) || !std::isfinite(o.y()) || !std::isfinite(o.z()))
    throwInputError(path, "grid '" + grid.getName() + "' has an invalid transform");
  const double tol = 1e-6 * v;
  if (std::abs(ex.y()) > tol || std::abs(ex.z()) > tol || std::abs(ey.x()) > tol || std::abs(ey.z()) > tol ||
      std::abs(ez.x()) > tol || std::abs(ez.y()) > tol || ex.x() <= 0 || ey.y() <= 0 || ez.z() <= 0 ||
      std::abs(ey.y() - v) > tol || std::abs(ez.z() - v) > tol)
    throwInputError(path, "grid '" + grid.getName() +
                              "' is not axis-aligned with cubic voxels (rotated, mirrored or non-uniform transform)");
  return {v, o};
}

openvdb::CoordBBox activeBox(const openvdb::GridBase& g) { return g.evalActiveVoxelBoundingBox(); }

template <typename GridT, typename Fn>
void forEachActiveVoxel(const GridT& grid, Fn&& fn) {
  for (auto it = grid.cbeginValueOn(); it; ++it) {
    if (it.isVoxelValue()) {
      fn(it.getCoord(), *it);
    } else {
      openvdb::CoordBBox bb;
      it.getBoundingBox(bb);
      for (auto c = bb.begin(); c; ++c) fn(*c, *it);
    }
  }
}

}  // namespace

HairVolume readHairVolumeVdb(const std::string& path, const VdbReadOptions& options) {
  initOpenVdb();
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) throwInputError(path, "cannot open");
    std::array<char, 8> head{};
    in.read(head.data(), head.size());
    if (in.gcount() < 8) throwInputError(path, "truncated OpenVDB header", in.gcount());
    std::int32_t magic = 0;
    std::memcpy(&magic, head.data(), 4);
    if (magic != kVdbMagic) throwInputError(path, "not an OpenVDB file (no \"VDB \" magic number)", 0);
  }
  openvdb::FloatGrid::Ptr occGrid;
  openvdb::Vec3SGrid::Ptr flowGrid;
  openvdb::MetaMap::Ptr meta;
  try {
    openvdb::io::File file(path);
    file.open(false);
    meta = file.getMetadata();
    for (const char* name : {"occupancy", "flow"})
      if (!file.hasGrid(name)) throwInputError(path, std::string("no grid named '") + name + "'");
    openvdb::GridBase::Ptr o = file.readGrid("occupancy");
    openvdb::GridBase::Ptr f = file.readGrid("flow");
    file.close();
    occGrid = openvdb::gridPtrCast<openvdb::FloatGrid>(o);
    flowGrid = openvdb::gridPtrCast<openvdb::Vec3SGrid>(f);
    if (!occGrid) throwInputError(path, "grid 'occupancy' is of type " + o->type() + ", expected a float grid");
    if (!flowGrid) throwInputError(path, "grid 'flow' is of type " + f->type() + ", expected a vec3s grid");
  } catch (const openvdb::Exception& e) {
    throwInputError(path, std::string("cannot read OpenVDB data (truncated or corrupt?): ") + e.what());
  } catch (const std::ios_base::failure& e) {
    throwInputError(path, std::string("cannot read OpenVDB data (truncated?): ") + e.what());
  } catch (const std::bad_alloc&) {
    throwInputError(path, "cannot read OpenVDB data (corrupt sizes)");
  }
  if (auto sizeMeta = meta ? meta->getMetadata<openvdb::Int64Metadata>("hairdig_file_bytes") : nullptr) {
    std::error_code ec;
    const std::uintmax_t actual = std::filesystem::file_size(path, ec);
    if (!ec && sizeMeta->value() > 0 && actual != std::uintmax_t(sizeMeta->value()))
      throwInputError(path,
                      "truncated or extended: " + std::to_string(actual) + " bytes, the writer recorded " +
                          std::to_string(sizeMeta->value()),
                      (long long)std::min<std::uintmax_t>(actual, std::uintmax_t(sizeMeta->value())));
  }
  const Geometry go = checkTransform(path, *occGrid), gf = checkTransform(path, *flowGrid);
  if (std::abs(go.voxel - gf.voxel) > 1e-6 * go.voxel || (go.origin - gf.origin).length() > 1e-4 * go.voxel)
    throwInputError(path, "grids 'occupancy' and 'flow' have different transforms");
  openvdb::CoordBBox box;
  auto resMeta = meta ? meta->getMetadata<openvdb::Vec3IMetadata>("hairdig_resolution") : nullptr;
  if (resMeta) {
    const openvdb::Vec3i r = resMeta->value();
    for (int a = 0; a < 3; ++a)
      if (r[a] < 1 || r[a] > 4096)
        throwInputError(path, "hairdig_resolution " + std::to_string(r[a]) + " is out of range (1..4096)");
    box = openvdb::CoordBBox(openvdb::Coord(0, 0, 0), openvdb::Coord(r[0] - 1, r[1] - 1, r[2] - 1));
  } else {
    box = activeBox(*occGrid);
    box.expand(activeBox(*flowGrid));
    if (box.empty()) throwInputError(path, "the grids have no active voxel");
  }
  const openvdb::Coord dim = box.dim();
  const double cells = double(dim.x()) * dim.y() * dim.z();
  if (dim.x() < 1 || dim.y() < 1 || dim.z() < 1 || cells > double(options.maxCells) || dim.x() > 4096 ||
      dim.y() > 4096 || dim.z() > 4096)
    throwInputError(path, "absurd grid size " + std::to_string(dim.x()) + " x " + std::to_string(dim.y()) + " x " +
                              std::to_string(dim.z()));
  const openvdb::Vec3d o = occGrid->transform().indexToWorld(box.min());
  const Eigen::Vector3f origin(float(o.x()), float(o.y()), float(o.z()));
  HairVolume vol;
  vol.occupancy = ScalarGrid(dim.x(), dim.y(), dim.z(), origin, float(go.voxel), 0.f);
  vol.flow = VectorGrid(dim.x(), dim.y(), dim.z(), origin, float(go.voxel), Vec3f::Zero());
  const openvdb::Coord lo = box.min();
  bool outside = false, bad = false, range = false;
  forEachActiveVoxel(*occGrid, [&](const openvdb::Coord& c, float v) {
    if (!box.isInside(c)) {
      outside = true;
      return;
    }
    if (!std::isfinite(v)) bad = true;
    else if (v < 0.f || v > 1.f) range = true;
    vol.occupancy.at(c.x() - lo.x(), c.y() - lo.y(), c.z() - lo.z()) = v;
  });
  if (outside) throwInputError(path, "grid 'occupancy' has active voxels outside hairdig_resolution");
  if (bad) throwInputError(path, "grid 'occupancy' contains NaN or Inf");
  if (range) throwInputError(path, "grid 'occupancy' has values outside [0, 1]");
  const float bgOcc = occGrid->background();
  if (bgOcc != 0.f) throwInputError(path, "grid 'occupancy' has a non-zero background");
  forEachActiveVoxel(*flowGrid, [&](const openvdb::Coord& c, const openvdb::Vec3s& v) {
    if (!box.isInside(c)) {
      outside = true;
      return;
    }
    const Vec3f f(v.x(), v.y(), v.z());
    if (!f.allFinite()) {
      bad = true;
      return;
    }
    const float n = f.norm();
    vol.flow.at(c.x() - lo.x(), c.y() - lo.y(), c.z() - lo.z()) =
        (n > 0.f && std::abs(n - 1.f) > 1e-4f) ? Vec3f(f / n) : f;
  });
  if (outside) throwInputError(path, "grid 'flow' has active voxels outside hairdig_resolution");
  if (bad) throwInputError(path, "grid 'flow' contains NaN or Inf");
  return vol;
}

}  // namespace hairdig
