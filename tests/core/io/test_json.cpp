#include "io/Json.h"

#include <gtest/gtest.h>

#include <cmath>

using md::json::parse;
using md::json::ParseError;
using md::json::Value;
using md::json::write;

TEST(Json, ParsesNestedDocument) {
  Value v = parse(R"({"a": [1, 2.5, -3e2], "b": {"c": "x\"y", "d": true, "e": null}})");
  ASSERT_TRUE(v.isObject());
  const auto& a = v.at("a").asArray();
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[0].asInt(), 1);
  EXPECT_DOUBLE_EQ(a[1].asNumber(), 2.5);
  EXPECT_DOUBLE_EQ(a[2].asNumber(), -300.0);
  EXPECT_EQ(v.at("b").at("c").asString(), "x\"y");
  EXPECT_TRUE(v.at("b").at("d").asBool());
  EXPECT_TRUE(v.at("b").at("e").isNull());
  EXPECT_EQ(v.find("zzz"), nullptr);
  EXPECT_THROW(v.at("zzz"), std::runtime_error);
}

TEST(Json, DecodesUnicodeEscapesToUtf8) {
  Value v = parse(R"(["\u00e9", "\ud83d\ude00"])");
  EXPECT_EQ(v.asArray()[0].asString(), "\xC3\xA9");
  EXPECT_EQ(v.asArray()[1].asString(), "\xF0\x9F\x98\x80");
}

TEST(Json, ReportsLineAndColumnOfErrors) {
  try {
    parse("{\n  \"a\": [1, 2,\n  }");
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_GE(e.column(), 3);
  }
  EXPECT_THROW(parse(""), ParseError);
  EXPECT_THROW(parse("[1 2]"), ParseError);
  EXPECT_THROW(parse("\"abc"), ParseError);
  EXPECT_THROW(parse("{} x"), ParseError);
  EXPECT_THROW(parse("01x"), ParseError);
}

TEST(Json, RefusesHostileNestingWithoutCrashing) {
  std::string deep(100000, '[');
  EXPECT_THROW(parse(deep), ParseError);
}

TEST(Json, RoundTripsThroughWriter) {
  md::json::Object o;
  o.emplace_back("name", "tab\there");
  o.emplace_back("n", 42);
  o.emplace_back("x", 0.1);
  o.emplace_back("list", md::json::Array{1, 2, 3});
  o.emplace_back("nan", std::nan(""));
  Value v(o);
  for (int indent : {-1, 2}) {
    Value back = parse(write(v, indent));
    EXPECT_EQ(back.at("name").asString(), "tab\there");
    EXPECT_EQ(back.at("n").asInt(), 42);
    EXPECT_EQ(back.at("x").asNumber(), 0.1);  // shortest round-trip formatting
    EXPECT_EQ(back.at("list").asArray().size(), 3u);
    EXPECT_TRUE(back.at("nan").isNull());
  }
  EXPECT_EQ(write(Value(md::json::Array{1, 2})), "[1,2]");
}

TEST(Json, TypedAccessNamesTheExpectedType) {
  Value v = parse("[\"s\"]");
  try {
    v.asArray()[0].asNumber();
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("number"), std::string::npos);
  }
  EXPECT_THROW(parse("1.5").asInt(), std::runtime_error);
}

TEST(Json, WriterReplacesInvalidUtf8SoOutputParses) {
  std::string bad =
      "L\xff\xfe"
      "ABC\xC3";  // stray bytes and a truncated sequence
  std::string out = write(Value(md::json::Array{Value(bad), Value("\xC3\xA9")}));
  Value back = parse(out);
  EXPECT_EQ(back.asArray()[0].asString(),
            "L\xEF\xBF\xBD\xEF\xBF\xBD"
            "ABC\xEF\xBF\xBD");
  EXPECT_EQ(back.asArray()[1].asString(), "\xC3\xA9");
}
