// Ogawa: the binary container under Alembic's AbcCoreOgawa layer, written and read in memory.
// Layout (little-endian): the 5 bytes "Ogawa", a frozen byte (0xff once the writer finished, 0
// while it was still writing), the version bytes 00 01, then the u64 offset of the root group.
// A group is a u64 child count followed by one u64 offset per child; an offset with the high bit
// set names a data node (u64 size, then the bytes), otherwise a group. Offset 0 is the empty group
// and 0x8000000000000000 the empty data node. References: the official lib/Alembic/Ogawa/ in
// alembic/alembic (OArchive, OGroup, IGroup, IData) and Algebraic-UG/alembic_rust
// src/format/ogawa.rs (MIT); written here from that description.
//
// The reader validates everything against the buffer size before it touches or allocates it:
// every offset must lie inside the file, every child count and data size must fit into the bytes
// that follow, and errors are InputError "name: what (byte offset N)".
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace hairdig::ogawa {

constexpr std::uint64_t kDataBit = 0x8000000000000000ull;
constexpr std::uint64_t kEmptyGroup = 0;
constexpr std::uint64_t kEmptyData = kDataBit;
constexpr std::size_t kHeaderSize = 16;

// Appends nodes to one growing buffer; finish() patches the root offset and the frozen byte.
class Writer {
 public:
  Writer();
  // A data node made of the concatenated parts; returns its child reference (high bit set).
  // Empty payloads give kEmptyData without writing anything.
  std::uint64_t addData(std::initializer_list<std::string_view> parts);
  // A group of the given child references; an empty list gives kEmptyGroup.
  std::uint64_t addGroup(const std::vector<std::uint64_t>& children);
  // Sets the root group and returns the finished bytes (the writer is empty afterwards).
  std::string finish(std::uint64_t rootGroup);
  std::size_t size() const { return bytes_.size(); }
  void reserve(std::size_t n) { bytes_.reserve(n); }

 private:
  std::string bytes_;
};

// A bounds-checked view of an Ogawa buffer.
class Reader {
 public:
  // Checks the header (magic, frozen byte, version, root offset inside the file).
  Reader(std::string_view bytes, std::string name);

  std::uint64_t root() const { return root_; }
  const std::string& name() const { return name_; }
  std::size_t fileSize() const { return bytes_.size(); }

  static bool isData(std::uint64_t ref) { return (ref & kDataBit) != 0; }
  // The child references of a group (empty for kEmptyGroup). Throws for a data reference, an
  // offset outside the file, or a child count that cannot fit. Counts every group read and
  // throws once more groups were read than the file could hold (shared or cyclic groups).
  std::vector<std::uint64_t> group(std::uint64_t ref);
  // The bytes of a data node (empty for kEmptyData); a view into the buffer, never a copy.
  std::string_view data(std::uint64_t ref) const;
  // The byte offset a reference points at (for error messages).
  static std::uint64_t offsetOf(std::uint64_t ref) { return ref & ~kDataBit; }

  [[noreturn]] void fail(const std::string& reason, std::uint64_t offset) const;

 private:
  std::string_view bytes_;
  std::string name_;
  std::uint64_t root_ = 0;
  std::uint64_t groupsRead_ = 0;
};

}  // namespace hairdig::ogawa
