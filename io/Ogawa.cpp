#include "io/Ogawa.h"

#include "io/ByteCursor.h"
#include "model/Error.h"

#include <cstring>

namespace hairdig::ogawa {

namespace {

constexpr char kMagic[5] = {'O', 'g', 'a', 'w', 'a'};
constexpr unsigned char kFrozen = 0xff;

std::uint64_t readU64(std::string_view bytes, std::uint64_t at) {
  return ByteCursor::decode<std::uint64_t>(bytes.data() + at, false);
}

}  // namespace

Writer::Writer() {
  bytes_.append(kMagic, 5);
  bytes_.push_back('\0');  // not frozen until finish()
  bytes_.push_back('\0');
  bytes_.push_back('\1');
  appendLE<std::uint64_t>(bytes_, kEmptyGroup);
}

std::uint64_t Writer::addData(std::initializer_list<std::string_view> parts) {
  std::uint64_t size = 0;
  for (auto p : parts) size += p.size();
  if (size == 0) return kEmptyData;
  const std::uint64_t at = bytes_.size();
  appendLE<std::uint64_t>(bytes_, size);
  for (auto p : parts) bytes_.append(p.data(), p.size());
  return at | kDataBit;
}

std::uint64_t Writer::addGroup(const std::vector<std::uint64_t>& children) {
  if (children.empty()) return kEmptyGroup;
  const std::uint64_t at = bytes_.size();
  appendLE<std::uint64_t>(bytes_, children.size());
  for (auto c : children) appendLE<std::uint64_t>(bytes_, c);
  return at;
}

std::string Writer::finish(std::uint64_t rootGroup) {
  std::string root;
  appendLE<std::uint64_t>(root, rootGroup);
  std::memcpy(bytes_.data() + 8, root.data(), 8);
  bytes_[5] = static_cast<char>(kFrozen);
  return std::move(bytes_);
}

Reader::Reader(std::string_view bytes, std::string name) : bytes_(bytes), name_(std::move(name)) {
  if (bytes_.size() < kHeaderSize) {
    if (bytes_.size() >= 5 && std::memcmp(bytes_.data(), kMagic, 5) != 0) fail("not an Ogawa (Alembic) file", 0);
    fail("file is truncated: the 16-byte Ogawa header needs " + std::to_string(kHeaderSize) + " bytes but the file has " +
             std::to_string(bytes_.size()),
         bytes_.size());
  }
  if (std::memcmp(bytes_.data(), kMagic, 5) != 0)
    fail("not an Ogawa Alembic file (missing \"Ogawa\" signature; HDF5-based Alembic files are not supported)", 0);
  if (static_cast<unsigned char>(bytes_[5]) != kFrozen)
    fail("the Ogawa archive was never finished (frozen byte is not 0xff: the writer stopped early)", 5);
  if (bytes_[6] != 0 || bytes_[7] != 1)
    fail("unsupported Ogawa version " + std::to_string(int(static_cast<unsigned char>(bytes_[6]))) + "." +
             std::to_string(int(static_cast<unsigned char>(bytes_[7]))) + " (expected 0.1)",
         6);
  root_ = readU64(bytes_, 8);
  if (isData(root_) || root_ == kEmptyGroup) fail("the root reference is not a group", 8);
}

void Reader::fail(const std::string& reason, std::uint64_t offset) const {
  throwInputError(name_, reason, static_cast<long long>(offset));
}

std::vector<std::uint64_t> Reader::group(std::uint64_t ref) {
  if (isData(ref)) fail("expected a group but found a data node", ref & ~kDataBit);
  if (ref == kEmptyGroup) return {};
  // A valid file reads every group once; each takes at least 8 bytes. More reads than that means
  // shared or cyclic groups, which would otherwise make the walk explode or never end.
  if (++groupsRead_ > bytes_.size() / 8)
    fail("groups are shared or cyclic (more group reads than the file can hold)", ref);
  if (ref < kHeaderSize || ref > bytes_.size() - 8)
    fail("group offset " + std::to_string(ref) + " lies outside the file (" + std::to_string(bytes_.size()) + " bytes)",
         ref);
  const std::uint64_t count = readU64(bytes_, ref);
  const std::uint64_t room = (bytes_.size() - ref - 8) / 8;
  if (count > room)
    fail("group child count " + std::to_string(count) + " cannot fit into the " + std::to_string(bytes_.size() - ref - 8) +
             " bytes that follow",
         ref);
  std::vector<std::uint64_t> children(count);
  for (std::uint64_t i = 0; i < count; ++i) children[i] = readU64(bytes_, ref + 8 + 8 * i);
  return children;
}

std::string_view Reader::data(std::uint64_t ref) const {
  if (!isData(ref)) fail("expected a data node but found a group", ref);
  const std::uint64_t at = ref & ~kDataBit;
  if (at == 0) return {};
  if (at < kHeaderSize || at > bytes_.size() - 8)
    fail("data offset " + std::to_string(at) + " lies outside the file (" + std::to_string(bytes_.size()) + " bytes)",
         at);
  const std::uint64_t size = readU64(bytes_, at);
  if (size > bytes_.size() - at - 8)
    fail("file is truncated: a data node of " + std::to_string(size) + " bytes has only " +
             std::to_string(bytes_.size() - at - 8) + " bytes left",
         at);
  return bytes_.substr(at + 8, size);
}

}  // namespace hairdig::ogawa
