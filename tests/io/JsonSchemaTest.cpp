#include "io/json/JsonSchema.h"
#include "io/json/StrokesJson.h"
#include "model/Error.h"

#include "IoTestUtil.h"

#include <gtest/gtest.h>

#include <random>

using namespace hairdig;
using hairdig::test::tempDir;
using hairdig::test::writeBytes;
using hairdig::test::RemoveAll;
using hairdig::test::inputErrorOf;

namespace {

const char* kStrokes = R"({"format": "hairdig-strokes", "version": 1, "image_width": 640, "image_height": 480,
  "strokes": [
    {"kind": "guide", "photo": 0, "points": [[1.5, 2.25], [10, 20], [30.125, 40]]},
    {"kind": "example", "points": [[5, 5], [6, 7]]},
    {"kind": "cut", "photo": 2, "points": [[0, 0], [100, 0], [100, 100]]}
  ]})";

std::string withThirdStroke(const std::string& body) {
  return std::string(R"({"format": "hairdig-strokes", "version": 1, "strokes": [
    {"kind": "guide", "points": [[1, 2]]}, {"kind": "guide", "points": [[1, 2]]}, )") +
         body + "]}";
}

}  // namespace

TEST(JsonSchema, SyntaxErrorNamesFileAndByte) {
  const auto dir = tempDir();
  const RemoveAll cleanup{dir};
  const std::string p = (dir / "bad.json").string();
  writeBytes(p, "{\"a\": tru}");
  const std::string msg = inputErrorOf([&] { readJsonFile(p); });
  EXPECT_EQ(msg.rfind(p + ": JSON syntax error at byte ", 0), 0u) << msg;
  EXPECT_NE(msg.find("at byte 9 (line 1, column 10)"), std::string::npos) << msg;
  writeBytes(p, "{\"a\": 1,\n \"b\": [1, 2,, 3]}");
  const std::string m2 = inputErrorOf([&] { readJsonFile(p); });
  EXPECT_NE(m2.find("(line 2, column "), std::string::npos) << m2;
  writeBytes(p, "");
  EXPECT_NE(inputErrorOf([&] { readJsonFile(p); }).find("JSON syntax error"), std::string::npos);
  EXPECT_NE(inputErrorOf([&] { readJsonFile((dir / "missing.json").string()); }).find("missing.json: cannot open"),
            std::string::npos);
}

TEST(JsonSchema, DuplicateKeysRejectedWithPath) {
  const auto dir = tempDir();
  const RemoveAll cleanup{dir};
  const std::string p = (dir / "dup.json").string();
  writeBytes(p, R"({"a": [{"x": 1}, {"y": 2, "z": {"k": 1, "k": 2}}]})");
  EXPECT_EQ(inputErrorOf([&] { readJsonFile(p); }), p + ": duplicate key /a/1/z/k");
  writeBytes(p, R"({"a": 1, "b": [[1], [2, {"c": 3}], {"d": 4, "d": 5}]})");
  EXPECT_EQ(inputErrorOf([&] { readJsonFile(p); }), p + ": duplicate key /b/2/d");
  // The same key in sibling objects is fine.
  writeBytes(p, R"({"a": [{"x": 1}, {"x": 2}]})");
  EXPECT_NO_THROW(readJsonFile(p));
}

TEST(JsonSchema, CursorChecksTypesRangesAndKeys) {
  nlohmann::json j = nlohmann::json::parse(
      R"({"n": 1.5, "i": 3, "f": 4.0, "s": "x", "b": true, "a": [1, 2], "o": {"we/ird~": 1}})");
  j["big"] = NAN;   // cannot come from a parsed file, but from a program
  const JsonCursor c(j, "doc.json");
  EXPECT_DOUBLE_EQ(c["n"].number(), 1.5);
  EXPECT_EQ(c["i"].integer(0, 10), 3);
  EXPECT_EQ(c["f"].integer(0, 10), 4);   // integral floats are integers
  EXPECT_EQ(c["s"].string(), "x");
  EXPECT_TRUE(c["b"].boolean());
  EXPECT_EQ(c["a"].size(), 2u);
  EXPECT_EQ(inputErrorOf([&] { c["n"].integer(0, 10); }), "doc.json: /n: expected an integer, got 1.5");
  EXPECT_EQ(inputErrorOf([&] { c["i"].integer(5, 10); }), "doc.json: /i: value 3 out of range [5, 10]");
  EXPECT_EQ(inputErrorOf([&] { c["s"].number(); }), "doc.json: /s: expected a number, got string");
  EXPECT_EQ(inputErrorOf([&] { c["b"].number(); }), "doc.json: /b: expected a number, got boolean");
  EXPECT_EQ(inputErrorOf([&] { c["big"].number(); }), "doc.json: /big: expected a finite number");
  EXPECT_EQ(inputErrorOf([&] { c["a"].requireSize(3); }), "doc.json: /a: expected an array of 3 elements, got 2");
  EXPECT_EQ(inputErrorOf([&] { c["a"][0].string(); }), "doc.json: /a/0: expected a string, got number");
  EXPECT_EQ(inputErrorOf([&] { c["nope"]; }), "doc.json: missing key /nope");
  EXPECT_EQ(inputErrorOf([&] { c["o"].allowOnly({}); }), "doc.json: unknown key /o/we~1ird~0");
  EXPECT_EQ(inputErrorOf([&] { c.requireFormat("hairdig-x", 1); }), "doc.json: missing key /format");
  EXPECT_EQ(inputErrorOf([&] { c["a"].requireObject(); }), "doc.json: /a: expected an object, got array");
}

