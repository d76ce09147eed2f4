#include "io/UsdaWriter.h"

#include "io/AtomicFile.h"
#include "io/WriteCheck.h"

#include <charconv>

namespace hairdig {

namespace {

void num(std::string& out, float f) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof(buf), f);
  out.append(buf, r.ptr);
}

void vec(std::string& out, const Vec3f& p) {
  out += '(';
  num(out, p.x());
  out += ", ";
  num(out, p.y());
  out += ", ";
  num(out, p.z());
  out += ')';
}

}  // namespace

std::string serializeUsdaCurves(const Hairstyle& hs, LengthUnit units, float width, UpAxis up) {
  hs.checkInvariants();
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < hs.strandCount(); ++i)
    if (hs.strandSize(i) >= 2) keep.push_back(i);

  const char* mpu = units == LengthUnit::Metre ? "1" : units == LengthUnit::Centimetre ? "0.01" : "0.001";
  std::string out;
  out.reserve(512 + hs.pointCount() * (hs.hasColors() ? 64 : 36));
  out += "#usda 1.0\n(\n    defaultPrim = \"hair\"\n    metersPerUnit = ";
  out += mpu;
  out += up == UpAxis::Z ? "\n    upAxis = \"Z\"" : "\n    upAxis = \"Y\"";
  out += "\n    doc = \"hairdig strands\"\n)\n\n";
  out += "def BasisCurves \"hair\"\n{\n";
  out += "    uniform token type = \"linear\"\n";
  out += "    uniform token wrap = \"nonperiodic\"\n";

  out += "    int[] curveVertexCounts = [";
  for (std::size_t j = 0; j < keep.size(); ++j) {
    if (j) out += ", ";
    out += std::to_string(hs.strandSize(keep[j]));
  }
  out += "]\n";

  Vec3f lo = Vec3f::Zero(), hi = Vec3f::Zero();
  bool first = true;
  float maxWidth = width;
  for (std::size_t i : keep)
    for (std::size_t k = hs.strandBegin(i); k < hs.strandEnd(i); ++k) {
      const Vec3f& p = hs.points()[k];
      lo = first ? p : Vec3f(lo.cwiseMin(p));
      hi = first ? p : Vec3f(hi.cwiseMax(p));
      first = false;
      if (hs.hasThickness()) maxWidth = std::max(maxWidth, hs.thickness()[k]);
    }
  const Vec3f pad = Vec3f::Constant(first ? 0.f : 0.5f * maxWidth);
  out += "    float3[] extent = [";
  vec(out, lo - pad);
  out += ", ";
  vec(out, hi + pad);
  out += "]\n";

  auto perPoint = [&](const char* decl, auto&& emit) {
    out += decl;
    out += " = [";
    bool firstItem = true;
    for (std::size_t i : keep)
      for (std::size_t k = hs.strandBegin(i); k < hs.strandEnd(i); ++k) {
        if (!firstItem) out += ", ";
        firstItem = false;
        emit(k);
      }
    out += "]";
  };
  perPoint("    point3f[] points", [&](std::size_t k) { vec(out, hs.points()[k]); });
  out += "\n";
  if (hs.hasThickness()) {
    perPoint("    float[] widths", [&](std::size_t k) { num(out, hs.thickness()[k]); });
    out += " (\n        interpolation = \"vertex\"\n    )\n";
  } else {
    out += "    float[] widths = [";
    num(out, width);
    out += "] (\n        interpolation = \"constant\"\n    )\n";
  }
  if (hs.hasColors()) {
    perPoint("    color3f[] primvars:displayColor", [&](std::size_t k) { vec(out, hs.colors()[k]); });
    out += " (\n        interpolation = \"vertex\"\n    )\n";
  }
  out += "}\n";
  return out;
}

void writeUsdaCurves(const std::string& path, const Hairstyle& hs, LengthUnit units, float width, UpAxis up) {
  checkWritableHairstyle(path, hs, millimetresPer(units));
  writeFileAtomically(path, serializeUsdaCurves(hs, units, width, up));
}

void writeUsdaCurves(const std::string& path, const Hairstyle& mm, float widthMm) {
  writeUsdaCurves(path, mm, LengthUnit::Millimetre, widthMm);
}

}  // namespace hairdig
