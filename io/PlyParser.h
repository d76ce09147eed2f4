// PlyParser: the PLY (http://paulbourke.net/dataformats/ply/) header and row parser shared by the
// point-cloud reader (PointCloudPly) and the strand reader (StrandPly): ascii, binary_little_endian
// and binary_big_endian, every scalar type (char/int8 .. double/float64). List properties are
// skipped but checked for completeness. Every problem is an InputError "file: what is wrong"
// naming the header line, the body line (ascii) or the byte offset (binary); counts are checked
// against the bytes that remain before a caller reserves memory for them.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace hairdig::ply {

enum class Type { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };
bool isFloatType(Type t);

struct Property {
  std::string name;
  Type type = Type::Float32;
  bool isList = false;
  Type countType = Type::UInt8;
  long long line = 0;  // header line
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> props;
  long long line = 0;  // header line of the "element" keyword
  // Index of the property called name, or -1.
  int find(std::string_view name) const;
};

enum class Format { Ascii, BinLE, BinBE };

struct Header {
  Format format = Format::Ascii;
  std::vector<Element> elements;
  std::size_t bodyOffset = 0;
  long long bodyLine = 0;  // 1-based line number of the first body line
  // Index of the element called name, or -1.
  int find(std::string_view name) const;
};

Header parseHeader(std::string_view bytes, const std::string& nameForErrors);

// Where a value was read: a byte offset (binary) or a line (ascii); the other is -1.
struct Where {
  long long offset = -1, line = -1;
};

struct RowVisitor {
  // Called once per element with rows, after its count was checked against the file size.
  std::function<void(std::size_t element)> begin;
  // Called per row: values[k] / where[k] belong to property k of the element (lists: NaN).
  std::function<void(std::size_t element, std::uint64_t row, const double* values, const Where* where)> row;
};

// Reads every row of every element in file order.
void forEachRow(const Header& header, std::string_view bytes, const std::string& nameForErrors,
                const RowVisitor& visitor);

// "file: reason (line N)" or "(byte offset N)" for a value read at w.
[[noreturn]] void failAt(const std::string& nameForErrors, const std::string& reason, const Where& w);

}  // namespace hairdig::ply
