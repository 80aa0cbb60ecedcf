#include "bvhlab/io/json_reader.h"

#include <gtest/gtest.h>

#include <string>

namespace bvhlab {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_json(text);
  } catch (const JsonError& e) {
    return e.what();
  }
  return "";
}

// The tuned file's shape: nested objects and arrays, numbers kept as written.
TEST(JsonReader, ReadsNestedValuesAndKeepsNumbersAsWritten) {
  const JsonValue v = parse_json(
      R"({"kind": "tuned_cutoff", "cutoff": 16, "n": [10000, 1e5], "score": 1.0015,
          "evidence": [{"cutoff": 1, "ok": false}], "none": null, "yes": true})");
  ASSERT_EQ(v.kind(), JsonValue::Kind::object);
  EXPECT_EQ(v.find("kind")->text(), "tuned_cutoff");
  EXPECT_EQ(v.find("cutoff")->as_uint64(), 16u);
  EXPECT_EQ(v.find("n")->items().at(1).text(), "1e5");
  EXPECT_EQ(v.find("score")->text(), "1.0015");
  EXPECT_EQ(v.find("evidence")->items().at(0).find("cutoff")->as_uint64(), 1u);
  EXPECT_EQ(v.find("none")->kind(), JsonValue::Kind::null);
  EXPECT_EQ(v.find("yes")->kind(), JsonValue::Kind::boolean);
  EXPECT_EQ(v.find("missing"), nullptr);
  EXPECT_EQ(v.find("n")->find("x"), nullptr);  // not an object
}

TEST(JsonReader, DecodesEscapes) {
  const JsonValue v = parse_json(R"(["a\"b\\c\/\n\t", "\u00e9\u20ac", "\ud83d\ude00"])");
  EXPECT_EQ(v.items()[0].text(), "a\"b\\c/\n\t");
  EXPECT_EQ(v.items()[1].text(), "\xC3\xA9\xE2\x82\xAC");
  EXPECT_EQ(v.items()[2].text(), "\xF0\x9F\x98\x80");
}

// Only a whole number without sign, fraction or exponent that fits is one.
TEST(JsonReader, WholeNumbersOnlyWhenWrittenAsSuchAndInRange) {
  EXPECT_EQ(parse_json("0").as_uint64(), 0u);
  EXPECT_EQ(parse_json("18446744073709551615").as_uint64(), UINT64_MAX);
  for (const char* text : {"18446744073709551616", "99999999999999999999999", "-1", "16.0", "1e3",
                           "\"16\"", "true", "null", "[16]"})
    EXPECT_EQ(parse_json(text).as_uint64(), std::nullopt) << text;
}

TEST(JsonReader, ErrorsSayWhereAndWhat) {
  EXPECT_EQ(error_of("{\n  \"a\": 1,\n}"), "line 3 column 1: expected a key in quotes");
  EXPECT_EQ(error_of("{\"a\": 1} x"), "line 1 column 10: unexpected text after the value");
  EXPECT_EQ(error_of("{\"a\": 1, \"a\": 2}"), "line 1 column 10: key 'a' given twice");
  EXPECT_EQ(error_of(""), "line 1 column 1: unexpected end of text");
  EXPECT_EQ(error_of("{\"a\" 1}"), "line 1 column 6: expected ':' after a key");
  EXPECT_EQ(error_of("[1 2]"), "line 1 column 4: expected ',' or ']'");
}

TEST(JsonReader, RefusesWhatTheGrammarDoesNot) {
  for (const char* text :
       {"012",       "-",       "1.",          ".5",          "1e",          "+1",   "\"open",
        "\"a\x01\"", "\"\\x\"", "\"\\ud800\"", "\"\\udc00\"", "\"\\u12G4\"", "[1,]", "{,}",
        "nul",       "True",    "'a'",         "{\"a\":}",    "[",           "{"})
    EXPECT_NE(error_of(text), "") << text;
}

TEST(JsonReader, RefusesNestingTooDeepInsteadOfOverflowingTheStack) {
  EXPECT_NE(error_of(std::string(100000, '[')).find("nested too deeply"), std::string::npos);
  EXPECT_NO_THROW(parse_json(std::string(200, '[') + std::string(200, ']')));
}

TEST(JsonReader, DescribesValuesForMessages) {
  EXPECT_EQ(parse_json("1e3").describe(), "1e3");
  EXPECT_EQ(parse_json("\"16\"").describe(), "\"16\"");
  EXPECT_EQ(parse_json("{}").describe(), "an object");
  EXPECT_EQ(parse_json("[]").describe(), "an array");
  EXPECT_EQ(parse_json("false").describe(), "false");
}

}  // namespace
}  // namespace bvhlab
