// libFuzzer harness for parsePointCloudPly: any input either parses or throws InputError; a parsed
// cloud written as binary and as ascii PLY reads back with the same positions, normals,
// orientations, confidence and labels (colours are quantised to 8 bits on writing).
#include "io/PointCloudPly.h"
#include "model/Error.h"

namespace {
bool same(const hairdig::PointCloud& a, const hairdig::PointCloud& b) {
  return a.positions == b.positions && a.normals == b.normals && a.orientations == b.orientations &&
         a.confidence == b.confidence && a.labels == b.labels && a.colors.size() == b.colors.size();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hairdig;
  PointCloud c;
  try {
    c = parsePointCloudPly(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.ply");
  } catch (const InputError&) {
    return 0;
  }
  c.checkInvariants();
  for (PlyEncoding e : {PlyEncoding::BinaryLittleEndian, PlyEncoding::Ascii})
    if (!same(c, parsePointCloudPly(serializePointCloudPly(c, e), "again.ply"))) __builtin_trap();
  return 0;
}
