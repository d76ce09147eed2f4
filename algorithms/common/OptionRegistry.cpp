#include "algorithms/common/OptionRegistry.h"

#include "model/Error.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace hairdig {

const char* optionTypeName(OptionType t) {
  switch (t) {
    case OptionType::Bool: return "bool";
    case OptionType::Int: return "int";
    case OptionType::Float: return "float";
    case OptionType::Double: return "double";
    case OptionType::Size: return "size_t";
    case OptionType::Enum: return "enum";
  }
  return "?";
}

namespace {

std::string numberText(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (v == std::floor(v) && std::fabs(v) < 1e15) return std::to_string(static_cast<long long>(v));   // 200000, not 2e+05
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

template <class T>
std::string shortest(T v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string lower(std::string s) {
  for (auto& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string lastComponent(const std::string& key) {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// Whole-string integer parse: digits with an optional leading '-' (no fraction, exponent, spaces).
bool parseInteger(const std::string& text, long long& out) {
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, out);
  return r.ec == std::errc() && r.ptr == end && !text.empty();
}

bool parseUnsigned(const std::string& text, unsigned long long& out) {
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, out);
  return r.ec == std::errc() && r.ptr == end && !text.empty();
}

// Whole-string finite decimal ("1", "-0.5", "2e-3"); rejects nan, inf, hex and trailing text.
bool parseReal(const std::string& text, double& out) {
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, out, std::chars_format::general);
  return r.ec == std::errc() && r.ptr == end && !text.empty() && std::isfinite(out);
}

bool parseBool(const std::string& text, bool& out) {
  const std::string t = lower(text);
  if (t == "true" || t == "1" || t == "on") return out = true, true;
  if (t == "false" || t == "0" || t == "off") return out = false, true;
  return false;
}

std::string joined(const std::vector<std::string>& items, const char* sep = ", ") {
  std::string s;
  for (const auto& i : items) s += (s.empty() ? "" : sep) + i;
  return s;
}

}  // namespace

std::string OptionRange::text() const {
  return std::string(minExclusive || std::isinf(min) ? "(" : "[") + numberText(min) + ", " + numberText(max) +
         (std::isinf(max) ? ")" : "]");
}

OptionRegistry::OptionRegistry(std::string context) : context_(std::move(context)) {}

OptionRegistry::Section::Section(OptionRegistry& r, const std::string& name) : r_(r), previous_(r.prefix_.size()) {
  r_.prefix_ += name + ".";
}

OptionRegistry::Section::~Section() { r_.prefix_.resize(previous_); }

void OptionRegistry::add(const std::string& key, bool& field, std::string help) {
  addEntry(key, OptionType::Bool, OptionRange::any(), &field, std::move(help));
}
void OptionRegistry::add(const std::string& key, int& field, OptionRange range, std::string help) {
  addEntry(key, OptionType::Int, range, &field, std::move(help));
}
void OptionRegistry::add(const std::string& key, float& field, OptionRange range, std::string help) {
  addEntry(key, OptionType::Float, range, &field, std::move(help));
}
void OptionRegistry::add(const std::string& key, double& field, OptionRange range, std::string help) {
  addEntry(key, OptionType::Double, range, &field, std::move(help));
}
void OptionRegistry::add(const std::string& key, std::size_t& field, OptionRange range, std::string help) {
  addEntry(key, OptionType::Size, range, &field, std::move(help));
}

void OptionRegistry::addEntry(const std::string& key, OptionType type, OptionRange range, Field field,
                              std::string help, std::vector<std::string> enumNames) {
  const std::string full = prefix_ + key;
  if (key.empty() || full.find('=') != std::string::npos || full.find(' ') != std::string::npos)
    throw std::logic_error("OptionRegistry: bad key '" + full + "'");
  if (find(full)) throw std::logic_error("OptionRegistry: key '" + full + "' registered twice");
  const auto address = [](const Field& f) -> const void* {
    return std::visit(
        [](const auto& p) -> const void* {
          if constexpr (std::is_same_v<std::decay_t<decltype(p)>, EnumField>) return p.address;
          else return p;
        },
        f);
  };
  for (std::size_t i = 0; i < fields_.size(); ++i)
    if (address(fields_[i]) == address(field))
      throw std::logic_error("OptionRegistry: '" + full + "' binds the field of '" + entries_[i].key + "'");
  if (type == OptionType::Size && range.min < 0) range = {0.0, range.max, false};   // counts have no sign
  OptionEntry e;
  e.key = full;
  e.type = type;
  e.range = range;
  e.enumNames = std::move(enumNames);
  e.help = std::move(help);
  entries_.push_back(std::move(e));
  fields_.push_back(std::move(field));
  const std::size_t index = entries_.size() - 1;
  entries_[index].defaultText = format(index);
  // The default must pass the same checks as a tuned value.
  try {
    assign(index, entries_[index].defaultText, false);
  } catch (const InputError& err) {
    throw std::logic_error(std::string("OptionRegistry: the default of '") + full + "' fails its own check: " +
                           err.what());
  }
}

const OptionEntry* OptionRegistry::find(const std::string& key) const {
  for (const auto& e : entries_)
    if (e.key == key) return &e;
  return nullptr;
}

std::size_t OptionRegistry::indexOf(const std::string& key) const {
  for (std::size_t i = 0; i < entries_.size(); ++i)
    if (entries_[i].key == key) return i;
  unknownKey(key);
}

std::vector<std::string> OptionRegistry::nearestKeys(const std::string& key, std::size_t count) const {
  const std::string k = lower(key), kLast = lower(lastComponent(key));
  std::vector<std::pair<std::size_t, std::size_t>> scored;   // (score, index)
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const std::string c = lower(entries_[i].key), cLast = lower(lastComponent(entries_[i].key));
    const std::size_t score = cLast == kLast ? 0 : std::min(editDistance(k, c), editDistance(kLast, cLast) + 1);
    scored.emplace_back(score, i);
  }
  std::stable_sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::string> out;
  for (std::size_t i = 0; i < scored.size() && out.size() < count; ++i) out.push_back(entries_[scored[i].second].key);
  return out;
}

void OptionRegistry::unknownKey(const std::string& key) const {
  std::string msg = context_ + ": unknown key '" + key + "'";
  constexpr std::size_t kListAll = 40;
  if (listHint_.empty() || entries_.size() <= kListAll) {
    std::vector<std::string> all;
    for (const auto& e : entries_) all.push_back(e.key);
    throw InputError(msg + "; valid keys: " + joined(all));
  }
  // The keys of the deepest section the key names, then the nearest others.
  std::vector<std::string> shown;
  for (std::string section = key; section.rfind('.') != std::string::npos && shown.empty();) {
    section.resize(section.rfind('.') + 1);
    for (const auto& e : entries_)
      if (e.key.compare(0, section.size(), section) == 0) shown.push_back(e.key);
    if (shown.empty()) section.pop_back();
  }
  for (const auto& n : nearestKeys(key))
    if (std::find(shown.begin(), shown.end(), n) == shown.end()) shown.push_back(n);
  throw InputError(msg + "; nearest: " + joined(shown) + " (" + listHint_ + " lists all " +
                   std::to_string(entries_.size()) + " keys)");
}

std::string OptionRegistry::format(std::size_t index) const {
  const OptionEntry& e = entries_[index];
  return std::visit(
      [&e](const auto& p) -> std::string {
        using P = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<P, EnumField>) {
          const long long v = p.get();
          for (std::size_t i = 0; i < p.values.size(); ++i)
            if (p.values[i] == v) return e.enumNames[i];
          return std::to_string(v);
        } else if constexpr (std::is_same_v<P, bool*>) {
          return *p ? "true" : "false";
        } else if constexpr (std::is_same_v<P, int*> || std::is_same_v<P, std::size_t*>) {
          return std::to_string(*p);
        } else {
          return shortest(*p);
        }
      },
      fields_[index]);
}

