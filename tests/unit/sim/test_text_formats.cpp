// Numbers as text (round trip, exact degrees) and TOML strings.
#include <gtest/gtest.h>
#include <toml++/toml.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

#include "common/number_format.hpp"
#include "common/units.hpp"
#include "scenario/toml_writer.hpp"

namespace divesim::sim {
namespace {

TEST(NumberFormat, ShortestTextReadsBackToTheSameDouble) {
  EXPECT_EQ(common::format_number(0.1), "0.1");
  EXPECT_EQ(common::format_number(-0.01), "-0.01");
  EXPECT_EQ(common::format_number(600.0), "600");
  EXPECT_EQ(common::format_number(std::nan("")), "nan");
  EXPECT_EQ(common::format_number(-std::numeric_limits<double>::infinity()), "-inf");
  // Arbitrary bit patterns, from a seeded generator: every finite double survives the trip.
  std::mt19937_64 rng(20140601);
  for (int i = 0; i < 20000; ++i) {
    const double v = std::bit_cast<double>(rng());
    if (!std::isfinite(v)) continue;
    const auto back = common::parse_number(common::format_number(v));
    ASSERT_TRUE(back.has_value()) << common::format_number(v);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(*back), std::bit_cast<std::uint64_t>(v))
        << common::format_number(v);
  }
}

TEST(NumberFormat, ParseNumberTakesWholeTextOnly) {
  EXPECT_EQ(common::parse_number("1e-3"), 1e-3);
  EXPECT_EQ(common::parse_number("+2.5"), 2.5);
  EXPECT_TRUE(std::isnan(*common::parse_number("nan")));
  EXPECT_FALSE(common::parse_number("").has_value());
  EXPECT_FALSE(common::parse_number("1.5x").has_value());
  EXPECT_FALSE(common::parse_number(" 1").has_value());
  EXPECT_FALSE(common::parse_number("+").has_value());
}

TEST(NumberFormat, DegreesWrittenBackReloadToTheSameRadians) {
  for (const double deg : {22.9, -28.6, 86.0, 25.0, 10.0, 0.1, -0.3, 1e-7, 179.99}) {
    const double rad = common::deg_to_rad(deg);
    const std::string text = common::format_degrees_exact(rad);
    EXPECT_EQ(common::deg_to_rad(*common::parse_number(text)), rad) << deg << " -> " << text;
  }
  // The typical case gives back the value as written.
  EXPECT_EQ(common::format_degrees_exact(common::deg_to_rad(22.9)), "22.9");
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> tenths(-1800, 1800);  // integer distribution: exact on every platform
  for (int i = 0; i < 5000; ++i) {
    const double rad = common::deg_to_rad(tenths(rng) / 10.0);
    ASSERT_EQ(common::deg_to_rad(*common::parse_number(common::format_degrees_exact(rad))), rad);
  }
}

TEST(TomlWriter, QuotesAndEscapesStrings) {
  EXPECT_EQ(scenario::toml_quote("a \"b\" \\ c\n"), "\"a \\\"b\\\" \\\\ c\\n\"");
  EXPECT_EQ(scenario::toml_quote("\t\x01\x7f\b"), "\"\\t\\u0001\\u007f\\b\"");
  // Every byte below 0x80 reads back as it was written.
  std::string all;
  for (int c = 1; c < 0x80; ++c) all += static_cast<char>(c);
  const auto table = toml::parse("s = " + scenario::toml_quote(all) + "\n");
  EXPECT_EQ(table["s"].value<std::string>(), all);
  scenario::TomlWriter w;
  w.comment("two\nlines");
  w.table("t");
  w.number("x", 0.1);
  w.vec3("p", model::Vec3(1, -2.5, 0));
  EXPECT_EQ(w.text(), "# two\n# lines\n\n[t]\nx = 0.1\np = [1, -2.5, 0]\n");
}

}  // namespace
}  // namespace divesim::sim
