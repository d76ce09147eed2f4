// OptionRegistry: strict typed parsing, range checks, unknown keys answered with the valid or the
// nearest keys, defaults captured at registration, sections, registration mistakes, the table.
#include "algorithms/common/OptionRegistry.h"
#include "model/Error.h"

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace hairdig;

namespace {

enum class Mode { Fast, Exact, Off };

struct Inner {
  float radiusMm = 2.5f;
  bool enabled = true;
};

struct Opts {
  bool flag = false;
  int count = 4;
  float weight = 0.5f;
  double alpha = 10.0;
  std::size_t samples = 100;
  std::uint64_t seed = 7;
  Mode mode = Mode::Exact;
  float scale = 1.6f;   // the range's upper bound itself, in float
  Inner inner;
};

void registerOpts(OptionRegistry& r, Opts& o) {
  using R = OptionRange;
  r.add("flag", o.flag, "a switch");
  r.add("count", o.count, R::between(1, 10), "how many");
  r.add("weight", o.weight, R::fraction(), "a share");
  r.add("alpha", o.alpha, R::positive(), "a weight");
  r.add("samples", o.samples, R::between(2, 1000), "points per strand");
  r.add("seed", o.seed, R::any(), "random seed");
  r.addEnum("mode", o.mode, {{"fast", Mode::Fast}, {"exact", Mode::Exact}, {"off", Mode::Off}}, "the method");
  r.add("scale", o.scale, R::between(0.6, 1.6), "scale bound");
  OptionRegistry::Section s(r, "inner");
  r.add("radiusMm", o.inner.radiusMm, R::positive(), "radius (mm)");
  r.add("enabled", o.inner.enabled, "inner switch");
}

std::string errorOf(OptionRegistry& r, const std::string& item) {
  try {
    r.apply(item);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(OptionRegistry, BooleansAcceptTheSixSpellingsOnly) {
  Opts o;
  OptionRegistry r;
  registerOpts(r, o);
  for (const char* t : {"true", "1", "on", "TRUE", "On"}) {
    o.flag = false;
    r.apply(std::string("flag=") + t);
    EXPECT_TRUE(o.flag) << t;
  }
  for (const char* f : {"false", "0", "off", "False"}) {
    o.flag = true;
    r.apply(std::string("flag=") + f);
    EXPECT_FALSE(o.flag) << f;
  }
  o.flag = true;
  for (const char* bad : {"yes", "2", "0.0", "", " 1", "truex"}) {
    const std::string err = errorOf(r, std::string("flag=") + bad);
    EXPECT_NE(err.find("flag expects a bool"), std::string::npos) << bad << ": " << err;
    EXPECT_TRUE(o.flag) << "a rejected value must leave the field alone: " << bad;
  }
}

TEST(OptionRegistry, IntegersRejectFractionsGarbageAndValuesOutsideTheRange) {
  Opts o;
  OptionRegistry r;
  registerOpts(r, o);
  r.apply("count=7");
  EXPECT_EQ(o.count, 7);
  r.apply("count=1");
  r.apply("count=10");
  EXPECT_EQ(o.count, 10);
  for (const char* bad : {"1.5", "2.0", "1e1", "7x", "", "+3", "0", "11", "-1", "99999999999"}) {
    const std::string err = errorOf(r, std::string("count=") + bad);
    EXPECT_NE(err.find("count expects an int in [1, 10]"), std::string::npos) << bad << ": " << err;
    EXPECT_EQ(o.count, 10) << bad;
  }
  // size_t: counts without sign; the 64-bit seed takes the full range.
  r.apply("samples=2");
  EXPECT_EQ(o.samples, 2u);
  EXPECT_NE(errorOf(r, "samples=-5").find("samples expects a size_t"), std::string::npos);
  EXPECT_NE(errorOf(r, "samples=1").find("[2, 1000]"), std::string::npos);
  EXPECT_NE(errorOf(r, "samples=3.0").find("size_t"), std::string::npos);
  r.apply("seed=18446744073709551615");
  EXPECT_EQ(o.seed, 18446744073709551615ull);
}

TEST(OptionRegistry, RealsAreFiniteWholeStringsInsideTheRange) {
  Opts o;
  OptionRegistry r;
  registerOpts(r, o);
  r.apply("weight=0.25");
  EXPECT_FLOAT_EQ(o.weight, 0.25f);
  r.apply("weight=1e-3");
  EXPECT_FLOAT_EQ(o.weight, 0.001f);
  r.apply("alpha=2.5e2");
  EXPECT_DOUBLE_EQ(o.alpha, 250.0);
  for (const char* bad : {"nan", "inf", "-inf", "1.0abc", "", "0x1p3", "1,5", "1.1", "-0.1"}) {
    const std::string err = errorOf(r, std::string("weight=") + bad);
    EXPECT_NE(err.find("weight expects a finite float in [0, 1]"), std::string::npos) << bad << ": " << err;
  }
  EXPECT_FLOAT_EQ(o.weight, 0.001f);
  // (0, inf): zero is out; a double beyond its range is not finite.
  EXPECT_NE(errorOf(r, "alpha=0").find("alpha expects a finite double in (0, inf)"), std::string::npos);
  EXPECT_NE(errorOf(r, "alpha=1e400").find("double"), std::string::npos);
  EXPECT_NE(errorOf(r, "inner.radiusMm=1e39").find("float"), std::string::npos);   // overflows float
  // A float bound compares in float: 1.6 accepts 1.6f, rejects the next float up.
  r.apply("scale=1.6");
  EXPECT_NE(errorOf(r, "scale=1.6000002").find("[0.6, 1.6]"), std::string::npos);
}

TEST(OptionRegistry, EnumsTakeTheirNames) {
  Opts o;
  OptionRegistry r;
  registerOpts(r, o);
  r.apply("mode=off");
  EXPECT_EQ(o.mode, Mode::Off);
  EXPECT_EQ(r.value("mode"), "off");
  const std::string err = errorOf(r, "mode=1");
  EXPECT_NE(err.find("mode expects one of fast, exact, off"), std::string::npos) << err;
  EXPECT_EQ(o.mode, Mode::Off);
}

TEST(OptionRegistry, ApplyingAKeyChangesExactlyThatField) {
  const Opts ref;
  const std::vector<std::string> items = {"flag=on", "count=9", "weight=0.75", "alpha=3", "samples=50",
                                          "seed=11", "mode=fast", "scale=0.7", "inner.radiusMm=4", "inner.enabled=off"};
  for (std::size_t k = 0; k < items.size(); ++k) {
    Opts o;
    OptionRegistry r;
    registerOpts(r, o);
    r.apply(items[k]);
    const bool changed[] = {o.flag != ref.flag,       o.count != ref.count,       o.weight != ref.weight,
                            o.alpha != ref.alpha,     o.samples != ref.samples,   o.seed != ref.seed,
                            o.mode != ref.mode,       o.scale != ref.scale,       o.inner.radiusMm != ref.inner.radiusMm,
                            o.inner.enabled != ref.inner.enabled};
    for (std::size_t j = 0; j < items.size(); ++j) EXPECT_EQ(changed[j], j == k) << items[k] << " vs field " << j;
  }
}

TEST(OptionRegistry, DefaultsAreTheFieldsAtRegistrationAndSectionsPrefixKeys) {
  Opts o;
  o.count = 6;   // a caller's value before registration is the default
  OptionRegistry r;
  registerOpts(r, o);
  std::vector<std::string> keys;
  for (const auto& e : r.entries()) keys.push_back(e.key);
  EXPECT_EQ(keys, (std::vector<std::string>{"flag", "count", "weight", "alpha", "samples", "seed", "mode", "scale",
                                            "inner.radiusMm", "inner.enabled"}));
  EXPECT_EQ(r.entries()[1].defaultText, "6");
  EXPECT_EQ(r.entries()[2].defaultText, "0.5");
  EXPECT_EQ(r.entries()[7].defaultText, "1.6");   // the shortest text that reads back as 1.6f
  EXPECT_EQ(r.entries()[6].defaultText, "exact");
  EXPECT_EQ(r.entries()[8].defaultText, "2.5");
  o.count = 2;   // later changes show in value(), not in the default
  EXPECT_EQ(r.value("count"), "2");
  EXPECT_EQ(r.entries()[1].defaultText, "6");
  EXPECT_EQ(r.entries()[1].type, OptionType::Int);
  EXPECT_EQ(r.entries()[4].type, OptionType::Size);
  EXPECT_TRUE(r.contains("inner.enabled"));
  EXPECT_FALSE(r.contains("enabled"));
}

TEST(OptionRegistry, ChangedItemsReproduceTheValuesOnDefaults) {
  Opts o;
  OptionRegistry r;
  registerOpts(r, o);
  EXPECT_TRUE(r.changedItems().empty());
  o.weight = 0.1f;   // not exactly representable: the text must still read back to the same float
  o.mode = Mode::Off;
  o.inner.enabled = false;
  o.seed = 18446744073709551615ull;
  const std::vector<std::string> items = r.changedItems();
  EXPECT_EQ(items, (std::vector<std::string>{"weight=0.1", "seed=18446744073709551615", "mode=off",
                                             "inner.enabled=false"}));
  Opts fresh;
  OptionRegistry f;
  registerOpts(f, fresh);
  f.applyAll(items);
  EXPECT_EQ(fresh.weight, o.weight);
  EXPECT_EQ(fresh.mode, o.mode);
  EXPECT_EQ(fresh.inner.enabled, o.inner.enabled);
  EXPECT_EQ(fresh.seed, o.seed);
  EXPECT_EQ(fresh.count, o.count);
}

TEST(OptionRegistry, CheckValidatesWithoutWriting) {
  Opts o;
  OptionRegistry r;
  registerOpts(r, o);
  EXPECT_NO_THROW(r.check("count=9"));
  EXPECT_EQ(o.count, 4);
  EXPECT_THROW(r.check("count=0"), InputError);
  EXPECT_THROW(r.check("nokey=1"), InputError);
  EXPECT_THROW(r.check("count"), InputError);
}

TEST(OptionRegistry, UnknownKeysListTheValidKeysOrTheNearest) {
  Opts o;
  OptionRegistry r("HAIRDIG_TEST");
  registerOpts(r, o);
  // A small registry lists every key.
  std::string err = errorOf(r, "bogus=1");
  EXPECT_EQ(err.rfind("HAIRDIG_TEST: unknown key 'bogus'", 0), 0u) << err;
  for (const auto& e : r.entries()) EXPECT_NE(err.find(e.key), std::string::npos) << e.key << " in " << err;
  EXPECT_NE(errorOf(r, "count").find("is not KEY=VALUE"), std::string::npos);
  EXPECT_NE(errorOf(r, "=3").find("is not KEY=VALUE"), std::string::npos);

  // A large one with a list hint: the keys of the named section, then the nearest, then the hint.
  struct Big {
    float v[60] = {};
  } big;
  OptionRegistry b;
  b.setListHint("'tool --tune-list'");
  for (int i = 0; i < 30; ++i) b.add("alpha.knob" + std::to_string(i), big.v[i], OptionRange::any(), "");
  for (int i = 30; i < 58; ++i) b.add("beta.gamma.dial" + std::to_string(i), big.v[i], OptionRange::any(), "");
  b.add("retrieval.coverageWeight", big.v[58], OptionRange::any(), "");
  b.add("retrieval.coverageCellPx", big.v[59], OptionRange::any(), "");
  err = errorOf(b, "beta.gamma.nonsense=1");
  EXPECT_NE(err.find("beta.gamma.dial30"), std::string::npos) << err;
  EXPECT_NE(err.find("beta.gamma.dial57"), std::string::npos) << err;
  EXPECT_EQ(err.find("alpha.knob29,"), std::string::npos) << "not every key: " << err;
  EXPECT_NE(err.find("'tool --tune-list' lists all 60 keys"), std::string::npos) << err;
  // Misspelt or without its section: the intended key comes first.
  EXPECT_EQ(b.nearestKeys("coverageWeight", 1), std::vector<std::string>{"retrieval.coverageWeight"});
  EXPECT_EQ(b.nearestKeys("retrieval.coverageWeigth", 1), std::vector<std::string>{"retrieval.coverageWeight"});
  EXPECT_EQ(b.nearestKeys("coverageCell", 1), std::vector<std::string>{"retrieval.coverageCellPx"});
  err = errorOf(b, "coverageWeight=1");
  EXPECT_NE(err.find("nearest: retrieval.coverageWeight"), std::string::npos) << err;
}

TEST(OptionRegistry, RegistrationMistakesAreLogicErrors) {
  Opts o;
  OptionRegistry r;
  r.add("count", o.count, OptionRange::between(1, 10), "");
  EXPECT_THROW(r.add("count", o.weight, OptionRange::any(), ""), std::logic_error);       // key twice
  EXPECT_THROW(r.add("count2", o.count, OptionRange::any(), ""), std::logic_error);       // field twice
  EXPECT_THROW(r.add("alpha", o.alpha, OptionRange::between(0, 1), ""), std::logic_error);  // default 10 outside
  EXPECT_THROW(r.add("a=b", o.flag, ""), std::logic_error);
  EXPECT_THROW(r.addEnum("mode", o.mode, {{"fast", Mode::Fast}}, ""), std::logic_error);   // default not named
}

TEST(OptionRegistry, ListIsAnAlignedTableOfKeyTypeDefaultRangeHelp) {
  Opts o;
  OptionRegistry r;
  registerOpts(r, o);
  std::istringstream in(r.list());
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), r.size() + 1);
  EXPECT_EQ(lines[0].rfind("KEY", 0), 0u);
  const std::size_t typeColumn = lines[0].find("TYPE"), defaultColumn = lines[0].find("DEFAULT"),
                    rangeColumn = lines[0].find("RANGE"), helpColumn = lines[0].find("HELP");
  ASSERT_NE(helpColumn, std::string::npos);
  for (std::size_t i = 0; i < r.size(); ++i) {
    const OptionEntry& e = r.entries()[i];
    const std::string& l = lines[i + 1];
    EXPECT_EQ(l.substr(0, e.key.size() + 1), e.key + " ") << l;
    EXPECT_EQ(l.substr(typeColumn, std::string(optionTypeName(e.type)).size()), optionTypeName(e.type)) << l;
    EXPECT_EQ(l.substr(defaultColumn, e.defaultText.size()), e.defaultText) << l;
    EXPECT_EQ(l.substr(helpColumn), e.help) << l;
  }
  EXPECT_EQ(lines[2].substr(rangeColumn, 7), "[1, 10]");
  EXPECT_EQ(lines[4].substr(rangeColumn, 8), "(0, inf)");
  EXPECT_EQ(lines[6].substr(rangeColumn, 8), "[0, inf)");   // a size_t has no sign
  EXPECT_EQ(lines[7].substr(rangeColumn, 14), "fast|exact|off");
  EXPECT_EQ(lines[1].substr(rangeColumn, 10), "true|false");
  EXPECT_EQ(OptionRange::between(1, 200000).text(), "[1, 200000]");
  EXPECT_EQ(OptionRange::between(0.01, 2.5).text(), "[0.01, 2.5]");
}
