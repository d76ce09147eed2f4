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

namespace {

void writeStrandFileWith(const std::string& path, const Hairstyle& hs, LengthUnit units, UpAxis up,
                         const GroomAttributes& groom) {
  const std::string ext = lowercaseExtension(path);
  if (up == UpAxis::Z && ext != ".abc" && ext != ".usda")
    throwInputError(path, "cannot record a z up axis in " + ext + " (only .abc and .usda record one); write it y up");
  if (ext == ".hair") return writeHairFile(path, hs, units);
  if (ext == ".data") return writeDataFile(path, convertUnits(hs, units, LengthUnit::Metre));
  if (ext == ".obj") return writeObjPolylines(path, hs, units);
  if (ext == ".abc") return writeAlembicCurves(path, hs, units, groom, up);
  if (ext == ".usda")
    return writeUsdaCurves(path, hs, units, static_cast<float>(0.07 / millimetresPer(units)), up);
  throwInputError(path, "unknown strand format \"" + ext + "\" (writable: " + extensionList(strandWriteExtensions()) + ")");
}

}  // namespace

void writeStrandFile(const std::string& path, const Hairstyle& hs, LengthUnit units, UpAxis up) {
  writeStrandFileWith(path, hs, units, up, {});
}

Hairstyle toFileFrame(const Hairstyle& mm, LengthUnit to, UpAxis up) {
  if (to == LengthUnit::Millimetre && up == UpAxis::Y) return mm;
  const double s = 1.0 / millimetresPer(to);
  Hairstyle out = mm;
  for (auto& p : out.points()) {
    const double x = s * double(p.x()), y = s * double(p.y()), z = s * double(p.z());
    p = up == UpAxis::Z ? Vec3f(float(x), float(-z), float(y)) : Vec3f(float(x), float(y), float(z));
  }
  if (to != LengthUnit::Millimetre)
    for (auto& t : out.thickness()) t = float(s * double(t));
  return out;
}

namespace {

// A file's raw strands in hairdig millimetres, y up: the options, else what the file records,
// else the format's preset.
Hairstyle toMillimetres(const StrandFile& f, const std::string& path, const ImportOptions& options) {
  const LengthUnit units = options.units ? *options.units : f.units;
  const UpAxis up = options.up ? *options.up : f.up;
  Hairstyle mm = convertUnits(f.hairstyle, units, LengthUnit::Millimetre, up);
  const char* why = options.units ? "as asked" : (f.unitsKnown ? "recorded in the file" : "the format's preset");
  logDebug(path, ": ", mm.strandCount(), " strands, ", mm.pointCount(), " points, read as ", lengthUnitName(units),
           " (", why, "), ", upAxisName(up), " up");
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

}  // namespace

Hairstyle loadHairstyle(const std::string& path, const ImportOptions& options) {
  return toMillimetres(readStrandFile(path, options.pointsPerStrand), path, options);
}

LengthUnit nativeUnits(const std::string& path) {
  // Alembic grooms travel in centimetres (Unreal's importer and Maya assume them); .data is metres.
  const std::string ext = lowercaseExtension(path);
  if (ext == ".abc") return LengthUnit::Centimetre;
  if (ext == ".data") return LengthUnit::Metre;
  return LengthUnit::Millimetre;
}

void saveHairstyle(const std::string& path, const Hairstyle& mm, const ExportOptions& options) {
  const LengthUnit units = options.units.value_or(nativeUnits(path));
  if (lowercaseExtension(path) == ".data") {
    if (units != LengthUnit::Metre)
      throwInputError(path, std::string("a .data file is metres by definition; cannot write it in ") +
                                lengthUnitName(units));
    if (options.up == UpAxis::Z) throwInputError(path, "a .data file is y up by definition; cannot write it z up");
    return writeStrandFile(path, mm, LengthUnit::Millimetre);  // scaled to metres by the writer
  }
  writeStrandFileWith(path, toFileFrame(mm, units, options.up), units, options.up, options.groom);
}

void convertStrands(const std::string& in, const std::string& out, const ImportOptions& options,
                    const std::function<void(Hairstyle&)>& edit) {
  convertStrands(in, out, options, ExportOptions{}, edit);
}

void convertStrands(const std::string& in, const std::string& out, const ImportOptions& options,
                    const ExportOptions& exportOptions, const std::function<void(Hairstyle&)>& edit) {
  const std::string outExt = lowercaseExtension(out);
  if (!isStrandFormat(out))
    throwInputError(out, "unknown strand format \"" + outExt + "\" (writable: " + extensionList(strandWriteExtensions()) + ")");
  StrandFile f = readStrandFile(in, options.pointsPerStrand);
  const bool exportAsked = exportOptions.units || exportOptions.up != UpAxis::Y;
  if (options.units || options.up || f.up != UpAxis::Y || exportAsked) {
    Hairstyle mm = toMillimetres(f, in, options);
    if (edit) edit(mm);
    saveHairstyle(out, mm, exportOptions);
    return;
  }
  if (edit) edit(f.hairstyle);
  // Raw coordinates and units pass through; writeStrandFile scales only for fixed-unit .data.
  writeStrandFile(out, f.hairstyle, f.units);
}

}  // namespace hairdig
