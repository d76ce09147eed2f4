#include "io/AlembicFormat.h"

#include <cstring>

namespace hairdig::abc {

std::size_t podBytes(std::uint8_t pod) {
  static constexpr std::size_t bytes[kNumPods] = {1, 1, 1, 2, 2, 4, 4, 8, 8, 2, 4, 8, 0, 0};
  return pod < kNumPods ? bytes[pod] : 0;
}

const char* podName(std::uint8_t pod) {
  static constexpr const char* names[kNumPods] = {"bool_t",   "uint8_t",  "int8_t",    "uint16_t", "int16_t",
                                                  "uint32_t", "int32_t",  "uint64_t",  "int64_t",  "float16_t",
                                                  "float32_t", "float64_t", "string", "wstring"};
  return pod < kNumPods ? names[pod] : "unknown";
}

std::string serializeMetadata(const std::map<std::string, std::string>& kv) {
  std::string s;
  for (const auto& [k, v] : kv) {
    if (!s.empty()) s += ';';
    s += k + '=' + v;
  }
  return s;
}

std::map<std::string, std::string> parseMetadata(std::string_view s) {
  std::map<std::string, std::string> kv;
  while (!s.empty()) {
    const std::size_t semi = s.find(';');
    const std::string_view entry = s.substr(0, semi);
    const std::size_t eq = entry.find('=');
    if (eq != std::string_view::npos) kv[std::string(entry.substr(0, eq))] = std::string(entry.substr(eq + 1));
    if (semi == std::string_view::npos) break;
    s.remove_prefix(semi + 1);
  }
  return kv;
}

std::string metadataValue(std::string_view s, std::string_view key) {
  const auto kv = parseMetadata(s);
  const auto it = kv.find(std::string(key));
  return it == kv.end() ? std::string() : it->second;
}

std::uint8_t MetadataTable::index(const std::string& s) {
  if (s.empty()) return 0;
  if (s.size() >= 256) return kInlineMeta;
  const auto it = map_.find(s);
  if (it != map_.end()) return it->second;
  if (order_.size() >= 254) return kInlineMeta;
  order_.push_back(s);
  return map_[s] = static_cast<std::uint8_t>(order_.size());
}

std::string MetadataTable::encode() const {
  std::string out;
  for (const auto& s : order_) {
    out.push_back(static_cast<char>(s.size()));
    out += s;
  }
  return out;
}

namespace {

inline std::uint64_t rotl(std::uint64_t x, int r) { return (x << r) | (x >> (64 - r)); }

inline std::uint64_t fmix(std::uint64_t k) {
  k ^= k >> 33;
  k *= 0xff51afd7ed558ccdull;
  k ^= k >> 33;
  k *= 0xc4ceb9fe1a85ec53ull;
  k ^= k >> 33;
  return k;
}

inline std::uint64_t loadLE64(const unsigned char* p) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}

}  // namespace

void murmur3x64_128(const void* data, std::size_t len, std::uint64_t out[2]) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  const std::uint64_t c1 = 0x87c37b91114253d5ull, c2 = 0x4cf5ad432745937full;
  std::uint64_t h1 = 0, h2 = 0;
  const std::size_t blocks = len / 16;
  for (std::size_t i = 0; i < blocks; ++i) {
    std::uint64_t k1 = loadLE64(bytes + 16 * i), k2 = loadLE64(bytes + 16 * i + 8);
    k1 = rotl(k1 * c1, 31) * c2;
    h1 = (rotl(h1 ^ k1, 27) + h2) * 5 + 0x52dce729;
    k2 = rotl(k2 * c2, 33) * c1;
    h2 = (rotl(h2 ^ k2, 31) + h1) * 5 + 0x38495ab5;
  }
  const unsigned char* tail = bytes + 16 * blocks;
  const std::size_t rest = len & 15;
  std::uint64_t k1 = 0, k2 = 0;
  for (std::size_t i = rest; i > 8; --i) k2 = (k2 << 8) | tail[i - 1];
  for (std::size_t i = rest < 8 ? rest : 8; i > 0; --i) k1 = (k1 << 8) | tail[i - 1];
  if (rest > 8) h2 ^= rotl(k2 * c2, 33) * c1;
  if (rest > 0) h1 ^= rotl(k1 * c1, 31) * c2;
  h1 ^= len;
  h2 ^= len;
  h1 += h2;
  h2 += h1;
  h1 = fmix(h1);
  h2 = fmix(h2);
  h1 += h2;
  h2 += h1;
  out[0] = h1;
  out[1] = h2;
}

}  // namespace hairdig::abc