void OptionRegistry::assign(std::size_t index, const std::string& text, bool store) const {
  const OptionEntry& e = entries_[index];
  const auto bad = [&](const std::string& expected) {
    throw InputError(context_ + ": " + e.key + " expects " + expected + ", got '" + text + "'");
  };
  const std::string inRange = " in " + e.range.text();
  const Field& f = fields_[index];
  switch (e.type) {
    case OptionType::Bool: {
      bool v = false;
      if (!parseBool(text, v)) bad("a bool (true/false, 1/0, on/off)");
      if (store) *std::get<bool*>(f) = v;
      return;
    }
    case OptionType::Int: {
      long long v = 0;
      if (!parseInteger(text, v) || v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max() ||
          !e.range.contains(double(v)))
        bad("an int" + inRange);
      if (store) *std::get<int*>(f) = int(v);
      return;
    }
    case OptionType::Size: {
      unsigned long long v = 0;
      if (!parseUnsigned(text, v) || !e.range.contains(double(v))) bad("a size_t (a count, no sign)" + inRange);
      if (store) *std::get<std::size_t*>(f) = std::size_t(v);
      return;
    }
    case OptionType::Float: {
      double v = 0;
      // Compared in float: a bound like 1.6 must accept the float default 1.6f (1.6000000238...).
      const OptionRange r{double(float(e.range.min)), double(float(e.range.max)), e.range.minExclusive};
      if (!parseReal(text, v) || !std::isfinite(float(v)) || !r.contains(double(float(v))))
        bad("a finite float" + inRange);
      if (store) *std::get<float*>(f) = float(v);
      return;
    }
    case OptionType::Double: {
      double v = 0;
      if (!parseReal(text, v) || !e.range.contains(v)) bad("a finite double" + inRange);
      if (store) *std::get<double*>(f) = v;
      return;
    }
    case OptionType::Enum: {
      const EnumField& ef = std::get<EnumField>(f);
      for (std::size_t i = 0; i < e.enumNames.size(); ++i)
        if (e.enumNames[i] == text) {
          if (store) ef.set(ef.values[i]);
          return;
        }
      bad("one of " + joined(e.enumNames));
    }
  }
}

