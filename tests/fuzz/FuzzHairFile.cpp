// libFuzzer harness for parseHairFile: any input either parses or throws InputError; a parsed
// style re-serialises and re-parses to the same bits (anything else aborts).
#include "io/HairFile.h"
#include "model/Error.h"

#include <cstring>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hairdig;
  StrandFile f;
  try {
    f = parseHairFile(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.hair");
  } catch (const InputError&) {
    return 0;
  }
  f.hairstyle.checkInvariants();
  const StrandFile g = parseHairFile(serializeHairFile(f.hairstyle, f.units, "fuzz.hair"), "again.hair");
  const auto& a = f.hairstyle;
  const auto& b = g.hairstyle;
  if (a.offsets() != b.offsets() || a.thickness() != b.thickness() || a.colors() != b.colors() ||
      a.points() != b.points() || g.units != f.units || !g.unitsKnown)
    __builtin_trap();
  return 0;
}
