#include "io/HairFile.h"

#include "io/AtomicFile.h"
#include "io/ByteCursor.h"
#include "io/WriteCheck.h"

#include <cmath>
#include <cstring>

namespace hairdig {

namespace {

constexpr std::uint32_t kHasSegments = 1, kHasPoints = 2, kHasThickness = 4, kHasTransparency = 8,
                        kHasColors = 16;
constexpr std::size_t kHeaderSize = 128, kInfoSize = 88;
constexpr std::uint32_t kMaxPointsPerStrand = 65536;

}  // namespace

StrandFile parseHairFile(std::string_view bytes, const std::string& name) {
  ByteCursor c(bytes, name);
  c.need(kHeaderSize, "the 128-byte header");
  if (std::memcmp(c.data(), "HAIR", 4) != 0) c.fail("not a .hair file (missing \"HAIR\" signature)", 0);
  c.skip(4, "signature");
  const std::uint32_t strands = c.read<std::uint32_t>("strand count");
  const std::uint32_t points = c.read<std::uint32_t>("point count");
  const std::size_t flagsAt = c.offset();
  const std::uint32_t flags = c.read<std::uint32_t>("flags");
  const std::size_t defSegAt = c.offset();
  const std::uint32_t defaultSegments = c.read<std::uint32_t>("default segments");
  c.readFinite("default thickness");
  c.readFinite("default transparency");
  for (int k = 0; k < 3; ++k) c.readFinite("default colour");
  const std::string_view infoField(c.data(), kInfoSize);
  c.skip(kInfoSize, "info");

  if (flags & ~std::uint32_t(31)) c.fail("unknown flag bits set (" + std::to_string(flags) + ")", flagsAt);
  if (!(flags & kHasPoints)) c.fail("the points array is missing (flag bit 2 not set)", flagsAt);

  StrandFile out;
  const std::string_view info = infoField.substr(0, std::min(infoField.find('\0'), kInfoSize));
  out.unitsKnown = findUnitsMarker(info, out.units);
  if (!out.unitsKnown) out.units = LengthUnit::Millimetre;

  // Check the total size the header implies before allocating anything.
  const std::uint64_t expected = kHeaderSize + ((flags & kHasSegments) ? 2ull * strands : 0ull) +
                                 12ull * points + ((flags & kHasThickness) ? 4ull * points : 0ull) +
                                 ((flags & kHasTransparency) ? 4ull * points : 0ull) +
                                 ((flags & kHasColors) ? 12ull * points : 0ull);
  if (bytes.size() < expected)
    c.fail("file is truncated: the header declares " + std::to_string(strands) + " strands and " +
               std::to_string(points) + " points (" + std::to_string(expected) + " bytes) but the file has " +
               std::to_string(bytes.size()) + " bytes",
           bytes.size());
  if (bytes.size() > expected)
    c.fail(std::to_string(bytes.size() - expected) + " unexpected bytes after the last array", expected);

  // Without a segments array the strand count is bounded by the point count only through
  // strands * (default segments + 1) == points; check that before reserving per-strand storage.
  const std::uint64_t per = std::uint64_t(defaultSegments) + 1;
  if (!(flags & kHasSegments) && per * strands != points)
    c.fail(std::to_string(strands) + " strands of default-segments+1 = " + std::to_string(per) +
               " points do not make the " + std::to_string(points) + " points declared",
           defSegAt);
  std::vector<std::uint32_t> offsets;
  offsets.reserve(std::size_t(strands) + 1);
  offsets.push_back(0);
  std::uint64_t total = 0;
  if (flags & kHasSegments) {
    for (std::uint32_t i = 0; i < strands; ++i) {
      total += std::uint64_t(c.read<std::uint16_t>("segment count")) + 1;
      if (total > points)
        c.fail("segment counts add up to more than the " + std::to_string(points) + " points declared",
               c.offset() - 2);
      offsets.push_back(static_cast<std::uint32_t>(total));
    }
  } else {
    for (std::uint32_t i = 0; i < strands; ++i) offsets.push_back(static_cast<std::uint32_t>(per * (i + 1)));
    total = points;
  }
  if (total != points)
    c.fail("segment counts add up to " + std::to_string(total) + " points but the header declares " +
               std::to_string(points),
           kHeaderSize);

  std::vector<Vec3f> pts(points);
  for (auto& p : pts)
    for (int k = 0; k < 3; ++k) p[k] = c.readFinite("point coordinate");
  out.hairstyle.assign(std::move(pts), std::move(offsets));

  if (flags & kHasThickness) {
    auto& th = out.hairstyle.thickness();
    th.resize(points);
    for (auto& t : th) {
      const std::size_t at = c.offset();
      t = c.readFinite("thickness");
      if (t < 0) c.fail("negative thickness", at);
    }
  }
  if (flags & kHasTransparency)
    for (std::uint32_t i = 0; i < points; ++i) c.readFinite("transparency");
  if (flags & kHasColors) {
    auto& co = out.hairstyle.colors();
    co.resize(points);
    for (auto& col : co)
      for (int k = 0; k < 3; ++k) col[k] = c.readFinite("colour");
  }
  return out;
}

StrandFile readHairFile(const std::string& path) { return parseHairFile(readWholeFile(path), path); }

std::string serializeHairFile(const Hairstyle& hs, LengthUnit units, const std::string& name) {
  hs.checkInvariants();
  for (std::size_t i = 0; i < hs.strandCount(); ++i) {
    const std::size_t n = hs.strandSize(i);
    if (n == 0) throwInputError(name, "strand " + std::to_string(i) + " has no points; .hair cannot store it");
    if (n > kMaxPointsPerStrand)
      throwInputError(name, "strand " + std::to_string(i) + " has " + std::to_string(n) +
                                " points; .hair stores at most 65536 points (65535 segments) per strand");
  }
  if (hs.strandCount() > 0xffffffffull || hs.pointCount() > 0xffffffffull)
    throwInputError(name, "too many strands or points for .hair (32-bit counts)");
  std::uint32_t flags = kHasSegments | kHasPoints;
  if (hs.hasThickness()) flags |= kHasThickness;
  if (hs.hasColors()) flags |= kHasColors;

  const float defaultThickness = static_cast<float>(0.07 / millimetresPer(units));
  std::string out;
  out.reserve(kHeaderSize + hs.strandCount() * 2 + hs.pointCount() * 28);
  out.append("HAIR", 4);
  appendLE<std::uint32_t>(out, static_cast<std::uint32_t>(hs.strandCount()));
  appendLE<std::uint32_t>(out, static_cast<std::uint32_t>(hs.pointCount()));
  appendLE<std::uint32_t>(out, flags);
  appendLE<std::uint32_t>(out, 0);
  appendLE<float>(out, defaultThickness);
  appendLE<float>(out, 0.f);
  appendLE<float>(out, 0.3f);
  appendLE<float>(out, 0.2f);
  appendLE<float>(out, 0.1f);
  std::string info = unitsMarker(units);
  info.resize(kInfoSize, '\0');
  out += info;
  for (std::size_t i = 0; i < hs.strandCount(); ++i)
    appendLE<std::uint16_t>(out, static_cast<std::uint16_t>(hs.strandSize(i) - 1));
  for (const auto& p : hs.points())
    for (int k = 0; k < 3; ++k) appendLE<float>(out, p[k]);
  for (float t : hs.thickness()) appendLE<float>(out, t);
  for (const auto& col : hs.colors())
    for (int k = 0; k < 3; ++k) appendLE<float>(out, col[k]);
  return out;
}

void writeHairFile(const std::string& path, const Hairstyle& hs, LengthUnit units) {
  checkWritableHairstyle(path, hs, millimetresPer(units));
  writeFileAtomically(path, serializeHairFile(hs, units, path));
}

}  // namespace hairdig
