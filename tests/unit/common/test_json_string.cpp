// JSON strings and numbers as metrics.json and summary.json write them.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "common/json_string.hpp"

namespace divesim::common {
namespace {

TEST(JsonString, QuotesAndEscapesQuoteAndBackslash) {
  EXPECT_EQ(json_string(""), "\"\"");
  EXPECT_EQ(json_string("plain text"), "\"plain text\"");
  EXPECT_EQ(json_string("a \"b\" \\ c"), "\"a \\\"b\\\" \\\\ c\"");
  EXPECT_EQ(json_string("/"), "\"/\"");  // JSON allows '/' as it is
}

TEST(JsonString, ControlCharactersHaveShortFormsOrHexEscapes) {
  EXPECT_EQ(json_string("tab\there"), "\"tab\\there\"");
  EXPECT_EQ(json_string("\b\f\n\r\t"), "\"\\b\\f\\n\\r\\t\"");
  EXPECT_EQ(json_string(std::string("\0", 1)), "\"\\u0000\"");
  EXPECT_EQ(json_string("\x01\x1b\x1f"), "\"\\u0001\\u001b\\u001f\"");
  // Every control character comes out escaped, never raw.
  for (int c = 0; c < 0x20; ++c) {
    const std::string out = json_string(std::string(1, static_cast<char>(c)));
    EXPECT_EQ(out.front(), '"');
    EXPECT_EQ(out[1], '\\') << c;
    for (const char o : out) EXPECT_GE(static_cast<unsigned char>(o), 0x20) << c;
  }
}

TEST(JsonString, OtherBytesPassThrough) {
  EXPECT_EQ(json_string("\x7f"), "\"\x7f\"");                            // DEL is allowed in JSON
  EXPECT_EQ(json_string("\xc3\xa9t\xc3\xa9"), "\"\xc3\xa9t\xc3\xa9\"");  // UTF-8 "été"
}

TEST(JsonNumber, ReadsBackOrIsNull) {
  EXPECT_EQ(json_number(0.1), "0.1");
  EXPECT_EQ(json_number(-600.0), "-600");
  EXPECT_EQ(json_number(std::nan("")), "null");
  EXPECT_EQ(json_number(std::numeric_limits<double>::infinity()), "null");
}

}  // namespace
}  // namespace divesim::common
