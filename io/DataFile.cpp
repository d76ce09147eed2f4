#include "io/DataFile.h"

#include "io/AtomicFile.h"
#include "io/ByteCursor.h"
#include "io/WriteCheck.h"

#include <limits>

namespace hairdig {

StrandFile parseDataFile(std::string_view bytes, const std::string& name) {
  ByteCursor c(bytes, name);
  const std::int32_t strands = c.read<std::int32_t>("strand count");
  if (strands < 0) c.fail("negative strand count " + std::to_string(strands), 0);
  c.checkCount(std::uint64_t(strands), 4, "strand count", 0);

  StrandFile out;
  out.units = LengthUnit::Metre;
  out.unitsKnown = false;
  std::vector<std::uint32_t> offsets;
  offsets.reserve(std::size_t(strands) + 1);
  offsets.push_back(0);
  std::vector<Vec3f> pts;
  pts.reserve(std::min<std::size_t>(c.remaining() / 12, std::size_t(1) << 20));
  for (std::int32_t i = 0; i < strands; ++i) {
    const std::size_t at = c.offset();
    const std::int32_t n = c.read<std::int32_t>("point count of a strand");
    if (n < 0) c.fail("strand " + std::to_string(i) + " has a negative point count " + std::to_string(n), at);
    // The strands still to come need at least 4 bytes each.
    const std::uint64_t rest = 4ull * std::uint64_t(strands - 1 - i);
    if (std::uint64_t(n) * 12 + rest > c.remaining())
      c.fail("strand " + std::to_string(i) + " declares " + std::to_string(n) + " points, more than the " +
                 std::to_string(c.remaining()) + " bytes that remain can hold",
             at);
    if (pts.size() + std::size_t(n) > std::numeric_limits<std::uint32_t>::max())
      c.fail("more than 2^32 points in total", at);
    for (std::int32_t k = 0; k < n; ++k) {
      Vec3f p;
      for (int d = 0; d < 3; ++d) p[d] = c.readFinite("point coordinate");
      pts.push_back(p);
    }
    offsets.push_back(static_cast<std::uint32_t>(pts.size()));
  }
  if (!c.atEnd()) c.fail(std::to_string(c.remaining()) + " unexpected bytes after the last strand");
  out.hairstyle.assign(std::move(pts), std::move(offsets));
  return out;
}

StrandFile readDataFile(const std::string& path) { return parseDataFile(readWholeFile(path), path); }

std::string serializeDataFile(const Hairstyle& hs) {
  hs.checkInvariants();
  if (hs.strandCount() > std::size_t(std::numeric_limits<std::int32_t>::max()))
    throw std::invalid_argument(".data: too many strands for an int32 count");
  std::string out;
  out.reserve(4 + hs.strandCount() * 4 + hs.pointCount() * 12);
  appendLE<std::int32_t>(out, static_cast<std::int32_t>(hs.strandCount()));
  for (std::size_t i = 0; i < hs.strandCount(); ++i) {
    if (hs.strandSize(i) > std::size_t(std::numeric_limits<std::int32_t>::max()))
      throw std::invalid_argument(".data: strand too long for an int32 count");
    appendLE<std::int32_t>(out, static_cast<std::int32_t>(hs.strandSize(i)));
    for (const auto& p : hs.strand(i))
      for (int d = 0; d < 3; ++d) appendLE<float>(out, p[d]);
  }
  return out;
}

void writeDataFile(const std::string& path, const Hairstyle& hs) {
  checkWritableHairstyle(path, hs, millimetresPer(LengthUnit::Metre));
  writeFileAtomically(path, serializeDataFile(hs));
}

}  // namespace hairdig
