// ByteCursor: bounds-checked sequential reads of little- or big-endian scalars from a byte buffer,
// the common base of the binary readers (.hair, .data, binary .ply). Every read checks the
// remaining size first and throws InputError "name: truncated ... (byte offset N)", so a reader
// built on it never reads past the end; checkCount() lets a reader compare a header count with
// the bytes left before it allocates anything.
#pragma once

#include "model/Error.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

namespace hairdig {

class ByteCursor {
 public:
  ByteCursor(std::string_view bytes, const std::string& name) : bytes_(bytes), name_(name) {}

  std::size_t offset() const { return pos_; }
  std::size_t size() const { return bytes_.size(); }
  std::size_t remaining() const { return bytes_.size() - pos_; }
  bool atEnd() const { return pos_ == bytes_.size(); }
  const std::string& name() const { return name_; }
  const char* data() const { return bytes_.data() + pos_; }

  [[noreturn]] void fail(const std::string& reason, std::size_t at) const {
    throwInputError(name_, reason, static_cast<long long>(at));
  }
  [[noreturn]] void fail(const std::string& reason) const { fail(reason, pos_); }

  // Throws unless n more bytes are available.
  void need(std::size_t n, const char* what) const {
    if (n > remaining())
      fail("file is truncated: " + std::string(what) + " needs " + std::to_string(n) + " bytes but only " +
           std::to_string(remaining()) + " remain");
  }
  // Throws unless count items of at least bytesPerItem bytes each fit into the remaining bytes
  // (call before reserving memory for count items).
  void checkCount(std::uint64_t count, std::uint64_t bytesPerItem, const char* what, std::size_t at) const {
    if (bytesPerItem > 0 && count > remaining() / bytesPerItem)
      fail(std::string(what) + " = " + std::to_string(count) + " cannot fit into the " +
               std::to_string(remaining()) + " bytes that remain",
           at);
  }

  void skip(std::size_t n, const char* what) {
    need(n, what);
    pos_ += n;
  }

  template <class T>
  T read(const char* what, bool bigEndian = false) {
    need(sizeof(T), what);
    T v = decode<T>(bytes_.data() + pos_, bigEndian);
    pos_ += sizeof(T);
    return v;
  }
  // Reads a float and rejects NaN/Inf with the value's byte offset.
  float readFinite(const char* what, bool bigEndian = false) {
    const std::size_t at = pos_;
    const float v = read<float>(what, bigEndian);
    if (!std::isfinite(v)) fail(std::string(what) + " is not a finite number", at);
    return v;
  }

  template <class T>
  static T decode(const char* p, bool bigEndian) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, p, sizeof(T));
    const bool swap = bigEndian != (std::endian::native == std::endian::big);
    if (swap)
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    T v;
    std::memcpy(&v, b, sizeof(T));
    return v;
  }

 private:
  std::string_view bytes_;
  std::string name_;
  std::size_t pos_ = 0;
};

// Appends the little-endian bytes of v to out.
template <class T>
inline void appendLE(std::string& out, T v) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if constexpr (std::endian::native == std::endian::big)
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  out.append(reinterpret_cast<const char*>(b), sizeof(T));
}

}  // namespace hairdig
