// JsonSchema: small helpers for reading hairdig's versioned JSON documents strictly.
// A JsonCursor is a JSON value together with the file it came from and its JSON Pointer path
// (RFC 6901, "/strokes/2/points"), so every error names both:
//   "strokes.json: unknown key /strokes/2/colour"
//   "strokes.json: missing key /strokes/0/points"
//   "strokes.json: /strokes/0/photo: expected an integer, got string"
//   "strokes.json: /strokes/1/points/3/0: expected a finite number"
// All failures throw InputError. Every document starts with {"format": "<name>", "version": N}.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <initializer_list>
#include <string>
#include <string_view>

namespace hairdig {

class JsonCursor {
 public:
  JsonCursor(const nlohmann::json& value, std::string file, std::string pointer = {});

  const nlohmann::json& value() const { return *value_; }
  const std::string& file() const { return file_; }
  // JSON Pointer of this value ("" for the root; printed as "/").
  const std::string& pointer() const { return pointer_; }
  std::string displayPath() const { return pointer_.empty() ? "/" : pointer_; }

  [[noreturn]] void fail(const std::string& what) const;   // "file: /path: what"

  // Objects.
  void requireObject() const;
  bool has(std::string_view key) const;
  JsonCursor operator[](std::string_view key) const;   // required key
  // Throws "unknown key /path/key" for any key not in `allowed` (implies requireObject).
  void allowOnly(std::initializer_list<std::string_view> allowed) const;

  // Arrays.
  void requireArray() const;
  // requireArray and an exact / bounded size.
  void requireSize(std::size_t n) const;
  void requireSizeBetween(std::size_t lo, std::size_t hi) const;
  std::size_t size() const;   // array size (requireArray)
  JsonCursor operator[](std::size_t i) const;

  // Scalars (null, bool, string are never coerced to numbers).
  double number() const;   // finite
  double number(double lo, double hi) const;   // finite and in [lo, hi]
  long long integer(long long lo, long long hi) const;
  std::string string() const;
  bool boolean() const;

  // Checks "format" == format and 1 <= "version" <= maxVersion; returns the version.
  int requireFormat(std::string_view format, int maxVersion) const;

 private:
  const nlohmann::json* value_;
  std::string file_;
  std::string pointer_;
};

// Escapes a key for a JSON Pointer ("~" -> "~0", "/" -> "~1").
std::string jsonPointerEscape(std::string_view key);
// "object", "array", "string", "number", "boolean", "null".
const char* jsonTypeName(const nlohmann::json& v);

// Reads and parses a whole file; syntax errors become "path: JSON syntax error at byte N: ...".
nlohmann::json readJsonFile(const std::string& path);
// Parses text that came from `path` (same error format).
nlohmann::json parseJsonText(const std::string& text, const std::string& path);
// Serialises (2-space indent, trailing newline) and writes atomically.
void writeJsonFile(const std::string& path, const nlohmann::ordered_json& doc);

}  // namespace hairdig
