// One registry of the tunable fields of an Options tree (DESIGN.md "One pipeline"): each entry binds
// a dotted key ("retrieval.coverageWeight") by pointer to one field of one Options instance, with
// its type (bool, int, float, double, size_t or an enum given as names), its default (the field's
// value when it was registered), an inclusive range and a line of help. `--tune KEY=VALUE`,
// `--tune-list`, the tests' HAIRDIG_* switches and saved pipelines all set options through it, so a
// key's name, default, range and help live in one place: the chapter's registration function
// (e.g. registerCaptureOptions in algorithms/capture/CaptureOptionRegistry.h).
//
// Values are parsed strictly: bool true/false/1/0/on/off; integers without fractions or
// exponents; floats finite, no trailing characters; every number inside its range. A wrong key
// or value throws InputError (CLI exit 2) naming the nearest keys, or the type and range.
// Registration mistakes (a key or field registered twice, a default outside its range) are
// programming errors: std::logic_error.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace hairdig {

enum class OptionType { Bool, Int, Float, Double, Size, Enum };
const char* optionTypeName(OptionType t);   // "bool", "int", "float", "double", "size_t", "enum"

// Inclusive [min, max]; minExclusive makes it (min, max] (lengths, steps: "positive").
struct OptionRange {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool minExclusive = false;

  static OptionRange any() { return {}; }
  static OptionRange between(double lo, double hi) { return {lo, hi, false}; }
  static OptionRange atLeast(double lo) { return {lo, std::numeric_limits<double>::infinity(), false}; }
  static OptionRange positive() { return {0.0, std::numeric_limits<double>::infinity(), true}; }
  static OptionRange nonNegative() { return atLeast(0.0); }
  static OptionRange fraction() { return between(0.0, 1.0); }
  bool contains(double v) const { return (minExclusive ? v > min : v >= min) && v <= max; }
  std::string text() const;   // "[0, 1]", "(0, inf)", "[1, 64]"
};

struct OptionEntry {
  std::string key;
  OptionType type = OptionType::Bool;
  OptionRange range;                    // unused for bool and enum
  std::vector<std::string> enumNames;   // enum: the accepted names, in order
  std::string defaultText;              // the value at registration, formatted as value() formats it
  std::string help;
};

class OptionRegistry {
 public:
  // `context` starts every error message ("--tune", "HAIRDIG_SV_OPT"); `listHint`, when set, ends
  // an unknown-key message with where the full list is ("hairdig capture --tune-list").
  explicit OptionRegistry(std::string context = "--tune");
  void setListHint(std::string hint) { listHint_ = std::move(hint); }

  // Keys registered while a Section lives are prefixed "name." (nested sections nest), so the
  // registration of a shared sub-struct (StrandGrowerOptions) serves every place it appears.
  class Section {
   public:
    Section(OptionRegistry& r, const std::string& name);
    ~Section();
    Section(const Section&) = delete;
    Section& operator=(const Section&) = delete;

   private:
    OptionRegistry& r_;
    std::size_t previous_;
  };

  void add(const std::string& key, bool& field, std::string help);
  void add(const std::string& key, int& field, OptionRange range, std::string help);
  void add(const std::string& key, float& field, OptionRange range, std::string help);
  void add(const std::string& key, double& field, OptionRange range, std::string help);
  void add(const std::string& key, std::size_t& field, OptionRange range, std::string help);
  template <class E>
  void addEnum(const std::string& key, E& field, const std::vector<std::pair<std::string, E>>& names, std::string help);

  // "KEY=VALUE": sets the field (InputError on an unknown key, a missing '=', a bad value).
  void apply(const std::string& keyValue);
  void applyAll(const std::vector<std::string>& keyValues);   // in order
  void set(const std::string& key, const std::string& value);
  // Throws exactly what apply would, without changing the field.
  void check(const std::string& keyValue) const;

  bool contains(const std::string& key) const { return find(key) != nullptr; }
  std::string value(const std::string& key) const;   // current value (InputError on an unknown key)
  // "KEY=VALUE" for every entry whose value differs from its default, in registration order:
  // applied to a registry over default Options they reproduce these values (a saved pipeline's
  // --tune arguments).
  std::vector<std::string> changedItems() const;
  const std::vector<OptionEntry>& entries() const { return entries_; }
  std::size_t size() const { return entries_.size(); }
  // Up to `count` registered keys closest to `key` (same last component first, then edit distance).
  std::vector<std::string> nearestKeys(const std::string& key, std::size_t count = 5) const;
  // The aligned table KEY TYPE DEFAULT RANGE HELP, one line per entry, in registration order.
  std::string list() const;

 private:
  struct EnumField {
    std::function<long long()> get;
    std::function<void(long long)> set;
    std::vector<long long> values;   // parallel to OptionEntry::enumNames
    const void* address = nullptr;
  };
  using Field = std::variant<bool*, int*, float*, double*, std::size_t*, EnumField>;

  void addEntry(const std::string& key, OptionType type, OptionRange range, Field field, std::string help,
                std::vector<std::string> enumNames = {});
  const OptionEntry* find(const std::string& key) const;
  std::size_t indexOf(const std::string& key) const;   // throws the unknown-key InputError
  std::string format(std::size_t index) const;
  // Parses `text` for entry `index` and, when `store`, writes the field.
  void assign(std::size_t index, const std::string& text, bool store) const;
  [[noreturn]] void unknownKey(const std::string& key) const;

  std::string context_, listHint_, prefix_;
  std::vector<OptionEntry> entries_;
  std::vector<Field> fields_;
};

template <class E>
void OptionRegistry::addEnum(const std::string& key, E& field, const std::vector<std::pair<std::string, E>>& names,
                             std::string help) {
  static_assert(std::is_enum_v<E>, "addEnum binds an enum field");
  EnumField f;
  f.get = [&field] { return static_cast<long long>(field); };
  f.set = [&field](long long v) { field = static_cast<E>(v); };
  f.address = &field;
  std::vector<std::string> labels;
  for (const auto& [name, value] : names) {
    labels.push_back(name);
    f.values.push_back(static_cast<long long>(value));
  }
  addEntry(key, OptionType::Enum, OptionRange::any(), std::move(f), std::move(help), std::move(labels));
}

}  // namespace hairdig
