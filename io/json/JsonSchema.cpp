#include "io/json/JsonSchema.h"

#include "io/AtomicFile.h"
#include "model/Error.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <set>
#include <vector>

namespace hairdig {

std::string jsonPointerEscape(std::string_view key) {
  std::string out;
  out.reserve(key.size());
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

const char* jsonTypeName(const nlohmann::json& v) {
  switch (v.type()) {
    case nlohmann::json::value_t::object: return "object";
    case nlohmann::json::value_t::array: return "array";
    case nlohmann::json::value_t::string: return "string";
    case nlohmann::json::value_t::boolean: return "boolean";
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
    case nlohmann::json::value_t::number_float: return "number";
    case nlohmann::json::value_t::null: return "null";
    default: return "unsupported value";
  }
}

JsonCursor::JsonCursor(const nlohmann::json& value, std::string file, std::string pointer)
    : value_(&value), file_(std::move(file)), pointer_(std::move(pointer)) {}

void JsonCursor::fail(const std::string& what) const { throw InputError(file_ + ": " + displayPath() + ": " + what); }

void JsonCursor::requireObject() const {
  if (!value_->is_object()) fail(std::string("expected an object, got ") + jsonTypeName(*value_));
}

bool JsonCursor::has(std::string_view key) const {
  return value_->is_object() && value_->find(key) != value_->end();
}

JsonCursor JsonCursor::operator[](std::string_view key) const {
  requireObject();
  auto it = value_->find(key);
  const std::string p = pointer_ + "/" + jsonPointerEscape(key);
  if (it == value_->end()) throw InputError(file_ + ": missing key " + p);
  return JsonCursor(*it, file_, p);
}

void JsonCursor::allowOnly(std::initializer_list<std::string_view> allowed) const {
  requireObject();
  for (auto it = value_->begin(); it != value_->end(); ++it) {
    if (std::find(allowed.begin(), allowed.end(), std::string_view(it.key())) == allowed.end())
      throw InputError(file_ + ": unknown key " + pointer_ + "/" + jsonPointerEscape(it.key()));
  }
}

void JsonCursor::requireArray() const {
  if (!value_->is_array()) fail(std::string("expected an array, got ") + jsonTypeName(*value_));
}

void JsonCursor::requireSize(std::size_t n) const {
  requireArray();
  if (value_->size() != n)
    fail("expected an array of " + std::to_string(n) + " elements, got " + std::to_string(value_->size()));
}

void JsonCursor::requireSizeBetween(std::size_t lo, std::size_t hi) const {
  requireArray();
  if (value_->size() < lo || value_->size() > hi)
    fail("expected an array of " + std::to_string(lo) + " to " + std::to_string(hi) + " elements, got " +
         std::to_string(value_->size()));
}

std::size_t JsonCursor::size() const {
  requireArray();
  return value_->size();
}

JsonCursor JsonCursor::operator[](std::size_t i) const {
  requireArray();
  if (i >= value_->size()) fail("array index " + std::to_string(i) + " out of range");
  return JsonCursor((*value_)[i], file_, pointer_ + "/" + std::to_string(i));
}

double JsonCursor::number() const {
  if (!value_->is_number()) fail(std::string("expected a number, got ") + jsonTypeName(*value_));
  const double v = value_->get<double>();
  if (!std::isfinite(v)) fail("expected a finite number");
  return v;
}

double JsonCursor::number(double lo, double hi) const {
  const double v = number();
  if (v < lo || v > hi) {
    nlohmann::json l = lo, h = hi, x = v;
    fail("value " + x.dump() + " out of range [" + l.dump() + ", " + h.dump() + "]");
  }
  return v;
}

long long JsonCursor::integer(long long lo, long long hi) const {
  long long v = 0;
  if (value_->is_number_integer()) {
    if (value_->is_number_unsigned() && value_->get<std::uint64_t>() > std::uint64_t(hi))
      fail("value " + value_->dump() + " out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    v = value_->get<long long>();
  } else if (value_->is_number_float()) {
    const double d = value_->get<double>();
    if (!std::isfinite(d) || d != std::floor(d) || std::abs(d) > 9e15) fail("expected an integer, got " + value_->dump());
    v = static_cast<long long>(d);
  } else {
    fail(std::string("expected an integer, got ") + jsonTypeName(*value_));
  }
  if (v < lo || v > hi)
    fail("value " + std::to_string(v) + " out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

std::string JsonCursor::string() const {
  if (!value_->is_string()) fail(std::string("expected a string, got ") + jsonTypeName(*value_));
  return value_->get<std::string>();
}

bool JsonCursor::boolean() const {
  if (!value_->is_boolean()) fail(std::string("expected true or false, got ") + jsonTypeName(*value_));
  return value_->get<bool>();
}

int JsonCursor::requireFormat(std::string_view format, int maxVersion) const {
  requireObject();
  const std::string f = (*this)["format"].string();
  if (f != format) (*this)["format"].fail("expected \"" + std::string(format) + "\", got \"" + f + "\"");
  const JsonCursor v = (*this)["version"];
  const long long version = v.integer(std::numeric_limits<int>::min(), std::numeric_limits<int>::max());
  if (version < 1 || version > maxVersion)
    v.fail("unsupported version " + std::to_string(version) + " (this build reads versions 1 to " +
           std::to_string(maxVersion) + ")");
  return int(version);
}

namespace {

// Line and column (1-based) of a byte offset.
void lineColumn(const std::string& text, std::size_t offset, std::size_t& line, std::size_t& column) {
  line = 1;
  column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') ++line, column = 1;
    else ++column;
  }
}

// Tracks the container path during parsing to reject duplicate object keys.
class DuplicateKeyCheck {
 public:
  explicit DuplicateKeyCheck(const std::string& path) : path_(path) {}

  bool operator()(int /*depth*/, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using E = nlohmann::json::parse_event_t;
    switch (event) {
      case E::object_start: stack_.push_back({true, {}, {}, 0}); break;
      case E::array_start: stack_.push_back({false, {}, {}, 0}); break;
      case E::key: {
        Entry& top = stack_.back();
        top.key = parsed.get<std::string>();
        if (!top.keys.insert(top.key).second) {
          std::string p;
          for (std::size_t i = 0; i + 1 < stack_.size(); ++i) p += segment(stack_[i]);
          throw InputError(path_ + ": duplicate key " + p + "/" + jsonPointerEscape(top.key));
        }
        break;
      }
      case E::object_end:
      case E::array_end:
        stack_.pop_back();
        elementDone();
        break;
      case E::value: elementDone(); break;
    }
    return true;
  }

 private:
  struct Entry {
    bool object;
    std::set<std::string> keys;
    std::string key;
    std::size_t index;
  };
  static std::string segment(const Entry& e) {
    std::string s(1, '/');
    s += e.object ? jsonPointerEscape(e.key) : std::to_string(e.index);
    return s;
  }
  void elementDone() {
    if (!stack_.empty() && !stack_.back().object) ++stack_.back().index;
  }
  const std::string& path_;
  std::vector<Entry> stack_;
};

}  // namespace

nlohmann::json parseJsonText(const std::string& text, const std::string& path) {
  try {
    DuplicateKeyCheck check(path);
    return nlohmann::json::parse(text, std::ref(check));
  } catch (const nlohmann::json::parse_error& e) {
    const std::size_t offset = e.byte > 0 ? e.byte - 1 : 0;
    std::size_t line = 0, column = 0;
    lineColumn(text, offset, line, column);
    std::string detail = e.what();
    // Drop nlohmann's "[json.exception.parse_error.101] parse error at line 1, column 2: " prefix.
    const auto colon = detail.find(": ", detail.find("column"));
    if (colon != std::string::npos) detail = detail.substr(colon + 2);
    throw InputError(path + ": JSON syntax error at byte " + std::to_string(offset) + " (line " + std::to_string(line) +
                     ", column " + std::to_string(column) + "): " + detail);
  } catch (const nlohmann::json::exception& e) {
    // e.g. out_of_range.406 "number overflow parsing '1e999'"; drop the "[json.exception...] " tag.
    std::string detail = e.what();
    const auto tag = detail.find("] ");
    if (detail.rfind("[json.exception", 0) == 0 && tag != std::string::npos) detail = detail.substr(tag + 2);
    throw InputError(path + ": invalid JSON: " + detail);
  }
}

nlohmann::json readJsonFile(const std::string& path) { return parseJsonText(readWholeFile(path), path); }

void writeJsonFile(const std::string& path, const nlohmann::ordered_json& doc) {
  writeFileAtomically(path, doc.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n");
}

}  // namespace hairdig
