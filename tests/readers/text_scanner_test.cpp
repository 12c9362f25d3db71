#include "keypose/readers/text_scanner.hpp"

#include <charconv>
#include <cmath>
#include <cstring>
#include <random>

#include <gtest/gtest.h>

#include "reader_test_support.hpp"

namespace keypose {
namespace {

TEST(ParseNumber, AcceptsAndRefuses) {
  double v = 0;
  EXPECT_EQ(parse_number("+2.5", v), NumberProblem::none);
  EXPECT_DOUBLE_EQ(v, 2.5);
  EXPECT_EQ(parse_number("-.5e1", v), NumberProblem::none);
  EXPECT_DOUBLE_EQ(v, -5.0);
  EXPECT_EQ(parse_number("+-1", v), NumberProblem::not_a_number);
  EXPECT_EQ(parse_number("-", v), NumberProblem::not_a_number);
  EXPECT_EQ(parse_number("1e", v), NumberProblem::not_a_number);
  EXPECT_EQ(parse_number("0x10", v), NumberProblem::not_a_number);
  EXPECT_EQ(parse_number("1.2.3", v), NumberProblem::glued);
  EXPECT_EQ(parse_number("-INF", v), NumberProblem::not_finite);
  EXPECT_EQ(parse_number("-1.#IND", v), NumberProblem::not_finite);
  EXPECT_EQ(parse_number("-1e-999", v), NumberProblem::none);
  EXPECT_TRUE(std::signbit(v));
}

TEST(ParseNumber, GivesExactlyWhatFromCharsGives) {
  // parse_number takes a fast path for plain decimals; it must agree bit for bit.
  std::mt19937_64 random(42);
  auto digits = [&](int n) {
    std::string out;
    for (int i = 0; i < n; ++i) out += static_cast<char>('0' + random() % 10);
    return out;
  };
  for (int i = 0; i < 200000; ++i) {
    std::string token = (random() % 2 ? "-" : "") + digits(static_cast<int>(random() % 12)) + "." +
                        digits(static_cast<int>(random() % 25));
    if (token == "." || token == "-.") continue;
    if (i % 7 == 0) token.erase(token.find('.'), 1);
    if (i % 3 == 0) token += (random() % 2 ? "e-" : "E+") + digits(1 + static_cast<int>(random() % 3));
    double expected = 0, got = 0;
    const auto [stop, ec] = std::from_chars(token.data(), token.data() + token.size(), expected);
    if (ec == std::errc::result_out_of_range) continue;  // overflow and underflow have their own tests
    ASSERT_EQ(ec, std::errc()) << token;
    ASSERT_EQ(stop, token.data() + token.size()) << token;
    ASSERT_EQ(parse_number(token, got), NumberProblem::none) << token;
    ASSERT_EQ(std::memcmp(&got, &expected, sizeof got), 0) << token << " " << got << " vs " << expected;
  }
  double v = 1;
  EXPECT_EQ(parse_number("-0", v), NumberProblem::none);
  EXPECT_TRUE(std::signbit(v));
  EXPECT_EQ(parse_number("9007199254740993", v), NumberProblem::none);  // 2^53 + 1: past the fast path
  EXPECT_EQ(v, 9007199254740992.0);
  EXPECT_EQ(parse_number("5.", v), NumberProblem::none);
  EXPECT_EQ(v, 5.0);
  EXPECT_EQ(parse_number("3.64024e-015", v), NumberProblem::none);
  EXPECT_EQ(v, 3.64024e-15);
  EXPECT_EQ(parse_number("1e", v), NumberProblem::not_a_number);
  EXPECT_EQ(parse_number("1e+", v), NumberProblem::not_a_number);
  EXPECT_EQ(parse_number("1e5.5", v), NumberProblem::glued);
}

TEST(TextScanner, LinesAndColumnsAcrossChunkBoundaries) {
  // Same answers from memory and from a file read 64 bytes at a time.
  std::string text;
  for (int i = 0; i < 200; ++i) text += "tok" + std::to_string(i) + (i % 3 == 0 ? "\r\n" : (i % 3 == 1 ? "\r" : "\n"));
  for (int feed = 0; feed < 2; ++feed) {
    std::unique_ptr<test::TempFile> keep;
    auto s = test::scanner_for(text, feed == 0 ? test::Feed::memory : test::Feed::tiny_chunks, keep);
    for (int i = 0; i < 200; ++i) {
      s->skip_space();
      EXPECT_EQ(s->token(), "tok" + std::to_string(i));
      EXPECT_EQ(s->token_location().line, i + 1);
      EXPECT_EQ(s->token_location().column, 1);
    }
    s->skip_space();
    EXPECT_TRUE(s->at_end());
  }
}

TEST(TextScanner, NextNumberCountsLineBreaks) {
  auto s = TextScanner::from_memory("1 2\n\n3", "t");
  double v = 0;
  int breaks = -1;
  EXPECT_EQ(s->next_number(v, breaks), NumberProblem::none);
  EXPECT_EQ(breaks, 0);
  EXPECT_EQ(s->next_number(v, breaks), NumberProblem::none);
  EXPECT_EQ(s->next_number(v, breaks), NumberProblem::none);
  EXPECT_EQ(breaks, 2);
  EXPECT_DOUBLE_EQ(v, 3);
  EXPECT_EQ(s->token_location().line, 3);
  EXPECT_EQ(s->next_number(v, breaks), NumberProblem::end_of_input);
}

TEST(TextScanner, MissingFileIsAnIoError) {
  auto r = TextScanner::open_file("/nonexistent/keypose.bvh");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::io);
}

}  // namespace
}  // namespace keypose
