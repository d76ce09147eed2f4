// AlembicFormat: the AbcCoreOgawa constants and small codecs shared by the Alembic curves writer
// and reader (io/AlembicCurves.h describes the layout): plain-old-data codes, the bit fields of a
// packed property header, "key=value;key=value" metadata strings and the indexed metadata table.
// From lib/Alembic/AbcCoreOgawa/WriteUtil.cpp (WritePropertyInfo), ReadUtil.cpp and
// MetaDataMap.cpp of alembic/alembic, and lib/Alembic/Util/PlainOldDataType.h.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace hairdig::abc {

// Alembic::Util::PlainOldDataType.
enum Pod : std::uint8_t {
  kBool = 0, kUint8, kInt8, kUint16, kInt16, kUint32, kInt32, kUint64, kInt64, kFloat16, kFloat32, kFloat64,
  kString, kWstring, kNumPods
};
// Bytes per value; 0 for strings (variable length).
std::size_t podBytes(std::uint8_t pod);
const char* podName(std::uint8_t pod);  // "float32_t", ...

// Packed property header (a u32 `info`, then sizes of 1, 2 or 4 bytes as the size hint says).
enum PropertyType : std::uint8_t { kCompound = 0, kScalar = 1, kArray = 2 };
constexpr std::uint32_t kTypeMask = 0x3, kHintShift = 2, kHintMask = 0x3, kPodShift = 4, kPodMask = 0xf;
constexpr std::uint32_t kHasTimeSampling = 0x100, kHasFirstLast = 0x200, kHomogenous = 0x400, kConstant = 0x800;
constexpr std::uint32_t kExtentShift = 12, kExtentMask = 0xff, kMetaShift = 20, kMetaMask = 0xff;
constexpr std::uint8_t kInlineMeta = 0xff;
// AbcCoreOgawa file version stored in the root group (ALEMBIC_OGAWA_FILE_VERSION).
constexpr std::int32_t kOgawaFileVersion = 0;
// The library version whose layout the writer follows (Alembic 1.8.1, as XXYYZZ).
constexpr std::int32_t kLibraryVersion = 10801;

// Serialized metadata "k=v;k=v" from sorted keys (as Alembic's TokenMap writes it).
std::string serializeMetadata(const std::map<std::string, std::string>& kv);
// Parses "k=v;k=v"; entries without '=' are ignored.
std::map<std::string, std::string> parseMetadata(std::string_view s);
// The value of one key, "" when absent.
std::string metadataValue(std::string_view s, std::string_view key);

// The writer's indexed metadata table: 0 = empty, 1..254 = table entries (strings < 256 bytes),
// 255 = stored inline.
class MetadataTable {
 public:
  std::uint8_t index(const std::string& s);
  std::string encode() const;  // u8 length + bytes per entry, in index order
 private:
  std::map<std::string, std::uint8_t> map_;
  std::vector<std::string> order_;
};

// MurmurHash3_x64_128, seed 0 (Austin Appleby's public-domain algorithm), as AbcCoreAbstract
// keys samples with it.
void murmur3x64_128(const void* data, std::size_t len, std::uint64_t out[2]);

}  // namespace hairdig::abc