void OptionRegistry::set(const std::string& key, const std::string& value) { assign(indexOf(key), value, true); }

void OptionRegistry::apply(const std::string& keyValue) {
  const auto eq = keyValue.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(context_ + ": '" + keyValue + "' is not KEY=VALUE");
  set(keyValue.substr(0, eq), keyValue.substr(eq + 1));
}

void OptionRegistry::check(const std::string& keyValue) const {
  const auto eq = keyValue.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(context_ + ": '" + keyValue + "' is not KEY=VALUE");
  assign(indexOf(keyValue.substr(0, eq)), keyValue.substr(eq + 1), false);
}

void OptionRegistry::applyAll(const std::vector<std::string>& keyValues) {
  for (const auto& kv : keyValues) apply(kv);
}

std::string OptionRegistry::value(const std::string& key) const { return format(indexOf(key)); }

std::vector<std::string> OptionRegistry::changedItems() const {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const std::string now = format(i);
    if (now != entries_[i].defaultText) out.push_back(entries_[i].key + "=" + now);
  }
  return out;
}

std::string OptionRegistry::list() const {
  std::vector<std::string> ranges;
  std::size_t wKey = 3, wType = 4, wDefault = 7, wRange = 5;
  for (const auto& e : entries_) {
    ranges.push_back(e.type == OptionType::Bool   ? "true|false"
                     : e.type == OptionType::Enum ? joined(e.enumNames, "|")
                                                  : e.range.text());
    wKey = std::max(wKey, e.key.size());
    wType = std::max(wType, std::string(optionTypeName(e.type)).size());
    wDefault = std::max(wDefault, e.defaultText.size());
    wRange = std::max(wRange, ranges.back().size());
  }
  std::ostringstream out;
  const auto row = [&](const std::string& k, const std::string& t, const std::string& d, const std::string& r,
                       const std::string& h) {
    std::string line = k + std::string(wKey - k.size() + 2, ' ') + t + std::string(wType - t.size() + 2, ' ') + d +
                       std::string(wDefault - d.size() + 2, ' ') + r + std::string(wRange - r.size() + 2, ' ') + h;
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out << line << '\n';
  };
  row("KEY", "TYPE", "DEFAULT", "RANGE", "HELP");
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const OptionEntry& e = entries_[i];
    row(e.key, optionTypeName(e.type), e.defaultText, ranges[i], e.help);
  }
  return out.str();
}

}  // namespace hairdig
