// libFuzzer harness for parseStrandPly: any input either parses or throws InputError, in each of
// the three layouts (strand index property, edge chains, and a fixed count taken from the input's
// first byte); a parsed style is consistent and keeps every point of a fixed-count file.
#include "io/StrandPly.h"
#include "model/Error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hairdig;
  if (size == 0) return 0;
  const std::size_t fixed = data[0] % 4 == 0 ? 0 : 2 + data[0] % 7;
  const std::string_view bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  StrandFile f;
  try {
    f = parseStrandPly(bytes, "fuzz.ply", {fixed});
  } catch (const InputError&) {
    return 0;
  }
  f.hairstyle.checkInvariants();
  if (fixed > 0)
    for (std::size_t i = 0; i < f.hairstyle.strandCount(); ++i)
      if (f.hairstyle.strandSize(i) != fixed) __builtin_trap();
  return 0;
}