TEST(JsonStrokes, ReadsAllFieldsAndRoundTripsExactly) {
  const auto dir = tempDir();
  const RemoveAll cleanup{dir};
  const std::string p = (dir / "strokes.json").string();
  writeBytes(p, kStrokes);
  const StrokesDocument doc = readStrokesDocument(p);
  ASSERT_EQ(doc.strokes.size(), 3u);
  EXPECT_EQ(doc.imageWidth, 640);
  EXPECT_EQ(doc.imageHeight, 480);
  EXPECT_EQ(doc.strokes[0].kind, StrokeKind::Guide);
  EXPECT_EQ(doc.strokes[1].kind, StrokeKind::Example);
  EXPECT_EQ(doc.strokes[2].kind, StrokeKind::Cut);
  EXPECT_EQ(doc.strokes[1].photoIndex, 0);   // default
  EXPECT_EQ(doc.strokes[2].photoIndex, 2);
  ASSERT_EQ(doc.strokes[0].points.size(), 3u);
  EXPECT_EQ(doc.strokes[0].points[0], Eigen::Vector2f(1.5f, 2.25f));
  EXPECT_EQ(doc.strokes[0].points[2], Eigen::Vector2f(30.125f, 40.f));

  // Arbitrary floats survive a write/read cycle bit for bit.
  std::vector<Stroke2D> strokes = doc.strokes;
  strokes[1].points.emplace_back(0.1f, 1.f / 3.f);
  strokes[1].points.emplace_back(-1234.5678f, 1e-7f);
  const std::string q = (dir / "out.json").string();
  writeStrokesJson(q, strokes, 800, 600);
  const StrokesDocument back = readStrokesDocument(q);
  ASSERT_EQ(back.strokes.size(), strokes.size());
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    EXPECT_EQ(back.strokes[i].kind, strokes[i].kind);
    EXPECT_EQ(back.strokes[i].photoIndex, strokes[i].photoIndex);
    EXPECT_EQ(back.strokes[i].points, strokes[i].points);
  }
  EXPECT_EQ(back.imageWidth, 800);
  EXPECT_EQ(readStrokesJson(q).size(), 3u);
  EXPECT_TRUE(hairdig::test::noTemporaries(dir));
  writeStrokesJson(q, {});
  const StrokesDocument empty = readStrokesDocument(q);
  EXPECT_TRUE(empty.strokes.empty());
  EXPECT_FALSE(empty.imageWidth.has_value());
}

