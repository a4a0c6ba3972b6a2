#include "symskel/io/parsing.h"

#include "io_test_support.h"
#include "symskel/core/error.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

namespace symskel::io::parsing {
namespace {

using ::testing::HasSubstr;
using testing::inputErrorOf;

TEST(LineReader, SkipsBlankLinesCountsLinesAndHandlesCrLf) {
  LineReader reader("a b\r\n\r\n  \n1,2 3 # note\r\nlast", "f.txt", {.commas = true, .comment = '#'});
  ASSERT_TRUE(reader.next());
  EXPECT_EQ(reader.line(), 1u);
  EXPECT_EQ(reader.token(1), "b");
  ASSERT_TRUE(reader.next());
  EXPECT_EQ(reader.line(), 4u);
  ASSERT_EQ(reader.size(), 3u);
  EXPECT_EQ(reader.number(1, "y"), 2.0);
  ASSERT_TRUE(reader.next());
  EXPECT_EQ(reader.token(0), "last");
  EXPECT_FALSE(reader.next());
}

TEST(LineReader, ErrorsNameFileLineAndToken) {
  LineReader reader("1 2\n3 x\n", "f.txt");
  ASSERT_TRUE(reader.next());
  EXPECT_THAT(inputErrorOf([&] { reader.expectTokens(3, "x y z"); }),
              HasSubstr("f.txt:1: expected x y z (3 values), found 2"));
  ASSERT_TRUE(reader.next());
  EXPECT_THAT(inputErrorOf([&] { (void)reader.integer(1, "the id"); }),
              HasSubstr("f.txt:2: expected an integer for the id, found 'x'"));
}

TEST(Numbers, WholeTokensOnly) {
  EXPECT_EQ(toDouble("+1.5e2"), 150.0);
  EXPECT_FALSE(toDouble("1.5x"));
  EXPECT_FALSE(toDouble(""));
  EXPECT_TRUE(std::isnan(*toDouble("nan")));
  EXPECT_EQ(toInteger("-12"), -12);
  EXPECT_FALSE(toInteger("1.0"));
}

TEST(ParsePly, EmptyElementsAndElementsWithoutProperties) {
  const PlyData ply = parsePly("ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nend_header\n", "p.ply");
  EXPECT_EQ(ply.element("vertex")->count, 0u);
  EXPECT_THAT(inputErrorOf([] { (void)parsePly("ply\nformat ascii 1.0\nelement e 5\nend_header\n", "p.ply"); }),
              HasSubstr("p.ply:3: element 'e' has no properties"));
}

// A JSON parser's message quotes the text after the error; it is cut, even when that text imitates the message.
TEST(JsonErrorText, TheLastReadTokenIsCutWhateverItHolds) {
  const std::string tail(2000, ']');
  const std::string plain = jsonErrorText(
      "[json.exception.parse_error.101] parse error at line 1, column 2: syntax error while parsing value - invalid "
      "literal; last read: '\"j" +
      tail + "'; expected '[', '{', or a literal");
  EXPECT_LT(plain.size(), 200U) << plain;
  EXPECT_THAT(plain, HasSubstr("...'; expected '[', '{', or a literal"));
  const std::string forged = jsonErrorText(
      "[json.exception.parse_error.101] parse error at line 1, column 2: syntax error while parsing value - invalid "
      "literal; last read: 'ff'; expected " +
      tail + "'");
  EXPECT_LT(forged.size(), 200U) << forged;
  EXPECT_THAT(forged, HasSubstr("last read: 'ff'; expected ]]]]"));
}

}  // namespace
}  // namespace symskel::io::parsing
