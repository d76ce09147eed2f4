// libFuzzer harness for parseAlembicCurves: any input either parses or throws InputError (never
// a crash, a hang or a huge allocation); a parsed archive re-serialises and re-parses to the same
// bits (anything else aborts).
#include "io/AlembicCurves.h"
#include "model/Error.h"
#include "model/Log.h"

#include <cstring>

namespace {

template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hairdig;
  setLogLevel(LogLevel::Error);
  AlembicCurvesFile f;
  try {
    f = parseAlembicCurves(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.abc");
  } catch (const InputError&) {
    return 0;
  }
  const Hairstyle& a = f.strands.hairstyle;
  a.checkInvariants();
  const AlembicCurvesFile g =
      parseAlembicCurves(serializeAlembicCurves(a, f.strands.units, "fuzz.abc", f.groom), "again.abc");
  const Hairstyle& b = g.strands.hairstyle;
  // Without group ids the writer stores a constant groom_group_id 0, which reads back per strand.
  std::vector<std::int32_t> groups = f.groom.groupId;
  if (groups.empty()) groups.assign(a.strandCount(), 0);
  if (a.offsets() != b.offsets() || !sameBits(a.points(), b.points()) || !sameBits(a.thickness(), b.thickness()) ||
      !sameBits(a.colors(), b.colors()) || g.strands.units != f.strands.units || !g.strands.unitsKnown ||
      g.groom.groupId != groups || g.groom.guide != f.groom.guide || !sameBits(g.groom.rootUV, f.groom.rootUV))
    __builtin_trap();
  return 0;
}