TEST(JsonStrokes, RejectsBadDocumentsWithPath) {
  const auto dir = tempDir();
  const RemoveAll cleanup{dir};
  const std::string p = (dir / "strokes.json").string();
  auto err = [&](const std::string& text) {
    writeBytes(p, text);
    return inputErrorOf([&] { readStrokesJson(p); });
  };
  EXPECT_EQ(err(withThirdStroke(R"({"kind": "guide", "colour": "red", "points": [[1, 2]]})")),
            p + ": unknown key /strokes/2/colour");
  EXPECT_EQ(err(withThirdStroke(R"({"kind": "guide"})")), p + ": missing key /strokes/2/points");
  EXPECT_EQ(err(withThirdStroke(R"({"kind": "comb", "points": [[1, 2]]})")),
            p + ": /strokes/2/kind: unknown stroke kind \"comb\" (expected guide, example or cut)");
  EXPECT_EQ(err(withThirdStroke(R"({"kind": "guide", "photo": "zero", "points": [[1, 2]]})")),
            p + ": /strokes/2/photo: expected an integer, got string");
  EXPECT_EQ(err(withThirdStroke(R"({"kind": "guide", "photo": -1, "points": [[1, 2]]})")),
            p + ": /strokes/2/photo: value -1 out of range [0, 1048576]");
  EXPECT_EQ(err(withThirdStroke(R"({"kind": "guide", "points": [[1, 2], [3]]})")),
            p + ": /strokes/2/points/1: expected an array of 2 elements, got 1");
  EXPECT_EQ(err(withThirdStroke(R"({"kind": "guide", "points": [[1, 2], [3, null]]})")),
            p + ": /strokes/2/points/1/1: expected a number, got null");
  EXPECT_EQ(err(withThirdStroke(R"({"kind": "guide", "points": [[1, 2], [3, 1e999]]})")),
            p + ": invalid JSON: number overflow parsing '1e999'");
  EXPECT_EQ(err(withThirdStroke(R"({"kind": "guide", "points": []})")),
            p + ": /strokes/2/points: a stroke needs at least one point");
  EXPECT_NE(err(withThirdStroke(R"({"kind": "guide", "points": [[NaN, 1]]})")).find("JSON syntax error"),
            std::string::npos);
  EXPECT_EQ(err(R"({"format": "hairdig-strokes", "version": 1, "strokes": [], "extra": 1})"),
            p + ": unknown key /extra");
  EXPECT_EQ(err(R"({"format": "hairdig-cameras", "version": 1, "strokes": []})"),
            p + ": /format: expected \"hairdig-strokes\", got \"hairdig-cameras\"");
  EXPECT_EQ(err(R"({"format": "hairdig-strokes", "version": 2, "strokes": []})"),
            p + ": /version: unsupported version 2 (this build reads versions 1 to 1)");
  EXPECT_EQ(err(R"({"format": "hairdig-strokes", "version": 1})"), p + ": missing key /strokes");
  EXPECT_EQ(err(R"({"format": "hairdig-strokes", "version": 1, "image_width": 5, "strokes": []})"),
            p + ": image_width and image_height must be given together");
  EXPECT_EQ(err(R"({"format": "hairdig-strokes", "version": 1, "strokes": {}})"),
            p + ": /strokes: expected an array, got object");
  EXPECT_EQ(err(R"([1, 2])"), p + ": /: expected an object, got array");
}

TEST(JsonStrokes, WriterRefusesUnreadableStrokesAndLeavesNoFile) {
  const auto dir = tempDir();
  const RemoveAll cleanup{dir};
  const std::string p = (dir / "w.json").string();
  Stroke2D s;
  s.points = {Eigen::Vector2f(1, 2), Eigen::Vector2f(NAN, 2)};
  EXPECT_THROW(writeStrokesJson(p, {s}), std::invalid_argument);
  s.points.clear();
  EXPECT_THROW(writeStrokesJson(p, {s}), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(p));
  EXPECT_TRUE(hairdig::test::noTemporaries(dir));
  EXPECT_ANY_THROW(writeStrokesJson((dir / "no" / "such" / "dir.json").string(), {}));
}

TEST(JsonStrokes, RandomCorruptionsOnlyEverRaiseInputError) {
  const std::string p = "fuzz.json";
  const std::string good = kStrokes;
  std::mt19937 rng(11);
  const std::string alphabet = "{}[]\",:0123456789.-eE tnfrualsx\\/";
  int accepted = 0;
  for (int iter = 0; iter < 3000; ++iter) {
    std::string s = good;
    const int edits = 1 + int(rng() % 3);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = rng() % s.size();
      switch (rng() % 3) {
        case 0: s[at] = alphabet[rng() % alphabet.size()]; break;
        case 1: s.erase(at, 1 + rng() % 8); break;
        default: s.insert(at, 1, alphabet[rng() % alphabet.size()]); break;
      }
    }
    try {
      const auto strokes = parseStrokesDocument(s, p).strokes;
      for (const auto& st : strokes) {
        EXPECT_FALSE(st.points.empty());
        for (const auto& q : st.points) EXPECT_TRUE(q.allFinite());
      }
      ++accepted;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(p + ": ", 0), 0u) << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not an InputError: " << e.what() << "\n" << s;
    }
  }
  EXPECT_GT(accepted, 0);   // some edits (inside numbers) keep the document valid
  EXPECT_LT(accepted, 3000);
}
