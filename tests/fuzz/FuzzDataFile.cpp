// libFuzzer harness for parseDataFile: any input either parses or throws InputError; a parsed
// style re-serialises to exactly the input bytes (the format has one encoding per style).
#include "io/DataFile.h"
#include "model/Error.h"

#include <cstring>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hairdig;
  const std::string_view in(reinterpret_cast<const char*>(data), size);
  StrandFile f;
  try {
    f = parseDataFile(in, "fuzz.data");
  } catch (const InputError&) {
    return 0;
  }
  f.hairstyle.checkInvariants();
  if (serializeDataFile(f.hairstyle) != in) __builtin_trap();
  return 0;
}
