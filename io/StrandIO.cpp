#include "io/StrandIO.h"

#include "io/FileExtension.h"
#include "io/AlembicCurves.h"
#include "io/DataFile.h"
#include "io/HairFile.h"
#include "io/ObjPolylines.h"
#include "io/StrandPly.h"
#include "io/UsdaWriter.h"
#include "model/Error.h"
#include "model/Log.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace hairdig {

namespace {

std::string extensionList(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& e : v) s += (s.empty() ? "" : ", ") + e;
  return s;
}

}  // namespace

std::vector<std::string> strandReadExtensions() { return {".hair", ".data", ".obj", ".abc", ".ply"}; }
std::vector<std::string> strandWriteExtensions() { return {".hair", ".data", ".obj", ".usda", ".abc"}; }

bool isStrandFormat(const std::string& path) {
  const auto w = strandWriteExtensions();
  return std::find(w.begin(), w.end(), lowercaseExtension(path)) != w.end();
}

StrandFile readStrandFile(const std::string& path, std::size_t plyPointsPerStrand) {
  const std::string ext = lowercaseExtension(path);
  if (ext == ".ply") return readStrandPly(path, {plyPointsPerStrand});
  if (ext == ".hair") return readHairFile(path);
  if (ext == ".data") return readDataFile(path);
  if (ext == ".obj") return readObjPolylines(path);
  if (ext == ".abc") return readAlembicCurves(path);
  if (ext == ".usda") throwInputError(path, ".usda strands are write-only; read .hair, .data, .obj, .abc or .ply");
  throwInputError(path, "unknown strand format \"" + ext + "\" (readable: " + extensionList(strandReadExtensions()) + ")");
}

Hairstyle convertUnits(const Hairstyle& raw, LengthUnit from, LengthUnit to, UpAxis up) {
  if (from == to && up == UpAxis::Y) return raw;
  const double s = millimetresPer(from) / millimetresPer(to);
  Hairstyle out = raw;
  for (auto& p : out.points()) {
    const double x = s * double(p.x()), y = s * double(p.y()), z = s * double(p.z());
    p = up == UpAxis::Z ? Vec3f(float(x), float(z), float(-y)) : Vec3f(float(x), float(y), float(z));
  }
  if (from != to)
    for (auto& t : out.thickness()) t = float(s * double(t));
  return out;
}

void writeStrandFile(const std::string& path, const Hairstyle& hs, LengthUnit units) {
  const std::string ext = lowercaseExtension(path);
  if (ext == ".hair") return writeHairFile(path, hs, units);
  if (ext == ".data") return writeDataFile(path, convertUnits(hs, units, LengthUnit::Metre));
  if (ext == ".obj") return writeObjPolylines(path, hs, units);
  if (ext == ".abc") return writeAlembicCurves(path, hs, units);
  if (ext == ".usda")
    return writeUsdaCurves(path, hs, units, static_cast<float>(0.07 / millimetresPer(units)));
  throwInputError(path, "unknown strand format \"" + ext + "\" (writable: " + extensionList(strandWriteExtensions()) + ")");
}

Hairstyle loadHairstyle(const std::string& path, const ImportOptions& options) {
  StrandFile f = readStrandFile(path, options.pointsPerStrand);
  const LengthUnit units = options.units ? *options.units : f.units;
  Hairstyle mm = convertUnits(f.hairstyle, units, LengthUnit::Millimetre, options.up);
  const char* why = options.units ? "as asked" : (f.unitsKnown ? "recorded in the file" : "the format's preset");
  logDebug(path, ": ", mm.strandCount(), " strands, ", mm.pointCount(), " points, read as ", lengthUnitName(units),
           " (", why, ")");
  // A hairstyle is some 50-1500 mm across; far outside that the units are most likely wrong.
  Vec3f lo, hi;
  if (mm.bounds(lo, hi)) {
    const float extent = (hi - lo).maxCoeff();
    if (mm.pointCount() > 1 && (extent < 20.f || extent > 5000.f))
      logWarning(path, ": the hairstyle is ", extent, " mm across when read as ", lengthUnitName(units), " (", why,
                 "); if that is wrong, pass --units mm|cm|m");
  }
  return mm;
}

void saveHairstyle(const std::string& path, const Hairstyle& mm) {
  // Alembic grooms travel in centimetres (Unreal's importer and Maya assume them).
  if (lowercaseExtension(path) == ".abc")
    return writeStrandFile(path, convertUnits(mm, LengthUnit::Millimetre, LengthUnit::Centimetre), LengthUnit::Centimetre);
  writeStrandFile(path, mm, LengthUnit::Millimetre);
}

void convertStrands(const std::string& in, const std::string& out, const ImportOptions& options,
                    const std::function<void(Hairstyle&)>& edit) {
  const std::string outExt = lowercaseExtension(out);
  if (!isStrandFormat(out))
    throwInputError(out, "unknown strand format \"" + outExt + "\" (writable: " + extensionList(strandWriteExtensions()) + ")");
  if (options.units || options.up != UpAxis::Y) {
    Hairstyle mm = loadHairstyle(in, options);
    if (edit) edit(mm);
    saveHairstyle(out, mm);
    return;
  }
  StrandFile f = readStrandFile(in, options.pointsPerStrand);
  if (edit) edit(f.hairstyle);
  // Raw coordinates and units pass through; writeStrandFile scales only for fixed-unit .data.
  writeStrandFile(out, f.hairstyle, f.units);
}

}  // namespace hairdig
